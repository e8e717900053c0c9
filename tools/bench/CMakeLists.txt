# tools/bench: the bench (host only) runs trials of the flight software on the host-sim board's
# simulated hardware (host_sim_models, bsp/host-sim/sim) and writes their outputs. bench_support is
# the bench's own helpers: trial outputs (CSV, tables, plots), the reference dead reckoner, scripted
# roams for the slip calibration, camera model files. Compiled with -O2 even in Debug trees, as the
# models are, because CTest runs a closed-loop regression there.
add_library(bench_support STATIC
  src/dead_reckoning.cpp
  src/scripted_roam.cpp
  src/trial_output.cpp
  src/rig_files.cpp
  src/faults.cpp)
target_include_directories(bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bench_support PUBLIC host_sim_models fsw_camera fsw_config fsw_geometry
                      fsw_health fsw_motion hal tools_common Eigen3::Eigen)
target_compile_options(bench_support PRIVATE -O2)

# Simulator checks: slip calibration (dead reckoning vs truth on a scripted roam), render timing,
# camera model files.
add_executable(bench-sim-check src/sim_check_main.cpp)
target_link_libraries(bench-sim-check PRIVATE bench_support)
target_compile_options(bench-sim-check PRIVATE -O2)

# --- rovernav-bench (the trial runner) goes here -------------------------------------------
add_library(bench_trials STATIC src/trials.cpp)
target_include_directories(bench_trials PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bench_trials PUBLIC bench_support host_sim_devices host_sim_topology
                      ground_station)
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
