# Guidance: the potential-flow planner's step in go-to-goal, the reactive avoider's in a roam.
rovernav_add_component(fsw_guidance SOURCES src/guidance.cpp
  DEPS fsw_planning fsw_reactive fsw_motion fsw_rangemap fsw_geometry platform)
