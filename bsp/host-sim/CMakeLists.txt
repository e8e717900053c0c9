# The flight software as a host process (software in the loop).
# The topology (every flight component instance) is a library so that the bench links the same one.
# The simulated hardware (world, rover, cameras): host_sim_models.
add_subdirectory(sim)

# HAL backends on the simulated hardware.
add_library(host_sim_devices STATIC sim_devices.cpp)
target_include_directories(host_sim_devices PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(host_sim_devices PUBLIC hal host_sim_models)
target_compile_options(host_sim_devices PRIVATE -O2)

add_library(host_sim_topology STATIC topology.cpp)
target_include_directories(host_sim_topology PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(host_sim_topology PUBLIC fsw_commanding fsw_telemetry fsw_navigation fsw_guidance fsw_localisation
                      fsw_motion fsw_heartbeat fsw_sched fsw_events host_sim_devices platform)

add_executable(rovernav-host-sim main.cpp)
target_link_libraries(rovernav-host-sim PRIVATE host_sim_topology)
