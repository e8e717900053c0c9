# Checks of the linked flight image: no heap, and it boots and runs on the emulated board.
add_test(NAME flight_no_heap
         COMMAND ${CMAKE_COMMAND} -DNM=arm-none-eabi-nm -DELF=$<TARGET_FILE:rovernav_flight>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_heap.cmake)
find_program(QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
add_test(NAME flight_boot_qemu
         COMMAND ${CMAKE_COMMAND} -DQEMU=${QEMU_SYSTEM_ARM} -DELF=$<TARGET_FILE:rovernav_flight>
                 -DMODE=demo -DSTACK_REPORT=$<TARGET_PROPERTY:rovernav_flight,ROVERNAV_STACK_REPORT>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu.cmake)
add_test(NAME flight_fail_assert_qemu
         COMMAND ${CMAKE_COMMAND} -DQEMU=${QEMU_SYSTEM_ARM} -DELF=$<TARGET_FILE:rovernav_flight>
                 -DMODE=fail-assert -P ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu.cmake)
# A hung background stage: the watchdog resets the board into safe mode.
add_test(NAME flight_watchdog_qemu
         COMMAND ${CMAKE_COMMAND} -DQEMU=${QEMU_SYSTEM_ARM} -DELF=$<TARGET_FILE:rovernav_flight>
                 -DMODE=hang-background -P ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu.cmake)
set_tests_properties(flight_no_heap flight_boot_qemu flight_fail_assert_qemu flight_watchdog_qemu
                     PROPERTIES LABELS "flight" TIMEOUT 120)
# Each stage's instructions on the board against its budget (fsw/config/budget_config.hpp).
add_test(NAME flight_board_budget
         COMMAND ${CMAKE_COMMAND} -DQEMU=${QEMU_SYSTEM_ARM} -DELF=$<TARGET_FILE:rovernav_board_bench>
                 -DSTACK_REPORT=$<TARGET_PROPERTY:rovernav_board_bench,ROVERNAV_STACK_REPORT>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_board_budget.cmake)
set_tests_properties(flight_board_budget PROPERTIES LABELS "flight;budget" TIMEOUT 600)
# The static stack reports of both images (tools/stack): each context within its budget.
foreach(image rovernav_flight rovernav_board_bench)
  add_test(NAME ${image}_stack_bound
           COMMAND ${CMAKE_COMMAND} -DREPORT=$<TARGET_PROPERTY:${image},ROVERNAV_STACK_REPORT>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_stack_report.cmake)
  set_tests_properties(${image}_stack_bound PROPERTIES LABELS "flight;stack" TIMEOUT 30)
endforeach()
