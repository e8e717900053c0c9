# hal/: device interfaces, and the null backends any board or test may wire.
add_library(hal STATIC src/status.cpp)
target_include_directories(hal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hal PUBLIC platform_api)

add_library(hal_null STATIC null/src/null_devices.cpp)
target_include_directories(hal_null PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/null/include)
target_link_libraries(hal_null PUBLIC hal)

add_library(hal_loopback STATIC loopback/src/loopback_wheels.cpp)
target_include_directories(hal_loopback PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/loopback/include)
target_link_libraries(hal_loopback PUBLIC hal platform)
