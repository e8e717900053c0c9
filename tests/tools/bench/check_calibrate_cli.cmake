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

# Two 20 cm drives that realise 14 cm and yaw 0.01 rad each, and one turn of 0.2 rad by the
# wheels that realises 0.1 rad: slip 0.3 driving, 0.5 turning, veer 0.02 / 0.28 rad/m.
set(good ${WORK}/calibrate_good.csv)
file(WRITE ${good} "iteration,true_x_m,true_y_m,true_theta_rad,filter_x_m,dr_x_m,dr_y_m,dr_theta_rad,step\n"
                   "0,0,0,0,0,0,0,0,forward\n"
                   "1,0.14,0,0.01,0,0.2,0,0,turn_left\n"
                   "2,0.14,0,0.11,0,0.2,0,0.2,forward\n"
                   "3,0.2791539,0.0153690,0.12,0,0.3960133,0.0397339,0.2,none\n")
execute_process(COMMAND ${EXE} ${good} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "2 forward steps, 1 turns in place, 0 gaps" OR
   NOT out MATCHES "drive_slip +0\\.300" OR NOT out MATCHES "veer_rad_per_m +0\\.0714" OR
   NOT out MATCHES "turn_slip +0\\.500")
  message(FATAL_ERROR "known slip: exit ${rc}, output:\n${out}\n${err}")
endif()
# The same file behind a blank line still reads (the header is the first line with text).
set(blank ${WORK}/calibrate_blank_first.csv)
file(READ ${good} good_text)
file(WRITE ${blank} "\n${good_text}")
execute_process(COMMAND ${EXE} ${blank} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "drive_slip +0\\.300")
  message(FATAL_ERROR "leading blank line: exit ${rc}, output:\n${out}\n${err}")
endif()

# Drives that realise 13 and 15 cm of 20: 1 cm rms along the track about the mean, and Q per psi
# 2 (0.01 m)^2 over 2 x 0.2 m / 0.065 m of psi = 3.25e-05 m^2.
set(noisy ${WORK}/calibrate_noisy.csv)
file(WRITE ${noisy} "iteration,true_x_m,true_y_m,true_theta_rad,dr_x_m,dr_y_m,dr_theta_rad,step\n"
                    "0,0,0,0,0,0,0,forward\n"
                    "1,0.13,0,0,0.2,0,0,forward\n"
                    "2,0.28,0,0,0.4,0,0,turn_left\n"
                    "3,0.28,0,0.1,0.4,0,0.2,none\n")
execute_process(COMMAND ${EXE} ${noisy} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "along 0\\.0100 m" OR NOT out MATCHES "q_per_psi +3\\.25e-05 " OR
   NOT out MATCHES "psi 0\\.62 rad")
  message(FATAL_ERROR "known spread: exit ${rc}, output:\n${out}\n${err}")
endif()

# Bad rows and a file without steps name the file and fail.
set(header "iteration,true_x_m,true_y_m,true_theta_rad,dr_x_m,dr_y_m,dr_theta_rad,step")
set(cases "no_dead_reckoning|iteration,true_x_m,true_y_m,true_theta_rad,step\n0,0,0,0,forward\n|: no column 'dr_x_m'"
          "only_header|${header}\n|no forward step or turn"
          "not_a_number|${header}\n0,x,0,0,0,0,0,forward\n|:2: column 'true_x_m'"
          "half_iteration|${header}\n0.5,0,0,0,0,0,0,forward\n|:2: iteration '0.5' is not a whole")
foreach(c IN LISTS cases)
  string(REPLACE "|" ";" parts "${c}")
  list(GET parts 0 name)
  list(GET parts 1 text)
  list(GET parts 2 expect)
  set(f ${WORK}/calibrate_${name}.csv)
  string(REPLACE "\\n" "\n" text "${text}")
  file(WRITE ${f} "${text}")
  execute_process(COMMAND ${EXE} ${f} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 1 OR NOT err MATCHES "calibrate_${name}.csv" OR NOT err MATCHES "${expect}")
    message(FATAL_ERROR "${name}: exit ${rc}, message: ${err}")
  endif()
endforeach()
message(STATUS "bench-calibrate: help, bad input, a known slip and a known spread behave")
