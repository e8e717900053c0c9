rovernav_add_unit_test(fsw_geometry SOURCES test_pose2.cpp LIBS fsw_geometry)
