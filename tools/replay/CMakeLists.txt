# rovernav-replay: the Kalman filter of fsw/estimation over recorded motion steps (paper section 3).
add_library(replay_core STATIC src/replay.cpp src/steps_csv.cpp)
target_include_directories(replay_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(replay_core PUBLIC fsw_estimation fsw_config tools_common)
add_executable(rovernav-replay src/main.cpp)
target_link_libraries(rovernav-replay PRIVATE replay_core)
