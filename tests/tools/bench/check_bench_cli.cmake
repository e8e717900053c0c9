cmake_policy(SET CMP0007 NEW)
# rovernav-bench's --pose-error and --pose-margin: malformed or out-of-range values are refused
# with exit 2 and a message, and a short trial starts its filter that far off the truth and
# reports its guard.
function(expect_refused option)
  foreach(bad ${ARGN})
    execute_process(COMMAND ${EXE} ${option} ${bad} --scenario unobstructed --iterations 1
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 2 OR NOT err MATCHES "bad ${option}")
      message(FATAL_ERROR "bad ${option} '${bad}': exit ${rc}, message: ${err}")
    endif()
  endforeach()
endfunction()
expect_refused(--pose-error "0,0.4" "0,0.4,0,1" "0,1.5,0" "a,0,0" "0,,0")
expect_refused(--pose-margin "-0.5" "5.5" "x")
set(dir ${WORK}/bench_pose_error)
file(REMOVE_RECURSE ${dir})
execute_process(COMMAND ${EXE} --pose-error 0,0.4,0.1 --scenario unobstructed --level 16
                        --iterations 1 --landmarks 0 --out ${dir}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rovernav-bench --pose-error 0,0.4,0.1 failed (${rc}): ${err}")
endif()
# Each goal trial reports its path guard's refusals.
if(NOT err MATCHES "\\[unobstructed seed 1\\] path guard: [0-9]+ forward step\\(s\\) refused")
  message(FATAL_ERROR "no path guard line in: ${err}")
endif()
file(STRINGS ${dir}/unobstructed.csv rows)
list(GET rows 1 first)
string(REPLACE "," ";" v "${first}")
# iteration, true x, y, theta, filter x, y, theta, ... in six decimals: read as micro-units
# (CMake's math reads a leading zero as decimal).
function(micro value out)
  string(REPLACE "." "" digits "${value}")
  set(${out} ${digits} PARENT_SCOPE)
endfunction()
foreach(k 1 2 3 4 5 6)
  list(GET v ${k} field)
  micro(${field} u${k})
endforeach()
math(EXPR dx "${u4} - ${u1}")
math(EXPR dy "${u5} - ${u2}")
math(EXPR dth "${u6} - ${u3}")
if(NOT dx EQUAL 0 OR NOT dy EQUAL 400000 OR NOT dth EQUAL 100000)
  message(FATAL_ERROR "the filter starts off by ${dx}, ${dy} um and ${dth} urad, not 0, 0.4 m "
                      "and 0.1 rad: ${first}")
endif()
