# Tests of the host-sim board's simulated hardware (bsp/host-sim/sim) and its HAL backends.
rovernav_add_unit_test(host_sim_world SOURCES test_world.cpp LIBS host_sim_models)
# The rover is driven by the bench's scripted steps and checked against its reference dead
# reckoner (tools/bench), hence bench_support.
rovernav_add_unit_test(host_sim_rover SOURCES test_rover.cpp LIBS host_sim_models bench_support)
rovernav_add_unit_test(host_sim_render SOURCES test_render.cpp LIBS host_sim_models)
rovernav_add_unit_test(host_sim_devices SOURCES test_sim_devices.cpp LIBS host_sim_devices)
