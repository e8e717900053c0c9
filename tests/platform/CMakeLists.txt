rovernav_add_unit_test(platform_event_log SOURCES test_event_log.cpp LIBS platform)
    rovernav_add_unit_test(platform_time SOURCES test_time.cpp LIBS platform)
        rovernav_add_unit_test(platform_scratch SOURCES test_scratch.cpp LIBS platform)
