# Fails when any C++ source of the project differs from what .clang-format would write.
file(GLOB_RECURSE sources RELATIVE ${ROOT}
     ${ROOT}/fsw/*.cpp ${ROOT}/fsw/*.hpp ${ROOT}/platform/*.cpp ${ROOT}/platform/*.hpp
     ${ROOT}/hal/*.cpp ${ROOT}/hal/*.hpp ${ROOT}/bsp/*.cpp ${ROOT}/bsp/*.hpp
     ${ROOT}/tests/*.cpp ${ROOT}/tests/*.hpp ${ROOT}/tools/*.cpp ${ROOT}/tools/*.hpp)
list(FILTER sources EXCLUDE REGEX "^build/")
set(bad "")
foreach(source IN LISTS sources)
  execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror ${source}
                  WORKING_DIRECTORY ${ROOT} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    list(APPEND bad ${source})
  endif()
endforeach()
list(LENGTH sources checked)
if(bad)
  string(REPLACE ";" "\n  " listing "${bad}")
  message(FATAL_ERROR "not clang-formatted (run clang-format -i on them):\n  ${listing}")
endif()
message(STATUS "format_check: ${checked} files formatted")
