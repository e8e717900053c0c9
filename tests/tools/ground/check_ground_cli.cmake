# rovernav-ground's command line: a true --help, refusals of bad input with a non-zero exit and
# nothing written, and a short session whose outputs and capture are whole.
set(out ${WORK}/ground_cli)
file(REMOVE_RECURSE ${out})
file(MAKE_DIRECTORY ${out})

execute_process(COMMAND ${EXE} --help RESULT_VARIABLE rc OUTPUT_VARIABLE help)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "--help exited ${rc}")
endif()
foreach(word no_op set_goal add_obstacle clear_obstacles list_obstacles set_mode stop set_filter
             set_range_map set_landmarks request_range_map set_pose set_workspace add_landmark
             add_line_landmark clear_landmarks set_pose_margin malformed --script --command --pcap --duration)
  string(FIND "${help}" "${word}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "--help does not mention ${word}")
  endif()
endforeach()

function(expect_refusal what expected)
  execute_process(COMMAND ${EXE} ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(rc EQUAL 0)
    message(FATAL_ERROR "${what}: exited 0")
  endif()
  string(FIND "${err}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: the message '${err}' lacks '${expected}'")
  endif()
endfunction()

file(WRITE ${out}/bad.txt "0 set_goal 1 2\n1.5 set_goal 1\n")
expect_refusal("a bad script line" "bad.txt:2: usage: set_goal" --script ${out}/bad.txt --out ${out}/x)
expect_refusal("a missing script" "cannot open the script" --script ${out}/none.txt --out ${out}/x)
expect_refusal("nothing to send" "nothing to send" --out ${out}/x)
expect_refusal("an unknown option" "unknown option --fly" --fly 1)
expect_refusal("a bad duration" "--duration takes seconds" --command no_op --duration -3)
file(WRITE ${out}/short.key "0123456789")
expect_refusal("a short key" "a key is 32 bytes, this file has 10" --command no_op --key ${out}/short.key --out ${out}/x)
if(EXISTS ${out}/x/acks.csv)
  message(FATAL_ERROR "a refused run wrote outputs")
endif()

# A short session: two commands, ten simulated seconds, captured.
execute_process(COMMAND ${EXE} --command "set_goal 8 2.3" --command "list_obstacles" --duration 10
                        --quiet --out ${out}/run --pcap ${out}/run.pcap
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "a short session failed (${rc}): ${err}")
endif()
foreach(f acks housekeeping navigation events obstacles range_map link commands)
  if(NOT EXISTS ${out}/run/${f}.csv)
    message(FATAL_ERROR "the session did not write ${f}.csv")
  endif()
endforeach()
file(STRINGS ${out}/run/acks.csv acks)
list(LENGTH acks n)
if(NOT n EQUAL 5)  # header, then accepted and completed for each command
  message(FATAL_ERROR "expected 4 acknowledgements, acks.csv has:\n${acks}")
endif()
file(STRINGS ${out}/run/housekeeping.csv hk)
list(LENGTH hk n)
if(n LESS 10)  # one per simulated second
  message(FATAL_ERROR "only ${n} housekeeping lines in 10 s")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -DPCAP=${out}/run.pcap -DCSV=${out}/run/link.csv
                        -DTSHARK=${TSHARK} -P ${CHECK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE check_out ERROR_VARIABLE check_err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the session's capture does not decode as listed:\n${check_out}${check_err}")
endif()
