# rovernav-stack: worst-case stack per context from GCC's call graphs (bsp/mps2-an500 uses it).
# The flight build, cross-compiling, builds this folder on its own for the host
# (toolchains/stack_check.cmake), so it depends on the standard library only.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(rovernav_stack LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  add_compile_options(-Wall -Wextra -Werror)
endif()
add_library(stack_core STATIC src/callgraph.cpp src/config.cpp src/analysis.cpp src/elf.cpp
                              src/cli.cpp)
target_include_directories(stack_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
add_executable(rovernav-stack src/main.cpp)
target_link_libraries(rovernav-stack PRIVATE stack_core)
