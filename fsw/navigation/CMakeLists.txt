rovernav_add_component(fsw_navigation SOURCES src/executive.cpp src/landmarks.cpp
  DEPS fsw_rangemap fsw_registration fsw_estimation fsw_planning fsw_motion fsw_reactive fsw_sched
       fsw_camera fsw_geometry hal)
