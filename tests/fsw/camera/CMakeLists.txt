rovernav_add_unit_test(fsw_camera SOURCES test_cahvor_text.cpp test_cahvor_geometry.cpp
                       LIBS fsw_camera)
