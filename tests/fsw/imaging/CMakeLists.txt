rovernav_add_unit_test(fsw_imaging SOURCES test_exposure.cpp test_haar.cpp test_texture.cpp
  LIBS fsw_imaging)
