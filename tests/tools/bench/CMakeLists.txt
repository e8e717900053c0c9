# Tests of the bench (tools/bench); the simulated hardware's own are in tests/bsp/host-sim.
rovernav_add_unit_test(bench_trial_output SOURCES test_trial_output.cpp LIBS bench_support)
rovernav_add_unit_test(bench_rig_files SOURCES test_rig_files.cpp LIBS bench_support)
# The flight range-map code on a rendered flat plane (when fsw/rangemap is part of the tree).
if(TARGET fsw_rangemap)
  rovernav_add_unit_test(bench_rangemap_flat SOURCES test_rangemap_flat.cpp
                         LIBS host_sim_models fsw_rangemap)
  # A pit wall as a line landmark: the flight range map, extractor and association on a render.
  rovernav_add_unit_test(bench_wall_sighting SOURCES test_wall_sighting.cpp
                         LIBS host_sim_models fsw_rangemap fsw_localisation)
endif()
# The closed-loop regression: a few iterations of the reactive trial, flight code in the loop.
rovernav_add_unit_test(bench_closed_loop SOURCES test_closed_loop.cpp LIBS bench_trials
                       TIMEOUT 900 LABELS bench)
# A lost filter relocalises on a wall in the closed loop (apart, so that it runs beside it).
rovernav_add_unit_test(bench_relocalisation SOURCES test_relocalisation.cpp LIBS bench_trials
                       TIMEOUT 900 LABELS bench)
# The obstructed trial's row fixes the pose in the closed loop (apart, for the same reason).
rovernav_add_unit_test(bench_row_fix SOURCES test_row_fix.cpp LIBS bench_trials
                       TIMEOUT 900 LABELS bench)
# bench-registration's command line and a two-stop run.
add_test(NAME tools_bench_registration_cli
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:bench-registration>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_registration_cli.cmake)
set_tests_properties(tools_bench_registration_cli PROPERTIES LABELS tools TIMEOUT 300)
# The goal trials' obstacle fields through the planner with ideal localisation.
rovernav_add_unit_test(bench_goal_fields SOURCES test_goal_fields.cpp LIBS bench_trials plan_sim
                       LABELS bench)
# bench-calibrate's command line, bad input and a CSV of known slip.
add_test(NAME tools_bench_calibrate_cli
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:bench-calibrate>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_calibrate_cli.cmake)
set_tests_properties(tools_bench_calibrate_cli PROPERTIES LABELS tools TIMEOUT 60)
# bench-refilter's command line, bad input, and a recorded trial the replay must reproduce.
add_test(NAME tools_bench_refilter_cli
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:bench-refilter>
                 -DDATA=${PROJECT_SOURCE_DIR}/tests/data/bench -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_refilter_cli.cmake)
set_tests_properties(tools_bench_refilter_cli PROPERTIES LABELS tools TIMEOUT 60)
# A short trial's command and telemetry link, captured, decodes in tshark as sent.
find_program(TSHARK tshark)
add_test(NAME tools_bench_pcap_tshark
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:rovernav-bench>
                 -DCHECK=${PROJECT_SOURCE_DIR}/tests/tools/check_pcap_tshark.cmake
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR} -DTSHARK=${TSHARK}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_pcap.cmake)
set_tests_properties(tools_bench_pcap_tshark PROPERTIES LABELS "tools;bench" TIMEOUT 300)
# The bench's fault injection: the --faults parser, plans, fault table and CSVs.
rovernav_add_unit_test(bench_faults SOURCES test_faults.cpp LIBS bench_support)
# Faults injected in the closed loop land in their iterations (short: Level 4, 14 iterations).
rovernav_add_unit_test(bench_faults_closed_loop SOURCES test_faults_closed_loop.cpp
                       LIBS bench_trials TIMEOUT 120 LABELS bench)
# The fault protection's detections of them: every case IGNORE_TEST until fsw/health lands.
rovernav_add_unit_test(bench_faults_health SOURCES test_faults_health.cpp LIBS bench_trials
                       TIMEOUT 300 LABELS bench)
# The path guard: a goal trial with its filter pushed 0.4 m off touches no rock (Level 4).
rovernav_add_unit_test(bench_path_guard SOURCES test_path_guard.cpp LIBS bench_trials
                       TIMEOUT 600 LABELS bench)
# rovernav-bench's --pose-error: bad values refused, and the filter started that far off.
add_test(NAME tools_bench_cli
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:rovernav-bench>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_cli.cmake)
set_tests_properties(tools_bench_cli PROPERTIES LABELS tools TIMEOUT 120)
