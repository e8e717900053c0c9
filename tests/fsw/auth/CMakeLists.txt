rovernav_add_unit_test(fsw_auth
  SOURCES test_sha256.cpp test_hmac_sha256.cpp test_replay_window.cpp
  LIBS fsw_auth)
