find_program(CLANG_FORMAT NAMES clang-format clang-format-14 REQUIRED)
add_test(NAME format_check
         COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT} -DROOT=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
set_tests_properties(format_check PROPERTIES LABELS "lint" TIMEOUT 120)
