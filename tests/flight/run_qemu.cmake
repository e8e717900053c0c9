# Boots the flight image on QEMU's mps2-an500 and checks what it reports.
#   MODE=demo         exits 0 after the demo ticks, having dumped events and task statistics
#   MODE=fail-assert  the deliberate assertion reports file and line and exits non-zero
set(args -M mps2-an500 -nographic -semihosting -icount shift=0 -kernel ${ELF})
if(MODE STREQUAL "fail-assert")
  list(APPEND args -append fail-assert)
endif()
execute_process(COMMAND ${QEMU} ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 100)
message("${out}${err}")
if(MODE STREQUAL "demo")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "flight image exited with ${rc}, expected 0")
  endif()
  # Slipped ticks are reported, not required to be zero: under host load QEMU delivers a SysTick
  # late now and then, which the scheduler counts as it would on the board.
  foreach(expected "BOOT OK ticks=100" "TASK name=heartbeat runs=10 overruns=0"
                   "SCHED ticks=100 slipped=" "id=0x0301 arg0=10" "EVENTS held="
                   "NAV iterations=")
    string(FIND "${out}" "${expected}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "flight image output lacks '${expected}'")
    endif()
  endforeach()
  include(${CMAKE_CURRENT_LIST_DIR}/check_stack.cmake)
  rovernav_check_stack("${out}" "${STACK_REPORT}")
else()
  if(rc EQUAL 0)
    message(FATAL_ERROR "a failed assertion must exit non-zero, got 0")
  endif()
  string(FIND "${out}" "FATAL " at)
  string(FIND "${out}" "configured_" reason_at)
  if(at EQUAL -1 OR reason_at EQUAL -1)
    message(FATAL_ERROR "the fatal handler did not report file, line and reason")
  endif()
  string(FIND "${out}" "BOOT OK" ok_at)
  if(NOT ok_at EQUAL -1)
    message(FATAL_ERROR "the image went on after the failed assertion")
  endif()
endif()
