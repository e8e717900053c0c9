# Telecommands: the codec shared with the ground, the ingest tick task, the dispatcher (the
# board's background job) and the housekeeping tick task.
rovernav_add_component(fsw_commanding
  SOURCES src/command.cpp src/ingest.cpp src/dispatcher.cpp
  DEPS fsw_config fsw_ccsds fsw_auth fsw_telemetry fsw_navigation fsw_health)
