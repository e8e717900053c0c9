# Project CMake helpers (kept beside the toolchain files: the top level is fixed).

# rovernav_add_unit_test(<group> SOURCES <files...> LIBS <targets...> [LABELS <labels...>])
# One CppUTest executable per test group, registered with CTest under the group's name.
function(rovernav_add_unit_test group)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  set(exe test_${group})
  add_executable(${exe} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/support/cpputest_main.cpp)
  target_link_libraries(${exe} PRIVATE ${ARG_LIBS} CppUTest::CppUTest)
  target_compile_definitions(${exe} PRIVATE
    ROVERNAV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  add_test(NAME ${group} COMMAND ${exe} -c)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${group} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "unit;${ARG_LABELS}")
endfunction()

# rovernav_add_component(<target> SOURCES <files...> [DEPS <targets...>])
# A flight component: a static library with its public headers under include/.
function(rovernav_add_component target)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(${target} STATIC ${ARG_SOURCES})
    target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(${target} PUBLIC ${ARG_DEPS})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(${target} INTERFACE ${ARG_DEPS})
  endif()
endfunction()
