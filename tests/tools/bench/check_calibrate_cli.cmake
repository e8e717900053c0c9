# Runs bench-calibrate: -DEXE=<program> -DWORK=<scratch dir>
execute_process(COMMAND ${EXE} --help RESULT_VARIABLE rc OUTPUT_VARIABLE help)
if(NOT rc EQUAL 0 OR NOT help MATCHES "TRIAL_CSV" OR NOT help MATCHES "q_turn_per_psi")
  message(FATAL_ERROR "--help: exit ${rc}, output:\n${help}")
endif()
execute_process(COMMAND ${EXE} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "no trial CSV")
  message(FATAL_ERROR "no arguments: exit ${rc}, message: ${err}")
endif()
execute_process(COMMAND ${EXE} ${WORK}/no-such.csv RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "no-such.csv")
  message(FATAL_ERROR "missing file: exit ${rc}, message: ${err}")
endif()
set(bad ${WORK}/calibrate_bad.csv)
file(WRITE ${bad} "iteration,true_x_m,true_y_m,true_theta_rad,step\n0,0,0,0,forward\n")
execute_process(COMMAND ${EXE} ${bad} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "calibrate_bad.csv: no column 'dr_x_m'")
  message(FATAL_ERROR "CSV without dead reckoning: exit ${rc}, message: ${err}")
endif()

# Two 20 cm drives that realise 14 cm and yaw 0.01 rad each, and one turn of 0.2 rad by the
# wheels that realises 0.1 rad: slip 0.3 driving, 0.5 turning, veer 0.02 / 0.28 rad/m.
set(good ${WORK}/calibrate_good.csv)
file(WRITE ${good} "iteration,true_x_m,true_y_m,true_theta_rad,filter_x_m,dr_x_m,dr_y_m,dr_theta_rad,step\n"
                   "0,0,0,0,0,0,0,0,forward\n"
                   "1,0.14,0,0.01,0,0.2,0,0,turn_left\n"
                   "2,0.14,0,0.11,0,0.2,0,0.2,forward\n"
                   "3,0.2791539,0.0153690,0.12,0,0.3960133,0.0397339,0.2,none\n")
execute_process(COMMAND ${EXE} ${good} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "2 forward steps, 1 turns" OR
   NOT out MATCHES "drive_slip +0\\.300" OR NOT out MATCHES "veer_rad_per_m +0\\.0714" OR
   NOT out MATCHES "turn_slip +0\\.500")
  message(FATAL_ERROR "known slip: exit ${rc}, output:\n${out}\n${err}")
endif()
message(STATUS "bench-calibrate: help, bad input and a known slip behave")
