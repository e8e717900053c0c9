# rovernav-register run as a program on good and bad files (exit codes and messages).
rovernav_add_unit_test(tools_register SOURCES test_register_tool.cpp
                       LIBS register_support tools_common)
target_compile_definitions(test_tools_register PRIVATE
                           ROVERNAV_REGISTER_TOOL="$<TARGET_FILE:rovernav-register>")
add_dependencies(test_tools_register rovernav-register)
