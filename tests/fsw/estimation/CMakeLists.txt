rovernav_add_unit_test(fsw_estimation
  SOURCES test_config.cpp test_propagation.cpp
  LIBS fsw_estimation)
