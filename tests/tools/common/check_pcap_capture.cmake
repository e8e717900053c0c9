# A capture from the pcap writer decodes in tshark as sent, and the check script catches each
# kind of disagreement: -DEXE=<pcap_link_capture> -DCHECK=<check_pcap_tshark.cmake>
# -DWORK=<scratch dir> [-DTSHARK=<tshark>]
cmake_minimum_required(VERSION 3.25)
set(prefix ${WORK}/link)
file(REMOVE ${prefix}.pcap ${prefix}.csv)
execute_process(COMMAND ${EXE} ${prefix} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${prefix}.pcap OR NOT EXISTS ${prefix}.csv)
  message(FATAL_ERROR "pcap_link_capture: exit ${rc}: ${err}")
endif()
set(tshark_arg "")
if(DEFINED TSHARK)
  set(tshark_arg -DTSHARK=${TSHARK})
endif()

# Runs the check on pcap and csv (extra -D arguments after them); `expect` is PASS or a regex
# that the failure message must match.
function(run_check name pcap csv expect)
  execute_process(COMMAND ${CMAKE_COMMAND} ${tshark_arg} -DPCAP=${pcap} -DCSV=${csv} ${ARGN}
                          -P ${CHECK}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(expect STREQUAL "PASS")
    if(NOT rc EQUAL 0 OR NOT out MATCHES "decode as listed")
      message(FATAL_ERROR "${name}: the check should pass, exit ${rc}:\n${out}${err}")
    endif()
  elseif(rc EQUAL 0 OR NOT err MATCHES "${expect}")
    message(FATAL_ERROR "${name}: the check should fail matching '${expect}', exit ${rc}:\n${out}${err}")
  endif()
  message(STATUS "${name}: as expected")
endfunction()

file(STRINGS ${prefix}.csv lines)
# Writes ${WORK}/<name>.csv: the listing with data row `row` (0-based) set to `text`, or
# removed when text is DROP.
function(edit_row name row text)
  math(EXPR at "${row} + 1")
  set(edited ${lines})
  list(REMOVE_AT edited ${at})
  if(NOT text STREQUAL "DROP")
    list(INSERT edited ${at} "${text}")
  endif()
  list(JOIN edited "\n" body)
  file(WRITE ${WORK}/${name}.csv "${body}\n")
endfunction()
# Writes ${WORK}/<name>.csv with field `field` (0-based) of data row `row` set to `value`.
function(edit_field name row field value)
  math(EXPR at "${row} + 1")
  list(GET lines ${at} line)
  string(REPLACE "," ";" fields "${line}")
  list(REMOVE_AT fields ${field})
  list(INSERT fields ${field} "${value}")
  list(JOIN fields "," line)
  edit_row(${name} ${row} "${line}")
endfunction()

run_check(good ${prefix}.pcap ${prefix}.csv PASS)

edit_field(wrong_apid 3 2 18)
run_check(wrong_apid ${prefix}.pcap ${WORK}/wrong_apid.csv "packet 3 \\(frame 4,[^\n]*: apid: 17 decoded, 18 in")
edit_field(wrong_count 4 3 0)
run_check(wrong_count ${prefix}.pcap ${WORK}/wrong_count.csv "packet 4 \\(frame 5,[^\n]*: sequence_count: 16383 decoded, 0 in")
edit_field(wrong_bytes 11 4 1023)
run_check(wrong_bytes ${prefix}.pcap ${WORK}/wrong_bytes.csv "packet 11 \\(frame 12,[^\n]*: packet_bytes: packet data length 1017 decoded, 1016")
edit_field(wrong_direction 1 1 tm)
run_check(wrong_direction ${prefix}.pcap ${WORK}/wrong_direction.csv "packet 1 \\(frame 2,[^\n]*: direction: UDP destination port 50001 decoded, 50000")
edit_field(wrong_time 6 0 2.0)
run_check(wrong_time ${prefix}.pcap ${WORK}/wrong_time.csv "packet 6 \\(frame 7,[^\n]*: board_time_s")
list(LENGTH lines line_count)
math(EXPR last_row "${line_count} - 2")
edit_row(missing_last ${last_row} DROP)
run_check(missing_last ${prefix}.pcap ${WORK}/missing_last.csv "count: tshark decodes 15 packets, the listing has 14")
edit_row(missing_middle 2 DROP)
run_check(missing_middle ${prefix}.pcap ${WORK}/missing_middle.csv "packet 2 \\(frame 3,[^\n]*: apid")
file(WRITE ${WORK}/bad_header.csv "time_s,direction,apid,sequence_count,packet_bytes\n")
run_check(bad_header ${prefix}.pcap ${WORK}/bad_header.csv "header is 'time_s,")
run_check(other_ports ${prefix}.pcap ${prefix}.csv "packet 0 \\(frame 1,[^\n]*: not dissected as CCSDS"
          -DTM_PORT=50002 -DTC_PORT=50003)
run_check(truncated ${prefix}_truncated.pcap ${prefix}_truncated.csv
          "packet 2 \\(frame 3,[^\n]*: tshark reports it malformed or in error: Length field value is greater")
run_check(short ${prefix}_short.pcap ${prefix}_short.csv
          "packet 2 \\(frame 3,[^\n]*: tshark reports it malformed[^\n]*needs at least 16 bytes and this packet has 14")
run_check(bad_checksums ${prefix}_badsum.pcap ${prefix}_badsum.csv
          "packet 0 \\(frame 1,[^\n]*: tshark reports it malformed or in error:[^\n]*\n[^\n]*packet 1 \\(frame 2,[^\n]*: tshark reports it malformed or in error:")
message(STATUS "check_pcap_capture: the capture decodes as sent; every wrong listing is caught")
