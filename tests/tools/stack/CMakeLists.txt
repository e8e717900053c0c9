rovernav_add_unit_test(tools_stack SOURCES test_stack.cpp LIBS stack_core LABELS tools)
