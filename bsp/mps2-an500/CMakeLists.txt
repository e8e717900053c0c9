# The flight image for QEMU's mps2-an500 (Cortex-M7).
# RAM budget of the flight software (data + bss + stack): 1 MiB, what a radiation-hardened
# board of the class gives it (DESIGN.md budgets), of the emulated board's 4 MiB; the link fails
# above it.
set(MPS2_AN500_RAM_BUDGET_BYTES 1048576)
add_executable(rovernav_flight startup.cpp board.cpp topology.cpp main.cpp)
set_target_properties(rovernav_flight PROPERTIES SUFFIX ".elf")
target_include_directories(rovernav_flight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rovernav_flight PRIVATE fsw_commanding fsw_telemetry fsw_navigation fsw_heartbeat fsw_sched fsw_events
                      hal_null hal_loopback platform)
target_link_options(rovernav_flight PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld
                    -Wl,--defsym=RAM_BUDGET=${MPS2_AN500_RAM_BUDGET_BYTES}
                    -Wl,-Map=$<TARGET_FILE_DIR:rovernav_flight>/rovernav_flight.map)
set_target_properties(rovernav_flight PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld)
add_custom_command(TARGET rovernav_flight POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:rovernav_flight> -DSIZE=arm-none-eabi-size
          -DBUDGET=${MPS2_AN500_RAM_BUDGET_BYTES}
          -P ${PROJECT_SOURCE_DIR}/toolchains/print_image_size.cmake
  VERBATIM)
set(ROVERNAV_FLIGHT_ELF $<TARGET_FILE:rovernav_flight> PARENT_SCOPE)

# Worst-case stack of each context against the budgets of stack.cfg (tools/stack).
include(${PROJECT_SOURCE_DIR}/toolchains/stack_check.cmake)
rovernav_stack_check(rovernav_flight CONFIGS ${CMAKE_CURRENT_SOURCE_DIR}/stack.cfg
                     ${CMAKE_CURRENT_SOURCE_DIR}/stack_flight.cfg)

# The board benchmark image: the same toolchain, flags, startup and board drivers, with each
# flight stage run once on the bench's stereo pairs and camera models linked into flash
# (tests/data/board). It is not flight software: its RAM holds a second set of stage buffers.
set(MPS2_AN500_BENCH_RAM_BYTES 3670016)
set(board_data ${PROJECT_SOURCE_DIR}/tests/data/board)
set(board_data_files ${board_data}/stop0_left.pgm ${board_data}/stop0_right.pgm
                     ${board_data}/stop1_left.pgm ${board_data}/stop1_right.pgm
                     ${board_data}/left.cahvor ${board_data}/right.cahvor)
set(board_data_cpp ${CMAKE_CURRENT_BINARY_DIR}/board_bench_data.cpp)
add_custom_command(OUTPUT ${board_data_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${board_data_cpp}
          "-DPGMS=stop0_left=${board_data}/stop0_left.pgm|stop0_right=${board_data}/stop0_right.pgm|stop1_left=${board_data}/stop1_left.pgm|stop1_right=${board_data}/stop1_right.pgm"
          "-DTEXTS=left_cahvor=${board_data}/left.cahvor|right_cahvor=${board_data}/right.cahvor"
          -P ${PROJECT_SOURCE_DIR}/toolchains/embed_files.cmake
  DEPENDS ${board_data_files} ${PROJECT_SOURCE_DIR}/toolchains/embed_files.cmake
  COMMENT "Embedding the board benchmark's stereo pairs and camera models"
  VERBATIM)
add_executable(rovernav_board_bench startup.cpp board.cpp bench/bench_main.cpp ${board_data_cpp})
set_target_properties(rovernav_board_bench PROPERTIES SUFFIX ".elf")
target_include_directories(rovernav_board_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rovernav_board_bench PRIVATE fsw_navigation platform)
target_link_options(rovernav_board_bench PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld
                    -Wl,--defsym=RAM_BUDGET=${MPS2_AN500_BENCH_RAM_BYTES})
set_target_properties(rovernav_board_bench PROPERTIES
                      LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld)
rovernav_stack_check(rovernav_board_bench CONFIGS ${CMAKE_CURRENT_SOURCE_DIR}/stack.cfg
                     ${CMAKE_CURRENT_SOURCE_DIR}/bench/stack_bench.cfg)
