rovernav_add_unit_test(fsw_motion SOURCES test_step.cpp LIBS fsw_motion)
