rovernav_add_unit_test(tools_common_image_io SOURCES test_image_io.cpp test_cahvor_file.cpp
                       LIBS tools_common fsw_camera)
rovernav_add_unit_test(tools_common_point_cloud_io SOURCES test_point_cloud_io.cpp LIBS tools_common)
rovernav_add_unit_test(tools_common_csv SOURCES test_csv.cpp LIBS tools_common)
