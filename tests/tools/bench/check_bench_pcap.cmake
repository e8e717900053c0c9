# A short bench trial with its link captured: every packet both ways decodes in tshark as the
# bench's own listing says it was sent (tests/tools/check_pcap_tshark.cmake).
set(out ${WORK}/bench_pcap)
file(REMOVE_RECURSE ${out})
execute_process(COMMAND ${EXE} --scenario obstructed --level 16 --iterations 4 --seed 1
                        --landmarks 1 --out ${out} --pcap ${out}/link.pcap
                RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rovernav-bench failed (${rc}):\n${stderr}")
endif()
foreach(f link.pcap obstructed_link.csv obstructed.csv)
  if(NOT EXISTS ${out}/${f})
    message(FATAL_ERROR "rovernav-bench --pcap did not write ${f}")
  endif()
endforeach()
file(STRINGS ${out}/obstructed_link.csv rows)
list(LENGTH rows n)
# The setup's commands, their acknowledgements, four records and housekeeping at the least.
if(n LESS 30)
  message(FATAL_ERROR "the link listing holds only ${n} lines")
endif()
set(tshark_arg "")
if(TSHARK)
  set(tshark_arg -DTSHARK=${TSHARK})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -DPCAP=${out}/link.pcap -DCSV=${out}/obstructed_link.csv
                        ${tshark_arg} -P ${CHECK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE check_out ERROR_VARIABLE check_err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the capture does not decode as listed:\n${check_out}${check_err}")
endif()
message(STATUS "${check_out}${check_err}")
