# platform/: the OS abstraction. The backend is chosen here by target, never by #ifdef in logic.
add_library(platform_api INTERFACE)
target_include_directories(platform_api INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(ROVERNAV_FLIGHT)
  add_library(platform STATIC common/console.cpp baremetal/baremetal_platform.cpp)
else()
  add_library(platform STATIC common/console.cpp posix/posix_platform.cpp)
endif()
target_link_libraries(platform PUBLIC platform_api)
