rovernav_add_unit_test(tools_common_image_io SOURCES test_image_io.cpp test_cahvor_file.cpp
                       LIBS tools_common fsw_camera)
rovernav_add_unit_test(tools_common_point_cloud_io SOURCES test_point_cloud_io.cpp LIBS tools_common)
rovernav_add_unit_test(tools_common_csv SOURCES test_csv.cpp LIBS tools_common)
rovernav_add_unit_test(tools_common_args SOURCES test_args.cpp LIBS tools_common)
rovernav_add_unit_test(tools_common_pcap_writer SOURCES test_pcap_writer.cpp
                       LIBS tools_common fsw_ccsds)

# A capture of space packets from fsw/ccsds decodes in Debian's tshark as sent, and the check
# script (tests/tools/check_pcap_tshark.cmake) fails on each kind of wrong listing.
add_executable(pcap_link_capture pcap_link_capture.cpp)
target_link_libraries(pcap_link_capture PRIVATE tools_common fsw_ccsds)
find_program(TSHARK tshark)
set(tshark_arg "")
if(TSHARK)
  set(tshark_arg -DTSHARK=${TSHARK})  # else the check fails and says how to install it
endif()
add_test(NAME tools_common_pcap_tshark
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:pcap_link_capture>
                 -DCHECK=${PROJECT_SOURCE_DIR}/tests/tools/check_pcap_tshark.cmake
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR} ${tshark_arg}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_pcap_capture.cmake)
set_tests_properties(tools_common_pcap_tshark PROPERTIES LABELS "tools" TIMEOUT 120)
