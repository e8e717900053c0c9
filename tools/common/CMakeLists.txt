# Host-only helpers shared by the tools (file formats, CSV, argument parsing, link captures). Each
# source in src/ belongs to the library; headers are under include/tools/common/.
file(GLOB tool_common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(tool_common_sources)
  add_library(tools_common STATIC ${tool_common_sources})
  target_include_directories(tools_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(tools_common PUBLIC Eigen3::Eigen)
endif()
