rovernav_add_unit_test(fsw_stereo SOURCES test_ncc.cpp test_epipolar.cpp test_matcher.cpp
                       LIBS fsw_stereo)
