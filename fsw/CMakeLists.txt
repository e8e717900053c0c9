# fsw/: hardware-free flight logic, one component per folder. Every component is built for the
# host and for the board; a listed component without its folder is a configure error.
set(ROVERNAV_FSW_COMPONENTS
    config events ccsds auth geometry sched heartbeat
    imaging stereo camera rangemap
    registration
    estimation
    planning motion health reactive
    localisation guidance navigation
    telemetry commanding)
foreach(component IN LISTS ROVERNAV_FSW_COMPONENTS)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    message(FATAL_ERROR "fsw/CMakeLists.txt lists the component '${component}', but "
                        "fsw/${component}/CMakeLists.txt does not exist")
  endif()
  add_subdirectory(${component})
endforeach()
set(ROVERNAV_FSW_COMPONENTS ${ROVERNAV_FSW_COMPONENTS} PARENT_SCOPE)
