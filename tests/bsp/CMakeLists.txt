# Tests of the boards' host-buildable parts, one folder per board.
add_subdirectory(host-sim)
