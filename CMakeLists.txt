cmake_minimum_required(VERSION 3.25)
project(rovernav VERSION 0.1.0 LANGUAGES C CXX ASM)

# One source tree, two targets: the host (unit tests, tools, bench) and the flight image.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT DEFINED ROVERNAV_FLIGHT)
  set(ROVERNAV_FLIGHT OFF)
endif()
option(ROVERNAV_SANITIZE "Build host code with address and undefined-behaviour sanitizers" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Warnings are errors everywhere; flight code never allocates (EIGEN_NO_MALLOC) and never throws.
add_compile_options(-Wall -Wextra -Werror)
add_compile_definitions(EIGEN_NO_MALLOC EIGEN_MPL2_ONLY)
if(ROVERNAV_FLIGHT)
  add_compile_definitions(EIGEN_NO_DEBUG)
  # Frame sizes and call graph per object, for the worst-case stack check (tools/stack).
  add_compile_options($<$<COMPILE_LANGUAGE:C,CXX>:-fstack-usage> $<$<COMPILE_LANGUAGE:C,CXX>:-fcallgraph-info=su>)
else()
  if(ROVERNAV_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
  endif()
  list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/toolchains)
  find_package(CppUTest MODULE REQUIRED)
endif()

enable_testing()
include(toolchains/rovernav.cmake)

add_subdirectory(platform)
add_subdirectory(hal)
add_subdirectory(fsw)
add_subdirectory(bsp)
if(NOT ROVERNAV_FLIGHT)
  add_subdirectory(tools)
endif()
add_subdirectory(tests)
