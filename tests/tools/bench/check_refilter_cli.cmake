# Runs bench-refilter: -DEXE=<program> -DDATA=<tests/data/bench> -DWORK=<scratch dir>
execute_process(COMMAND ${EXE} --help RESULT_VARIABLE rc OUTPUT_VARIABLE help)
if(NOT rc EQUAL 0 OR NOT help MATCHES "TRIAL_CSV" OR NOT help MATCHES "--r-scale" OR
   NOT help MATCHES "--no-gate")
  message(FATAL_ERROR "--help: exit ${rc}, output:\n${help}")
endif()
execute_process(COMMAND ${EXE} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "no trial CSV")
  message(FATAL_ERROR "no arguments: exit ${rc}, message: ${err}")
endif()
set(trial ${DATA}/unobstructed_seed2_l1.csv)
foreach(bad "1,0,1" "1,1" "a,1,1")
  execute_process(COMMAND ${EXE} --r-scale ${bad} ${trial} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "--r-scale wants three numbers")
    message(FATAL_ERROR "--r-scale ${bad}: exit ${rc}, message: ${err}")
  endif()
endforeach()
execute_process(COMMAND ${EXE} --no-gate --gate-chi2 9 ${trial} RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "exclude each other")
  message(FATAL_ERROR "--no-gate with --gate-chi2: exit ${rc}, message: ${err}")
endif()
execute_process(COMMAND ${EXE} ${WORK}/no-such.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "no-such.csv")
  message(FATAL_ERROR "missing file: exit ${rc}, message: ${err}")
endif()

# The first 60 iterations of a recorded trial (54 registrations used, 1 rejected, 4 failed):
# with the bench's own tuning the replay is the recorded filter, to the CSV's rounding.
execute_process(COMMAND ${EXE} ${trial} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "unobstructed_seed2_l1.csv,([^,]+),([^,]+),([^,]+),([^,]+),([^,]+),([^,]+),54,1\n"
       row "${out}")
if(NOT rc EQUAL 0 OR row STREQUAL "" OR NOT CMAKE_MATCH_1 STREQUAL CMAKE_MATCH_4 OR
   NOT CMAKE_MATCH_2 STREQUAL CMAKE_MATCH_5 OR NOT CMAKE_MATCH_3 STREQUAL CMAKE_MATCH_6 OR
   NOT out MATCHES "lower on 0, higher on 0, 1 rejected")
  message(FATAL_ERROR "replay with the bench's tuning: exit ${rc}, output:\n${out}\n${err}")
endif()
set(recorded_mean ${CMAKE_MATCH_4})
# A changed R reaches the filter: the same steps give another estimate.
execute_process(COMMAND ${EXE} --r-scale 4,1,1 ${trial} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
string(REGEX MATCH "unobstructed_seed2_l1.csv,([^,]+),[^\n]*\n" row "${out}")
if(NOT rc EQUAL 0 OR row STREQUAL "" OR CMAKE_MATCH_1 STREQUAL recorded_mean)
  message(FATAL_ERROR "replay with R x 4 forward: exit ${rc}, output:\n${out}")
endif()
# Without the gate the rejected registration is fused.
execute_process(COMMAND ${EXE} --no-gate ${trial} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES ",55,0\n")
  message(FATAL_ERROR "replay without the gate: exit ${rc}, output:\n${out}")
endif()

# Bad files name the file and the problem, and fail.
file(STRINGS ${trial} lines)
list(GET lines 0 header)
list(GET lines 1 row0)
list(GET lines 2 row1)
list(GET lines 4 row3)
set(cases "no_column|iteration,true_x_m\n0,0\n|no column 'true_y_m'"
          "gap|${header}\n${row0}\n${row1}\n${row3}\n|:4: iteration 3 does not follow 1"
          "only_header|${header}\n|no records"
          "landmarks|${header},landmark_fixes\n${row0},0\n${row1},2\n|:3: the trial fused landmark")
foreach(c IN LISTS cases)
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 name)
  list(GET parts 1 text)
  list(GET parts 2 expected)
  set(path ${WORK}/refilter_${name}.csv)
  file(WRITE ${path} "${text}")
  execute_process(COMMAND ${EXE} ${path} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 1 OR NOT err MATCHES "refilter_${name}.csv" OR NOT err MATCHES "${expected}")
    message(FATAL_ERROR "${name}: exit ${rc}, message: ${err}")
  endif()
endforeach()
