# Fault protection: the fault table, its responses and safe mode.
rovernav_add_component(fsw_health SOURCES src/fault_protection.cpp
  DEPS fsw_config fsw_events fsw_motion platform)
