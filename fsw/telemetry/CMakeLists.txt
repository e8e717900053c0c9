rovernav_add_component(fsw_telemetry
  SOURCES src/downlink.cpp
  DEPS fsw_config fsw_ccsds fsw_events fsw_sched hal)
