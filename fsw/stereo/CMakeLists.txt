# Epipolar correlation with subpixel refinement (paper sections 2.1.2 and 2.1.3).
rovernav_add_component(fsw_stereo SOURCES src/ncc.cpp src/packed_pass.cpp src/epipolar.cpp src/matcher.cpp
                       DEPS fsw_imaging fsw_config platform Eigen3::Eigen)
if(ROVERNAV_FLIGHT)
  # GCC's scheduling before register allocation makes the passes spill their accumulators.
  set_source_files_properties(src/packed_pass.cpp PROPERTIES COMPILE_OPTIONS -fno-schedule-insns)
endif()
