# Runs the rovernav-rangemap program: -DEXE=<program> -DDATA=<tests/data/stereo> -DWORK=<dir>
execute_process(COMMAND ${EXE} --help RESULT_VARIABLE rc OUTPUT_VARIABLE help)
if(NOT rc EQUAL 0 OR NOT help MATCHES "--out-matches" OR NOT help MATCHES "--rectified")
  message(FATAL_ERROR "--help: exit ${rc}, output:\n${help}")
endif()

set(csv ${WORK}/cli_matches.csv)
file(REMOVE ${csv})
execute_process(COMMAND ${EXE} --left ${DATA}/cones/left.pgm --right ${DATA}/cones/right.pgm
                        --rectified --disparity 0,64 --level 16 --out-matches ${csv}
                RESULT_VARIABLE rc OUTPUT_VARIABLE summary ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${csv} OR NOT summary MATCHES "candidates: [0-9]+  accepted")
  message(FATAL_ERROR "good run: exit ${rc}: ${err}${summary}")
endif()
file(STRINGS ${csv} lines LIMIT_COUNT 1)
if(NOT lines STREQUAL "xl_px,yl_px,xr_px,yr_px,score,level")
  message(FATAL_ERROR "good run: header '${lines}'")
endif()

file(REMOVE ${csv})
execute_process(COMMAND ${EXE} --left ${WORK}/no_such.pgm --right ${DATA}/cones/right.pgm
                        --rectified --disparity 0,64 --out-matches ${csv}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "no_such.pgm" OR EXISTS ${csv})
  message(FATAL_ERROR "missing file: exit ${rc}, message: ${err}")
endif()
message(STATUS "rovernav-rangemap: help, good run and a missing file behave")
