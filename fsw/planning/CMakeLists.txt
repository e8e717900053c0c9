rovernav_add_component(fsw_planning
  SOURCES src/obstacle_map.cpp src/planner.cpp src/route_grid.cpp src/obstacle_extractor.cpp
  DEPS fsw_config fsw_events fsw_geometry platform Eigen3::Eigen)
