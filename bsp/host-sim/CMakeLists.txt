# The flight software as a host process (software in the loop).
add_executable(rovernav-host-sim topology.cpp main.cpp)
target_include_directories(rovernav-host-sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rovernav-host-sim PRIVATE fsw_heartbeat fsw_sched fsw_events hal_null platform)
