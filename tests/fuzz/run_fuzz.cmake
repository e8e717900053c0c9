# Runs the fuzzer NAME (program FUZZER) for SECONDS from a fresh scratch corpus WORK/corpus and its
# seeds: the committed corpus SEED_DIR, or the files the seed writer SEEDS writes into
# WORK/seeds. Fails on a crash, a sanitizer report, or a run that did not execute. Inputs that
# find new coverage go to WORK/corpus; a failing input is written as WORK/crash-* (or leak-*,
# timeout-*).
foreach(var NAME FUZZER WORK SECONDS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzz.cmake: -D${var}= is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus)
if(DEFINED SEED_DIR)
  set(seeds ${SEED_DIR})
elseif(DEFINED SEEDS)
  set(seeds ${WORK}/seeds)
  file(MAKE_DIRECTORY ${seeds})
  execute_process(COMMAND ${SEEDS} ${seeds} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the seed writer failed (${rc}):\n${out}${err}")
  endif()
  message(STATUS "${out}")
else()
  message(FATAL_ERROR "run_fuzz.cmake: -DSEED_DIR= or -DSEEDS= is required")
endif()
execute_process(COMMAND ${FUZZER} -max_total_time=${SECONDS} -seed=1 -timeout=10
                        -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=${WORK}/
                        ${WORK}/corpus ${seeds}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "stat::number_of_executed_units: *([0-9]+)" runs "${err}")
set(runs ${CMAKE_MATCH_1})
if(NOT rc EQUAL 0 OR err MATCHES "ERROR: (AddressSanitizer|UndefinedBehaviorSanitizer|libFuzzer)"
   OR err MATCHES "runtime error:")
  message(FATAL_ERROR "${NAME} failed (exit ${rc}):\n${err}")
endif()
if(NOT runs OR runs LESS 1000)
  message(FATAL_ERROR "${NAME} ran ${runs} inputs in ${SECONDS} s; expected thousands:\n${err}")
endif()
message(STATUS "${NAME}: ${runs} inputs in ${SECONDS} s, no crash and no sanitizer report")
