rovernav_add_unit_test(tools_plan SOURCES test_plan_sim.cpp LIBS plan_sim)
# The 1,000-field closed-loop campaign of issue 6 (about 15 s in the debug build).
rovernav_add_unit_test(tools_plan_campaign SOURCES test_campaign.cpp LIBS plan_sim TIMEOUT 900
                       LABELS closed_loop)

# The command line, end to end.
set(plan_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(plan_out ${CMAKE_CURRENT_BINARY_DIR})
function(plan_cli_test name rc match)
  cmake_parse_arguments(ARG "" "OUT;PNG" "ARGS" ${ARGN})
  string(REPLACE ";" "|" joined "${ARG_ARGS}")
  add_test(NAME plan_cli_${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:rovernav-plan> "-DARGS=${joined}"
                   -DRC=${rc} "-DMATCH=${match}" -DOUT=${ARG_OUT} -DPNG=${ARG_PNG}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_plan_cli.cmake)
  set_tests_properties(plan_cli_${name} PROPERTIES LABELS "tools" TIMEOUT 120)
endfunction()

plan_cli_test(help 0 "usage: rovernav-plan" ARGS --help)
plan_cli_test(reaches_obstructed_goal 0 "reached the goal"
              OUT ${plan_out}/obstructed_path.csv
              ARGS --obstacles ${plan_data}/obstructed.csv --start 1.0,2.2,0 --goal 8.0,2.3
                   --out ${plan_out}/obstructed_path.csv)
plan_cli_test(path_to_stdout 0 "step,x_m,y_m,theta_rad,action"
              ARGS --obstacles ${plan_data}/unobstructed.csv --start 1.0,2.0,0.3 --goal 8.0,2.5)
plan_cli_test(not_reached_says_why 3 "not reached: step limit of 5"
              OUT ${plan_out}/short_path.csv
              ARGS --obstacles ${plan_data}/obstructed.csv --start 1.0,2.2,0 --goal 8.0,2.3
                   --max-steps 5 --out ${plan_out}/short_path.csv)
plan_cli_test(unknown_kind 2 "bad_kind.csv:3: unknown kind 'boulder'"
              OUT ${plan_out}/bad_path.csv
              ARGS --obstacles ${plan_data}/bad_kind.csv --start 0,0,0 --goal 8,2
                   --out ${plan_out}/bad_path.csv)
plan_cli_test(b_greater_than_a 2 "b_m (0.6) > a_m (0.3)"
              OUT ${plan_out}/bad_path.csv
              ARGS --obstacles ${plan_data}/b_greater_than_a.csv --start 0,0,0 --goal 8,2
                   --out ${plan_out}/bad_path.csv)
plan_cli_test(negative_size 2 "a_m is negative"
              OUT ${plan_out}/bad_path.csv
              ARGS --obstacles ${plan_data}/negative_size.csv --start 0,0,0 --goal 8,2
                   --out ${plan_out}/bad_path.csv)
plan_cli_test(start_inside_obstacle 2 "the start (4.500, 2.300) is inside the obstacle"
              OUT ${plan_out}/bad_path.csv
              ARGS --obstacles ${plan_data}/obstructed.csv --start 4.5,2.3,0 --goal 8,2.3
                   --out ${plan_out}/bad_path.csv)
plan_cli_test(goal_inside_obstacle 2 "(unreachable)"
              ARGS --obstacles ${plan_data}/obstructed.csv --start 1,2.2,0 --goal 6.8,3.3)
plan_cli_test(malformed_start 2 "--start needs X,Y,THETA"
              ARGS --obstacles ${plan_data}/obstructed.csv --start 1,2 --goal 8,2.3)
plan_cli_test(missing_file 2 "cannot open"
              ARGS --obstacles ${plan_data}/no_such_file.csv --start 1,2,0 --goal 8,2.3)
plan_cli_test(workspace_bounds_the_path 0 "reached the goal"
              OUT ${plan_out}/workspace_path.csv
              ARGS --obstacles ${plan_data}/obstructed.csv --start 1.0,2.2,0 --goal 8.0,2.3
                   --workspace 0.39,0.39,8.71,4.11 --out ${plan_out}/workspace_path.csv)
plan_cli_test(start_outside_workspace 2 "the start (1.000, 2.200) is outside the --workspace"
              OUT ${plan_out}/bad_path.csv
              ARGS --obstacles ${plan_data}/obstructed.csv --start 1.0,2.2,0 --goal 8.0,2.3
                   --workspace 2,0,9,4.5 --out ${plan_out}/bad_path.csv)
plan_cli_test(malformed_workspace 2 "--workspace needs XMIN,YMIN,XMAX,YMAX"
              ARGS --obstacles ${plan_data}/obstructed.csv --start 1.0,2.2,0 --goal 8.0,2.3
                   --workspace 9,0,1,4.5)
plan_cli_test(plot 0 "plot written to"
              PNG ${plan_out}/obstructed.png
              ARGS --obstacles ${plan_data}/obstructed.csv --start 1.0,2.2,0 --goal 8.0,2.3
                   --out ${plan_out}/plot_path.csv --plot ${plan_out}/obstructed.png)
