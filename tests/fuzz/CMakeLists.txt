# The libFuzzer harnesses of the frame and command decoder (fuzz_command.cpp) and of every reader
# of input files (fuzz_<reader>.cpp), built by clang in a build tree of its own
# (clang/CMakeLists.txt) when clang and libFuzzer's runtime are installed (tools/rovernav setup
# installs both), and a CTest case per harness that fuzzes it for a few seconds from its seed
# corpus. Longer runs: tools/rovernav fuzz (README.md).
find_program(ROVERNAV_CLANGXX NAMES clang++ clang++-14)
if(NOT ROVERNAV_CLANGXX)
  message(STATUS "fuzz: no clang++, so no fuzzers (tools/rovernav setup installs clang)")
  return()
endif()
# libFuzzer's runtime is a separate Debian package (libclang-rt-dev): link a trivial target once.
if(NOT DEFINED ROVERNAV_LIBFUZZER_LINKS OR NOT ROVERNAV_LIBFUZZER_LINKS)
  set(probe ${CMAKE_CURRENT_BINARY_DIR}/probe)
  file(MAKE_DIRECTORY ${probe})
  file(WRITE ${probe}/probe.cpp
       "#include <cstddef>\n#include <cstdint>\n"
       "extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND ${ROVERNAV_CLANGXX} -fsanitize=fuzzer,address,undefined probe.cpp
                          -o probe
                  WORKING_DIRECTORY ${probe} RESULT_VARIABLE probe_rc OUTPUT_QUIET ERROR_QUIET)
  if(probe_rc EQUAL 0)
    set(ROVERNAV_LIBFUZZER_LINKS ON CACHE INTERNAL "clang++ links -fsanitize=fuzzer")
  else()
    set(ROVERNAV_LIBFUZZER_LINKS OFF CACHE INTERNAL "clang++ links -fsanitize=fuzzer")
  endif()
endif()
if(NOT ROVERNAV_LIBFUZZER_LINKS)
  message(STATUS "fuzz: ${ROVERNAV_CLANGXX} cannot link libFuzzer (its runtime is in Debian's "
                 "libclang-rt-dev; tools/rovernav setup installs it), so no fuzzers")
  return()
endif()

include(ExternalProject)
set(fuzz_build ${CMAKE_CURRENT_BINARY_DIR}/clang)
# The target `fuzz_build` builds every harness (tools/rovernav fuzz builds only it).
ExternalProject_Add(fuzz_build
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/clang
  BINARY_DIR ${fuzz_build}
  CMAKE_ARGS -DCMAKE_CXX_COMPILER=${ROVERNAV_CLANGXX} -DROVERNAV_ROOT=${PROJECT_SOURCE_DIR}
             -DCMAKE_BUILD_TYPE=RelWithDebInfo
  BUILD_ALWAYS ON
  INSTALL_COMMAND "")
set(ROVERNAV_FUZZ_COMMAND ${fuzz_build}/fuzz_command CACHE INTERNAL "the command fuzzer")
set(ROVERNAV_FUZZ_SEEDS ${fuzz_build}/fuzz_command_seeds CACHE INTERNAL "its seed writer")

add_test(NAME fuzz_command
         COMMAND ${CMAKE_COMMAND} -DNAME=fuzz_command -DFUZZER=${ROVERNAV_FUZZ_COMMAND}
                 -DSEEDS=${ROVERNAV_FUZZ_SEEDS} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run
                 -DSECONDS=5 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
set_tests_properties(fuzz_command PROPERTIES LABELS fuzz TIMEOUT 120)

# The readers' harnesses, each from its committed seed corpus, 3 s each.
foreach(name IN ITEMS pgm pfm ply pcd cahvor replay plan)
  add_test(NAME fuzz_${name}
           COMMAND ${CMAKE_COMMAND} -DNAME=fuzz_${name} -DFUZZER=${fuzz_build}/fuzz_${name}
                   -DSEED_DIR=${PROJECT_SOURCE_DIR}/tests/data/fuzz/${name}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run_${name} -DSECONDS=3
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()
