# rovernav-register (tools/rovernav register): two point clouds through fsw/registration.
add_library(register_support STATIC transform_io.cpp)
target_include_directories(register_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(register_support PUBLIC Eigen3::Eigen)
add_executable(rovernav-register main.cpp)
target_link_libraries(rovernav-register PRIVATE register_support fsw_registration tools_common)
