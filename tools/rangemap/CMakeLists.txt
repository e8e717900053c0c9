# rovernav-rangemap: the flight range-map pipeline (fsw/rangemap, paper section 2.1) on a recorded
# PGM pair, with the host tools' static capacity (images up to 1024 x 1024).
add_library(rangemap_core STATIC src/rangemap_tool.cpp src/outputs.cpp)
target_include_directories(rangemap_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rangemap_core PUBLIC fsw_rangemap fsw_camera tools_common)
add_executable(rovernav-rangemap src/main.cpp)
target_link_libraries(rovernav-rangemap PRIVATE rangemap_core)
