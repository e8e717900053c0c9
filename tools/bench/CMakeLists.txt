# tools/bench: the bench simulator (host only). bench_sim is the simulated pit, rover, stereo rig
# and renderer, plus the trial output helpers; bsp/host-sim wraps it in HAL backends
# (host_sim_devices). The simulator is compiled with -O2 even in Debug trees because CTest runs a
# closed-loop regression there.
add_library(bench_sim STATIC
  src/world.cpp
  src/rover.cpp
  src/dead_reckoning.cpp
  src/scripted_roam.cpp
  src/trial_output.cpp
  src/renderer.cpp
  src/stereo_rig.cpp
  src/simulator.cpp)
target_include_directories(bench_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bench_sim PUBLIC fsw_camera fsw_config fsw_geometry fsw_motion hal
                      tools_common Eigen3::Eigen)
target_compile_options(bench_sim PRIVATE -O2)

# Simulator checks: slip calibration (dead reckoning vs truth on a scripted roam), render timing,
# camera model files.
add_executable(bench-sim-check src/sim_check_main.cpp)
target_link_libraries(bench-sim-check PRIVATE bench_sim)
target_compile_options(bench-sim-check PRIVATE -O2)

# --- rovernav-bench (the trial runner) goes here -------------------------------------------
add_library(bench_trials STATIC src/trials.cpp)
target_include_directories(bench_trials PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bench_trials PUBLIC bench_sim host_sim_devices host_sim_topology)
add_executable(rovernav-bench src/bench_main.cpp)
target_link_libraries(rovernav-bench PRIVATE bench_trials tools_common)

# Registration accuracy per navigation step on rendered pairs (a benchmark, not a test).
add_executable(bench-registration src/registration_check_main.cpp)
target_link_libraries(bench-registration PRIVATE bench_trials)

# The operator's calibration of the filter's wheel model from trial CSVs (truth against the
# wheels' dead reckoning).
add_executable(bench-calibrate src/calibrate_main.cpp)
target_link_libraries(bench-calibrate PRIVATE fsw_estimation tools_common)

# The flight filter run again over recorded trials with the bench's tuning changed (R, the gate).
add_executable(bench-refilter src/refilter_main.cpp)
target_link_libraries(bench-refilter PRIVATE bench_trials tools_common)
