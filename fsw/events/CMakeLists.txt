rovernav_add_component(fsw_events SOURCES src/events.cpp DEPS fsw_config platform)
