rovernav_add_component(fsw_camera SOURCES src/cahvor.cpp src/cahvor_text.cpp src/self_check.cpp
                       DEPS fsw_config platform Eigen3::Eigen)
# The decimal conversions use error-free transformations (double-double); contracting them into
# fused multiply-adds would change their results.
set_source_files_properties(src/cahvor_text.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
