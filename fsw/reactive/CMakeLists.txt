rovernav_add_component(fsw_reactive SOURCES src/reactive.cpp
  DEPS fsw_config fsw_motion fsw_planning platform Eigen3::Eigen)
