# fsw/: hardware-free flight logic, one component per folder. Every component is built for the
# host and for the board; components added by later work are picked up when their folder exists.
set(ROVERNAV_FSW_COMPONENTS
    config events geometry sched heartbeat
    imaging stereo camera rangemap
    registration
    estimation
    planning motion reactive
    telemetry navigation)
foreach(component IN LISTS ROVERNAV_FSW_COMPONENTS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
set(ROVERNAV_FSW_COMPONENTS ${ROVERNAV_FSW_COMPONENTS} PARENT_SCOPE)
