# The software-in-the-loop board's simulated hardware (host only): the pit, the rover on it with
# slip, the stereo rig and the renderer, tied together by the Simulator; headers under
# include/host_sim/sim/, namespace rovernav::sim. The board's HAL backends (host_sim_devices) drive
# it; tools/bench runs trials on it. Compiled with -O2 even in Debug trees because CTest runs a
# closed-loop regression there.
add_library(host_sim_models STATIC
  src/world.cpp
  src/rover.cpp
  src/renderer.cpp
  src/stereo_rig.cpp
  src/simulator.cpp)
target_include_directories(host_sim_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(host_sim_models PUBLIC fsw_camera fsw_config fsw_geometry hal Eigen3::Eigen)
target_compile_options(host_sim_models PRIVATE -O2)
