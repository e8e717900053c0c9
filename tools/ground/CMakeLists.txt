# tools/ground: the ground's end of the command and telemetry link (ground_station), and the
# ground tool rovernav-ground, which drives the software-in-the-loop board through it.

# The bench's and ground tool's command key: random bytes generated once per build tree, outside
# the source tree. It is a test key; no key is ever committed, and none is a flight key.
set(ROVERNAV_TEST_KEY ${CMAKE_BINARY_DIR}/keys/test_command_key.bin)
if(NOT EXISTS ${ROVERNAV_TEST_KEY})
  string(RANDOM LENGTH 64 ALPHABET 0123456789abcdef key_hex)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "\\\\x\\1" key_escaped "${key_hex}")
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/keys)
  file(WRITE ${ROVERNAV_TEST_KEY}.hex "${key_hex}")
  execute_process(COMMAND printf "${key_escaped}" OUTPUT_FILE ${ROVERNAV_TEST_KEY}
                  RESULT_VARIABLE key_rc)
  if(NOT key_rc EQUAL 0)
    message(FATAL_ERROR "could not write the test command key ${ROVERNAV_TEST_KEY}")
  endif()
endif()

add_library(ground_station STATIC src/ground_station.cpp)
target_include_directories(ground_station PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ground_station PUBLIC fsw_commanding fsw_telemetry fsw_ccsds hal)
target_compile_definitions(ground_station PRIVATE ROVERNAV_TEST_KEY_PATH="${ROVERNAV_TEST_KEY}")

# A session on the software-in-the-loop board: the bench's worlds, driven by a command script.
add_library(ground_session STATIC src/script.cpp src/session.cpp)
target_include_directories(ground_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ground_session PUBLIC ground_station bench_trials tools_common)

add_executable(rovernav-ground src/ground_main.cpp)
target_link_libraries(rovernav-ground PRIVATE ground_session tools_common)
