# Tests of the host tools, one folder per tool (or shared library), added when it exists.
foreach(tool IN ITEMS common rangemap register replay plan ground bench stack)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt)
    add_subdirectory(${tool})
  endif()
endforeach()
