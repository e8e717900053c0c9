# The command fuzzer's own build tree, configured with clang by tests/fuzz/CMakeLists.txt (the
# host build's compiler may be gcc, which has no libFuzzer). It compiles the frame and command
# decoder's sources (fsw/ccsds, fsw/auth, fsw/commanding's codec) twice: instrumented for
# libFuzzer with AddressSanitizer and UndefinedBehaviorSanitizer, and plain for the seed writer.
cmake_minimum_required(VERSION 3.25)
project(rovernav_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT ROVERNAV_ROOT)
  message(FATAL_ERROR "tests/fuzz/clang: configure with -DROVERNAV_ROOT=<the rovernav tree>")
endif()

set(fsw ${ROVERNAV_ROOT}/fsw)
set(codec_sources
    ${fsw}/ccsds/src/crc16.cpp ${fsw}/ccsds/src/space_packet.cpp ${fsw}/ccsds/src/cuc_time.cpp
    ${fsw}/ccsds/src/packet.cpp ${fsw}/ccsds/src/cobs.cpp
    ${fsw}/auth/src/sha256.cpp ${fsw}/auth/src/hmac_sha256.cpp ${fsw}/auth/src/replay_window.cpp
    ${fsw}/commanding/src/command.cpp)
set(codec_includes
    ${fsw}/config/include ${fsw}/ccsds/include ${fsw}/auth/include ${fsw}/commanding/include
    ${ROVERNAV_ROOT}/hal/include)
# Flight code's flags, as in the host build; the sanitizers stop at the first report.
set(common_flags -Wall -Wextra -Werror -fno-exceptions -fno-rtti -g -O1 -fno-omit-frame-pointer)
set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=all)

add_library(codec_fuzz STATIC ${codec_sources})
target_include_directories(codec_fuzz PUBLIC ${codec_includes})
target_compile_options(codec_fuzz PUBLIC ${common_flags} ${sanitize} -fsanitize=fuzzer-no-link)

add_executable(fuzz_command ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_command.cpp)
target_link_libraries(fuzz_command PRIVATE codec_fuzz)
target_link_options(fuzz_command PRIVATE ${sanitize} -fsanitize=fuzzer)

add_library(codec_plain STATIC ${codec_sources})
target_include_directories(codec_plain PUBLIC ${codec_includes})
target_compile_options(codec_plain PUBLIC ${common_flags})

# The seeds are the unit tests' valid commands (tests/fsw/commanding/command_test_support.hpp).
add_executable(fuzz_command_seeds ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_command_seeds.cpp)
target_include_directories(fuzz_command_seeds PRIVATE ${ROVERNAV_ROOT}/tests)
target_link_libraries(fuzz_command_seeds PRIVATE codec_plain)
