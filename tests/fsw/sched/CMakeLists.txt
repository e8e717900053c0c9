rovernav_add_unit_test(fsw_sched SOURCES test_scheduler.cpp LIBS fsw_sched)
