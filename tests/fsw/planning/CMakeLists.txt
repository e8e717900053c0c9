rovernav_add_unit_test(fsw_planning_flow SOURCES test_potential_flow.cpp LIBS fsw_planning)
rovernav_add_unit_test(fsw_planning SOURCES test_planner.cpp test_obstacles.cpp test_route_grid.cpp
                       LIBS fsw_planning fsw_motion)
