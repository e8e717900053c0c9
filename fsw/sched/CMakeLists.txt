rovernav_add_component(fsw_sched SOURCES src/scheduler.cpp DEPS fsw_config fsw_events platform)
