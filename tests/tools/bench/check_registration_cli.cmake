# Runs bench-registration: -DEXE=<program> -DWORK=<scratch dir>
execute_process(COMMAND ${EXE} --help RESULT_VARIABLE rc OUTPUT_VARIABLE help)
if(NOT rc EQUAL 0 OR NOT help MATCHES "--stops N" OR NOT help MATCHES "--csv FILE" OR
   NOT help MATCHES "--true-ranges WHAT" OR NOT help MATCHES "--guess-yaw-error-rad E" OR
   NOT help MATCHES "--guess-slide-m S" OR
   NOT help MATCHES "--max-iterations N")
  message(FATAL_ERROR "--help: exit ${rc}, output:\n${help}")
endif()

execute_process(COMMAND ${EXE} --seeds 0 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--seeds wants")
  message(FATAL_ERROR "bad --seeds: exit ${rc}, message: ${err}")
endif()

execute_process(COMMAND ${EXE} --seeds RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--seeds needs a value")
  message(FATAL_ERROR "missing value: exit ${rc}, message: ${err}")
endif()
execute_process(COMMAND ${EXE} --level 3 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--level wants")
  message(FATAL_ERROR "bad --level: exit ${rc}, message: ${err}")
endif()
execute_process(COMMAND ${EXE} --surface mesh RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--surface wants")
  message(FATAL_ERROR "bad --surface: exit ${rc}, message: ${err}")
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
if(NOT n EQUAL 5 OR NOT header MATCHES "^seed,motion,start,.*,true_dtheta_rad,predicted_dtheta_rad,true_dpitch_rad,true_droll_rad,error_dx_m,.*,error_dtheta_rad,iterations,converged,resolution_m,max_distance_m$")
  message(FATAL_ERROR "good run: ${n} CSV lines (expected 5), header '${header}'")
endif()
list(GET lines 1 row)
if(NOT row MATCHES ",[0-9]+,(yes|no),[0-9.]+,[0-9.]+$")
  message(FATAL_ERROR "good run: a CSV row lacks iterations, converged, D, D_max: '${row}'")
endif()
execute_process(COMMAND ${EXE} --true-ranges mud RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--true-ranges wants")
  message(FATAL_ERROR "bad --true-ranges: exit ${rc}, message: ${err}")
endif()
# With every point on the true surface the drive of the same stops registers from the true motion
# to within a centimetre (1.7 cm off with the stereo's own points).
execute_process(COMMAND ${EXE} --seeds 1 --stops 2 --true-ranges all RESULT_VARIABLE rc
                OUTPUT_VARIABLE table ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT table MATCHES "true ranges all" OR
   NOT table MATCHES "drive +truth +1 +0\\.00[0-9]+ ")
  message(FATAL_ERROR "--true-ranges all: exit ${rc}, output:\n${table}\n${err}")
endif()
execute_process(COMMAND ${EXE} --guess-yaw-error-rad 0.7 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--guess-yaw-error-rad wants")
  message(FATAL_ERROR "bad --guess-yaw-error-rad: exit ${rc}, message: ${err}")
endif()
execute_process(COMMAND ${EXE} --guess-yaw-error-rad "" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--guess-yaw-error-rad wants")
  message(FATAL_ERROR "empty --guess-yaw-error-rad: exit ${rc}, message: ${err}")
endif()
# Stops on low rocks: every second pose has a wheel on a rock 3-8 cm high, so pitch or roll change.
execute_process(COMMAND ${EXE} --seeds 1 --stops 2 --stops-on-low-rocks --csv ${out}
                RESULT_VARIABLE rc OUTPUT_VARIABLE table ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT table MATCHES "stops on low rocks" OR NOT table MATCHES "drive +truth +1 ")
  message(FATAL_ERROR "--stops-on-low-rocks: exit ${rc}, output:\n${table}\n${err}")
endif()
# The drive onto the rock tilts the rover by 0.02 rad or more (stops anywhere: under 0.005 here).
file(STRINGS ${out} lines)
list(GET lines 3 row)
string(REPLACE "," ";" fields "${row}")
list(GET fields 11 dpitch)
list(GET fields 12 droll)
if(NOT dpitch MATCHES "^-?0\\.(0[2-9]|[1-9])" AND NOT droll MATCHES "^-?0\\.(0[2-9]|[1-9])")
  message(FATAL_ERROR "--stops-on-low-rocks: the drive changed pitch and roll by under 0.02 rad: '${row}'")
endif()
execute_process(COMMAND ${EXE} --max-iterations 0 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--max-iterations wants")
  message(FATAL_ERROR "bad --max-iterations: exit ${rc}, message: ${err}")
endif()
# An unmodelled heading slip of 0.12 rad: the prediction (the "wheels" rows) is that far off on
# both stops (0.0017 and 0.0045 rad without it), which registration then has to make up.
execute_process(COMMAND ${EXE} --seeds 1 --stops 2 --guess-yaw-error-rad 0.12 RESULT_VARIABLE rc
                OUTPUT_VARIABLE table ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT table MATCHES "guess yaw error 0\\.120 rad" OR
   NOT table MATCHES "turn +wheels +1 +[0-9.]+ +[0-9.]+ +0\\.1[0-9]+ " OR
   NOT table MATCHES "drive +wheels +1 +[0-9.]+ +[0-9.]+ +0\\.1[0-9]+ ")
  message(FATAL_ERROR "--guess-yaw-error-rad 0.12: exit ${rc}, output:\n${table}\n${err}")
endif()
foreach(bad 0.6 -0.1 "" 1x)
  execute_process(COMMAND ${EXE} --guess-slide-m "${bad}" RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "--guess-slide-m wants")
    message(FATAL_ERROR "bad --guess-slide-m '${bad}': exit ${rc}, message: ${err}")
  endif()
endforeach()
# A slide of 0.25 m the prediction does not know of: the "wheels" rows are that far off sideways
# on both stops (a few millimetres without it).
execute_process(COMMAND ${EXE} --seeds 1 --stops 2 --guess-slide-m 0.25 RESULT_VARIABLE rc
                OUTPUT_VARIABLE table ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT table MATCHES "guess slide 0\\.250 m" OR
   NOT table MATCHES "turn +wheels +1 +[0-9.]+ +0\\.2[0-9]+ " OR
   NOT table MATCHES "drive +wheels +1 +[0-9.]+ +0\\.2[0-9]+ ")
  message(FATAL_ERROR "--guess-slide-m 0.25: exit ${rc}, output:\n${table}\n${err}")
endif()
message(STATUS "bench-registration: help, bad arguments and short runs behave")
