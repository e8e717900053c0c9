rovernav_add_component(fsw_motion SOURCES src/step.cpp
  DEPS fsw_config fsw_events fsw_geometry fsw_sched hal platform)
