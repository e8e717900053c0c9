rovernav_add_unit_test(fsw_rangemap SOURCES test_range_map.cpp test_generator.cpp test_camera_rig.cpp
                                           test_range_map_stage.cpp
                       LIBS fsw_rangemap)
target_include_directories(test_fsw_rangemap PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../stereo)
# Real stereo pairs with ground truth at the host tools' capacity (Level 1 of 741 x 500).
rovernav_add_unit_test(fsw_rangemap_real_data SOURCES test_real_data.cpp
                       LIBS fsw_rangemap tools_common TIMEOUT 300 LABELS real-data)
