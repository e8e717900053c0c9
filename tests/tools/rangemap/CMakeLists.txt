rovernav_add_unit_test(tools_rangemap SOURCES test_rangemap_tool.cpp LIBS rangemap_core
                       LABELS tools)
target_compile_definitions(test_tools_rangemap PRIVATE
  ROVERNAV_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")
# The built program itself: --help succeeds, a missing file fails naming it, a good run writes.
add_test(NAME tools_rangemap_cli
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:rovernav-rangemap>
                 -DDATA=${PROJECT_SOURCE_DIR}/tests/data/stereo -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set_tests_properties(tools_rangemap_cli PROPERTIES LABELS "tools" TIMEOUT 60)
