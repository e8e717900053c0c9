rovernav_add_component(fsw_auth
  SOURCES src/sha256.cpp src/hmac_sha256.cpp src/replay_window.cpp
  DEPS fsw_config)
