rovernav_add_unit_test(fsw_rangemap SOURCES test_range_map.cpp test_generator.cpp
                       LIBS fsw_rangemap)
target_include_directories(test_fsw_rangemap PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../stereo)
