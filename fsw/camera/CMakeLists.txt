rovernav_add_component(fsw_camera SOURCES src/cahvor.cpp src/cahvor_text.cpp src/self_check.cpp
                       DEPS fsw_config platform Eigen3::Eigen)
