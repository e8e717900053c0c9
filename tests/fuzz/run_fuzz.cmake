# Runs the command fuzzer for SECONDS from a fresh seed corpus written by SEEDS into WORK; fails on
# a crash, a sanitizer report, or a run that did not execute. Inputs that find new coverage go to
# WORK/corpus; a failing input is written as WORK/crash-* (or leak-*, timeout-*).
foreach(var FUZZER SEEDS WORK SECONDS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzz.cmake: -D${var}= is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/seeds ${WORK}/corpus)
execute_process(COMMAND ${SEEDS} ${WORK}/seeds RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the seed writer failed (${rc}):\n${out}${err}")
endif()
message(STATUS "${out}")
execute_process(COMMAND ${FUZZER} -max_total_time=${SECONDS} -seed=1 -timeout=10
                        -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=${WORK}/
                        ${WORK}/corpus ${WORK}/seeds
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "stat::number_of_executed_units: *([0-9]+)" runs "${err}")
set(runs ${CMAKE_MATCH_1})
if(NOT rc EQUAL 0 OR err MATCHES "ERROR: (AddressSanitizer|UndefinedBehaviorSanitizer|libFuzzer)"
   OR err MATCHES "runtime error:")
  message(FATAL_ERROR "the command fuzzer failed (exit ${rc}):\n${err}")
endif()
if(NOT runs OR runs LESS 1000)
  message(FATAL_ERROR "the command fuzzer ran ${runs} inputs in ${SECONDS} s; expected thousands:\n"
                      "${err}")
endif()
message(STATUS "fuzz_command: ${runs} inputs in ${SECONDS} s, no crash and no sanitizer report")
