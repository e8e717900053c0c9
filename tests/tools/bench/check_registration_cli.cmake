# Runs bench-registration: -DEXE=<program> -DWORK=<scratch dir>
execute_process(COMMAND ${EXE} --help RESULT_VARIABLE rc OUTPUT_VARIABLE help)
if(NOT rc EQUAL 0 OR NOT help MATCHES "--stops N" OR NOT help MATCHES "--csv FILE")
  message(FATAL_ERROR "--help: exit ${rc}, output:\n${help}")
endif()

execute_process(COMMAND ${EXE} --seeds 0 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--seeds wants")
  message(FATAL_ERROR "bad --seeds: exit ${rc}, message: ${err}")
endif()

set(missing ${WORK}/no-such-dir/registration.csv)
execute_process(COMMAND ${EXE} --seeds 1 --stops 2 --csv ${missing} RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "no-such-dir/registration.csv")
  message(FATAL_ERROR "unwritable --csv: exit ${rc}, message: ${err}")
endif()

# Two stops (a turn and a drive), each registered from the prediction and from the truth.
set(out ${WORK}/registration.csv)
file(REMOVE ${out})
execute_process(COMMAND ${EXE} --seeds 1 --stops 2 --csv ${out} RESULT_VARIABLE rc
                OUTPUT_VARIABLE table ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT table MATCHES "turn +predicted +1 " OR NOT table MATCHES "drive +truth +1 ")
  message(FATAL_ERROR "good run: exit ${rc}, output:\n${table}\n${err}")
endif()
file(STRINGS ${out} lines)
list(LENGTH lines n)
list(GET lines 0 header)
if(NOT n EQUAL 5 OR NOT header MATCHES "^seed,motion,start,.*,error_dtheta_rad$")
  message(FATAL_ERROR "good run: ${n} CSV lines (expected 5), header '${header}'")
endif()
message(STATUS "bench-registration: help, bad arguments and a short run behave")
