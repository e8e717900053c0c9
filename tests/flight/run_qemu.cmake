# Boots the flight image on QEMU's mps2-an500 and checks what it reports.
#   MODE=demo         exits 0 after the demo ticks, having dumped events and task statistics
#   MODE=fail-assert  the deliberate assertion reports file and line and exits non-zero
#   MODE=hang-background  a background stage hangs, the watchdog resets the board (QEMU reboots
#                     it: no -no-reboot) and the image runs its ticks in safe mode, exiting 0
set(args -M mps2-an500 -nographic -semihosting -icount shift=0 -kernel ${ELF})
if(MODE STREQUAL "fail-assert" OR MODE STREQUAL "hang-background")
  list(APPEND args -append ${MODE})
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
elseif(MODE STREQUAL "hang-background")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the safe-mode run exited with ${rc}, expected 0")
  endif()
  # In order: the hang trips the watchdog, the board boots again, into safe mode, idle.
  set(from 0)
  foreach(expected "rovernav flight image" "WATCHDOG expired t_ns=" "rovernav flight image"
                   "SAFE MODE reason=watchdog" "id=0x0c01 arg0=1" "NAV iterations=0 "
                   "BOOT OK ticks=100")
    string(SUBSTRING "${out}" ${from} -1 rest)
    string(FIND "${rest}" "${expected}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "flight image output lacks '${expected}' (in order)")
    endif()
    string(LENGTH "${expected}" len)
    math(EXPR from "${from} + ${at} + ${len}")
  endforeach()
  string(REGEX MATCHALL "WATCHDOG expired" expiries "${out}")
  list(LENGTH expiries n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "expected one watchdog expiry, got ${n}")
  endif()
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
