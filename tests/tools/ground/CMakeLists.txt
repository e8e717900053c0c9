# Tests of the ground tool (tools/ground): scripts, and sessions on the software-in-the-loop board.
rovernav_add_unit_test(ground_session SOURCES test_session.cpp test_script.cpp
                       LIBS ground_session TIMEOUT 600 LABELS bench)
# rovernav-ground's command line: --help, bad input, a short session's outputs and capture.
find_program(TSHARK tshark)
add_test(NAME tools_ground_cli
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:rovernav-ground>
                 -DCHECK=${PROJECT_SOURCE_DIR}/tests/tools/check_pcap_tshark.cmake
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR} -DTSHARK=${TSHARK}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_ground_cli.cmake)
set_tests_properties(tools_ground_cli PROPERTIES LABELS tools TIMEOUT 300)
