# Units (tree, closed form, thresholds, the ICP contract) and registrations of real and synthetic
# data. The real-data tests read tests/data/icp through tools_common's point-cloud readers.
rovernav_add_unit_test(fsw_registration
  SOURCES test_kd_tree.cpp test_rigid_motion.cpp test_adaptive_threshold.cpp test_icp.cpp
          test_real_data.cpp test_synthetic.cpp test_registration_stage.cpp
  LIBS fsw_registration fsw_rangemap tools_common
  TIMEOUT 600)
