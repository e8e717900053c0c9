rovernav_add_component(fsw_estimation SOURCES src/estimator.cpp src/self_check.cpp
                       DEPS fsw_geometry fsw_config fsw_events platform Eigen3::Eigen)
