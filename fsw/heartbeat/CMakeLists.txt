rovernav_add_component(fsw_heartbeat SOURCES src/heartbeat.cpp DEPS fsw_sched)
