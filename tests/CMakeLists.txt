# tests/: CppUTest groups mirroring the tree (host build), and the flight image's own checks
# (flight build).
if(ROVERNAV_FLIGHT)
  add_subdirectory(flight)
  return()
endif()

add_subdirectory(platform)
add_subdirectory(hal)
# One folder per flight component, mirrored from fsw/ (see fsw/CMakeLists.txt).
foreach(component IN LISTS ROVERNAV_FSW_COMPONENTS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fsw/${component}/CMakeLists.txt)
    add_subdirectory(fsw/${component})
  endif()
endforeach()
# The host-sim board's simulated hardware, the host tools and the bench, added when their folders
# exist.
foreach(area IN ITEMS bsp tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
# The libFuzzer harness of the frame and command decoder (clang, when installed).
add_subdirectory(fuzz)
add_subdirectory(format)
