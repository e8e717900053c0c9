#pragma once
// What the baremetal platform backend needs from the board. Each bsp defines these at link
// time (as cFS's PSP does for OSAL); fsw/ never sees them.
#include <cstddef>
#include <cstdint>

extern "C" {
//! Blocking write to the board's console UART.
void board_console_write(const char* text, std::size_t length);
//! Halts the board, reporting `status` to the host (semihosting exit on the emulated board).
[[noreturn]] void board_halt(int status);
//! Nanoseconds since boot from the board's timer.
std::uint64_t board_monotonic_ns();
//! Starts the board's periodic tick interrupt; false when the period cannot be made.
bool board_tick_start(std::uint32_t period_ns, void (*handler)(void*), void* context);
//! Stops the tick interrupt.
void board_tick_stop();
//! Waits until the next interrupt (WFI, or a poll where the board's model needs one).
void board_idle();
}
