rovernav_add_unit_test(fsw_registration
  SOURCES test_kd_tree.cpp
  LIBS fsw_registration tools_common)
