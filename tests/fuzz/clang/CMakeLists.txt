# The fuzzers' own build tree, configured with clang by tests/fuzz/CMakeLists.txt (the host
# build's compiler may be gcc, which has no libFuzzer). It compiles the frame and command
# decoder's sources (fsw/ccsds, fsw/auth, fsw/commanding's codec) twice: instrumented for
# libFuzzer with AddressSanitizer and UndefinedBehaviorSanitizer, and plain for the seed writer;
# and, instrumented likewise, the readers of the tools' input files (tools/common's images and
# point clouds, the replay and plan CSVs) and fsw/camera's CAHVOR text parser, each fuzzed by a
# harness of its own from the seed corpus in tests/data/fuzz/<name>.
cmake_minimum_required(VERSION 3.25)
project(rovernav_fuzz LANGUAGES CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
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

# The tools' readers, with the host tools' flags (exceptions on: they use the standard library's
# containers and streams) and the project's definitions.
set(tools ${ROVERNAV_ROOT}/tools)
add_library(readers_fuzz STATIC
            ${tools}/common/src/file_io.cpp ${tools}/common/src/csv.cpp
            ${tools}/common/src/image_io.cpp ${tools}/common/src/point_cloud_io.cpp
            ${tools}/replay/src/steps_csv.cpp ${tools}/plan/src/obstacle_csv.cpp)
target_include_directories(readers_fuzz PUBLIC
    ${tools}/common/include ${tools}/replay/include ${tools}/plan/include ${fsw}/config/include
    ${fsw}/geometry/include ${fsw}/planning/include ${ROVERNAV_ROOT}/hal/include)
target_compile_definitions(readers_fuzz PUBLIC EIGEN_NO_MALLOC EIGEN_MPL2_ONLY)
target_compile_options(readers_fuzz PUBLIC -Wall -Wextra -Werror -g -O1 -fno-omit-frame-pointer
                                           ${sanitize} -fsanitize=fuzzer-no-link)
target_link_libraries(readers_fuzz PUBLIC Eigen3::Eigen)

# fsw/camera's model and text format with flight code's flags; the text reader is built without
# contracted multiply-adds, as in fsw/camera/CMakeLists.txt. platform's POSIX backend supplies
# fatal() for RN_ASSERT.
add_library(camera_fuzz STATIC
            ${fsw}/camera/src/cahvor.cpp ${fsw}/camera/src/cahvor_text.cpp
            ${ROVERNAV_ROOT}/platform/posix/posix_platform.cpp)
target_include_directories(camera_fuzz PUBLIC
    ${fsw}/camera/include ${fsw}/config/include ${ROVERNAV_ROOT}/platform/include
    ${ROVERNAV_ROOT}/hal/include)
target_compile_definitions(camera_fuzz PUBLIC EIGEN_NO_MALLOC EIGEN_MPL2_ONLY)
target_compile_options(camera_fuzz PUBLIC ${common_flags} ${sanitize} -fsanitize=fuzzer-no-link)
set_source_files_properties(${fsw}/camera/src/cahvor_text.cpp PROPERTIES
                            COMPILE_OPTIONS -ffp-contract=off)
target_link_libraries(camera_fuzz PUBLIC Eigen3::Eigen)

# One harness per reader: fuzz_<name>.cpp.
foreach(name IN ITEMS pgm pfm ply pcd replay plan)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE readers_fuzz)
  target_link_options(fuzz_${name} PRIVATE ${sanitize} -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_cahvor ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz_cahvor.cpp)
target_link_libraries(fuzz_cahvor PRIVATE camera_fuzz)
target_link_options(fuzz_cahvor PRIVATE ${sanitize} -fsanitize=fuzzer)
