rovernav_add_component(fsw_config DEPS hal)
