# Adaptive range-map generation (paper section 2.1.5) into a capped static range map.
rovernav_add_component(fsw_rangemap
                       SOURCES src/range_map.cpp src/generator.cpp src/self_check.cpp
                               src/camera_rig.cpp src/range_map_stage.cpp
                       DEPS fsw_stereo fsw_imaging fsw_camera fsw_events fsw_config fsw_geometry platform
                            Eigen3::Eigen)
