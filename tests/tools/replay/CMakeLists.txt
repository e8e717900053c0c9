rovernav_add_unit_test(tools_replay SOURCES test_replay.cpp LIBS replay_core)
# The built program itself: --help succeeds, bad input fails naming the line, a good run writes.
add_test(NAME tools_replay_cli
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:rovernav-replay>
                 -DDATA=${PROJECT_SOURCE_DIR}/tests/data/replay -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.cmake)
set_tests_properties(tools_replay_cli PROPERTIES LABELS "tools" TIMEOUT 60)
