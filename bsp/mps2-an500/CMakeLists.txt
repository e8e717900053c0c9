# The flight image for QEMU's mps2-an500 (Cortex-M7).
# RAM budget of the flight software on this board: 3 MiB of the 4 MiB SSRAM2/3 data RAM.
set(MPS2_AN500_RAM_BUDGET_BYTES 3145728)
add_executable(rovernav_flight startup.cpp board.cpp topology.cpp main.cpp)
set_target_properties(rovernav_flight PROPERTIES SUFFIX ".elf")
target_include_directories(rovernav_flight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rovernav_flight PRIVATE fsw_navigation fsw_heartbeat fsw_sched fsw_events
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
