# tools/: host-only programs. Each subcommand of tools/rovernav is a program here, added when its
# folder exists.
foreach(tool IN ITEMS common rangemap register replay plan ground bench bench_instr bench_peers
             stack)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt)
    add_subdirectory(${tool})
  endif()
endforeach()
