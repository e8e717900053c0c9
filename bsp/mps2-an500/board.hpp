#pragma once
// mps2-an500 board support: registers and constants of the peripherals the image uses.
#include <cstddef>
#include <cstdint>

#include "hal/serial_link.hpp"

namespace rovernav::bsp {

constexpr std::uint32_t kSysClockHz = 25'000'000;  //!< SYSCLK of the AN500 FPGA image

// CMSDK APB UART0 (console) and UART1 (the command and telemetry link).
constexpr std::uintptr_t kUart0Base = 0x40004000;
constexpr std::uintptr_t kUart1Base = 0x40005000;
// CMSDK APB TIMER0, the free-running time base.
constexpr std::uintptr_t kTimer0Base = 0x40000000;
// CMSDK APB watchdog; QEMU wires its interrupt to the NMI and counts it at SYSCLK.
constexpr std::uintptr_t kWatchdogBase = 0x40008000;
// Cortex-M SysTick and system control.
constexpr std::uintptr_t kSysTickBase = 0xE000E010;
constexpr std::uintptr_t kCpacr = 0xE000ED88;
constexpr std::uintptr_t kAircr = 0xE000ED0C;

//! Starts the free-running time base (monotonic time from 0).
void timer_init();
//! The SysTick processor clock in Hz, measured against TIMER0 on first use.
std::uint32_t systick_clock_hz();
//! Brings up the console UART.
void uart_init();
//! Writes one byte, waiting while the transmit buffer is full.
void uart_put(char c);

//! The command and telemetry link on UART1, polled: a read takes the bytes the receive buffer
//! holds now, a write the bytes the transmit buffer takes now.
class Uart1Link final : public hal::SerialLink {
 public:
  //! Enables the transmitter and receiver.
  void init();
  std::size_t write(const std::uint8_t* data, std::size_t length) override;
  std::size_t read(std::uint8_t* data, std::size_t capacity) override;
};

//! Why the board last reset, kept across the reset in `.noinit`, which startup leaves alone.
enum class ResetReason : std::uint32_t { kPowerOn = 0, kWatchdog = 1 };
//! The reason recorded before the last reset (kPowerOn when none), cleared for the next one.
ResetReason take_reset_reason();
//! Unlocks, loads `timeout_ns` and enables the watchdog's interrupt (the NMI) and reset.
void watchdog_start(std::uint32_t timeout_ns);
//! Reloads the watchdog's count.
void watchdog_kick();
//! Stops the watchdog (the end of a bounded run).
void watchdog_stop();

//! The semihosting command line (empty when none); used to select the boot test mode.
const char* semihosting_cmdline();

//! The word the unused stack holds.
constexpr std::uint32_t kStackPaint = 0x5AC5A5C5U;
//! Bytes of the stack ever used since reset: the reset handler fills the stack below itself with
//! a pattern, and this finds the deepest word no longer holding it.
std::uint32_t stack_used_bytes();
//! Bytes of the stack (the linker script's STACK_SIZE).
std::uint32_t stack_size_bytes();
//! Prints "STACK used_bytes=U size_bytes=S" on the console (tests/flight/check_stack.cmake).
void print_stack_use();

}  // namespace rovernav::bsp
