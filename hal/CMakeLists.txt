# hal/: device interfaces, and the null backends any board or test may wire.
add_library(hal STATIC src/status.cpp)
target_include_directories(hal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hal PUBLIC platform_api)

add_library(hal_null STATIC null/src/null_devices.cpp)
target_include_directories(hal_null PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/null/include)
target_link_libraries(hal_null PUBLIC hal)
