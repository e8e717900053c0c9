# bench-peers: the flight components against established libraries, timed in one process (a
# benchmark, not a test). Built only where Debian's libnanoflann-dev is installed
# (`tools/rovernav bench-peers` installs it).
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp)
if(NANOFLANN_INCLUDE_DIR)
  add_executable(bench-peers bench_peers.cpp kd_tree_peer.cpp)
  target_include_directories(bench-peers SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR})
  target_link_libraries(bench-peers PRIVATE fsw_registration tools_common)
  target_compile_definitions(bench-peers PRIVATE
    ROVERNAV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
endif()
