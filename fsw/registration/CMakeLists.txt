# Range-map registration (paper section 2.2): k-d tree, Zhang's adaptive ICP, closed-form motion.
rovernav_add_component(fsw_registration
  SOURCES src/adaptive_threshold.cpp src/icp.cpp src/rigid_motion.cpp src/self_check.cpp
          src/registration_stage.cpp
  DEPS fsw_config fsw_events fsw_geometry fsw_rangemap platform Eigen3::Eigen)
