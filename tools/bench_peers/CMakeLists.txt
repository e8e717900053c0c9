# bench-peers: the flight components against established libraries, timed in one process (a
# benchmark, not a test). Built only where Debian's libnanoflann-dev is installed; each further
# peer only where its package is: OpenCV (libopencv-dev) for the NCC search, PCL (libpcl-dev) for
# ICP. The program says which it skipped. `tools/rovernav bench-peers` installs them all and
# builds the target; it is not part of the default build, so that the test builds do not compile
# the peers' headers.
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp)
if(NANOFLANN_INCLUDE_DIR)
  add_executable(bench-peers EXCLUDE_FROM_ALL bench_peers.cpp kd_tree_peer.cpp)
  target_include_directories(bench-peers SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR})
  target_link_libraries(bench-peers PRIVATE fsw_registration tools_common)
  target_compile_definitions(bench-peers PRIVATE
    ROVERNAV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

  find_package(OpenCV QUIET COMPONENTS core imgproc)
  if(OpenCV_FOUND)
    target_sources(bench-peers PRIVATE ncc_peer.cpp)
    target_include_directories(bench-peers SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
    target_link_libraries(bench-peers PRIVATE fsw_stereo ${OpenCV_LIBS})
    target_compile_definitions(bench-peers PRIVATE ROVERNAV_PEER_OPENCV)
  endif()

  # PCL's headers (system headers through its imported targets) only in pcl_icp.cpp, a library
  # of its own: they are slow to compile, and that file lifts the project's Eigen restrictions.
  find_package(PCL QUIET COMPONENTS common registration kdtree)
  if(PCL_FOUND)
    add_library(bench_peers_pcl STATIC EXCLUDE_FROM_ALL pcl_icp.cpp)
    target_link_libraries(bench_peers_pcl PUBLIC Eigen3::Eigen
                          PRIVATE pcl_registration pcl_kdtree pcl_search pcl_common)
    target_sources(bench-peers PRIVATE icp_peer.cpp)
    target_link_libraries(bench-peers PRIVATE bench_peers_pcl)
    target_compile_definitions(bench-peers PRIVATE ROVERNAV_PEER_PCL)
  endif()
endif()
