rovernav_add_unit_test(fsw_estimation
  SOURCES test_config.cpp test_propagation.cpp test_update.cpp test_gate.cpp
          test_consistency.cpp test_chi_square.cpp test_landmark.cpp test_line.cpp
          test_heading.cpp test_fault_handling.cpp
  LIBS fsw_estimation)
