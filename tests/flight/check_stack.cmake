# rovernav_check_stack(OUTPUT): fails unless the board's "STACK used_bytes=U size_bytes=S" line
# shows the stack at most half used (the margin bsp/mps2-an500/mps2_an500.ld sizes it by).
function(rovernav_check_stack out)
  string(REGEX MATCH "STACK used_bytes=([0-9]+) size_bytes=([0-9]+)" line "${out}")
  if(NOT line)
    message(FATAL_ERROR "the board did not report its stack use")
  endif()
  math(EXPR twice "${CMAKE_MATCH_1} * 2")
  if(twice GREATER CMAKE_MATCH_2)
    message(FATAL_ERROR "stack ${CMAKE_MATCH_1} of ${CMAKE_MATCH_2} bytes used: over half")
  endif()
endfunction()
