# Benchmarks: not tests. `cmake --build --preset host-release --target bench_instr` (or
# `tools/rovernav bench-instr`) runs each under callgrind and prints instructions per section.
# A component adds its benchmark here with rovernav_add_benchmark().
function(rovernav_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;ARGS" ${ARGN})
  add_executable(bench_${name} ${ARG_SOURCES})
  target_include_directories(bench_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(bench_${name} PRIVATE ${ARG_LIBS})
  target_compile_definitions(bench_${name} PRIVATE
    ROVERNAV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  set_property(GLOBAL APPEND PROPERTY ROVERNAV_BENCH_COMMANDS
    "COMMAND;${CMAKE_CURRENT_SOURCE_DIR}/report_callgrind.sh;${CMAKE_BINARY_DIR}/bench-instr;$<TARGET_FILE:bench_${name}>;${ARG_ARGS}")
  set_property(GLOBAL APPEND PROPERTY ROVERNAV_BENCH_TARGETS bench_${name})
endfunction()

rovernav_add_benchmark(scheduler SOURCES bench_scheduler.cpp LIBS fsw_heartbeat fsw_sched)

# Components' benchmarks: each <component>.cmake here calls rovernav_add_benchmark().
file(GLOB bench_fragments ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(fragment IN LISTS bench_fragments)
  include(${fragment})
endforeach()

get_property(bench_commands GLOBAL PROPERTY ROVERNAV_BENCH_COMMANDS)
get_property(bench_targets GLOBAL PROPERTY ROVERNAV_BENCH_TARGETS)
add_custom_target(bench_instr ${bench_commands} DEPENDS ${bench_targets} USES_TERMINAL VERBATIM)
