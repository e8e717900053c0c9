# Checks of the linked flight image: no heap, and it boots and runs on the emulated board.
add_test(NAME flight_no_heap
         COMMAND ${CMAKE_COMMAND} -DNM=arm-none-eabi-nm -DELF=$<TARGET_FILE:rovernav_flight>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_heap.cmake)
find_program(QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
add_test(NAME flight_boot_qemu
         COMMAND ${CMAKE_COMMAND} -DQEMU=${QEMU_SYSTEM_ARM} -DELF=$<TARGET_FILE:rovernav_flight>
                 -DMODE=demo -P ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu.cmake)
add_test(NAME flight_fail_assert_qemu
         COMMAND ${CMAKE_COMMAND} -DQEMU=${QEMU_SYSTEM_ARM} -DELF=$<TARGET_FILE:rovernav_flight>
                 -DMODE=fail-assert -P ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu.cmake)
set_tests_properties(flight_no_heap flight_boot_qemu flight_fail_assert_qemu
                     PROPERTIES LABELS "flight" TIMEOUT 120)
# Each stage's instructions on the board against its budget (fsw/config/budget_config.hpp).
add_test(NAME flight_board_budget
         COMMAND ${CMAKE_COMMAND} -DQEMU=${QEMU_SYSTEM_ARM} -DELF=$<TARGET_FILE:rovernav_board_bench>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_board_budget.cmake)
set_tests_properties(flight_board_budget PROPERTIES LABELS "flight;budget" TIMEOUT 600)
