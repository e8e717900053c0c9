// mps2-an500 drivers: CMSDK UART0 console, SysTick tick and time, semihosting halt. These define
// the link-time hooks of platform/board_hooks.hpp.
#include "board.hpp"

#include <cstddef>
#include <cstdint>

#include "platform/board_hooks.hpp"
#include "platform/console.hpp"

namespace rovernav::bsp {
namespace {

struct CmsdkUart {
  volatile std::uint32_t data;
  volatile std::uint32_t state;  // bit 0: TX buffer full, bit 1: RX buffer full
  volatile std::uint32_t ctrl;   // bit 0: TX enable, bit 1: RX enable
  volatile std::uint32_t intstatus;
  volatile std::uint32_t bauddiv;
};

struct SysTick {
  volatile std::uint32_t ctrl;  // bit 0 enable, bit 1 interrupt, bit 2 processor clock
  volatile std::uint32_t load;
  volatile std::uint32_t val;
  volatile std::uint32_t calib;
};

CmsdkUart& uart0() {
  return *reinterpret_cast<CmsdkUart*>(kUart0Base);
}
CmsdkUart& uart1() {
  return *reinterpret_cast<CmsdkUart*>(kUart1Base);
}
constexpr std::uint32_t kUartTxFull = 0x1U;
constexpr std::uint32_t kUartRxFull = 0x2U;
SysTick& systick() {
  return *reinterpret_cast<SysTick*>(kSysTickBase);
}

struct CmsdkTimer {
  volatile std::uint32_t ctrl;   // bit 0 enable
  volatile std::uint32_t value;  // counts down at SYSCLK
  volatile std::uint32_t reload;
  volatile std::uint32_t intstatus;
};
CmsdkTimer& timer0() {
  return *reinterpret_cast<CmsdkTimer*>(kTimer0Base);
}

struct CmsdkWatchdog {
  volatile std::uint32_t load;  // counts down from here at SYSCLK
  volatile std::uint32_t value;
  volatile std::uint32_t control;  // bit 0 interrupt (and counter) enable, bit 1 reset enable
  volatile std::uint32_t intclr;   // any write clears the interrupt and reloads
};
CmsdkWatchdog& watchdog() {
  return *reinterpret_cast<CmsdkWatchdog*>(kWatchdogBase);
}
volatile std::uint32_t& watchdog_lock() {
  return *reinterpret_cast<volatile std::uint32_t*>(kWatchdogBase + 0xC00U);
}
constexpr std::uint32_t kWatchdogUnlock = 0x1ACCE551U;
constexpr std::uint32_t kWatchdogIntEn = 0x1U;
constexpr std::uint32_t kWatchdogResEn = 0x2U;

// Survives a reset: the reset handler neither copies nor clears `.noinit`.
struct ResetRecord {
  std::uint32_t magic;  // tells a recorded reason from the power-on contents of RAM
  std::uint32_t reason;
};
constexpr std::uint32_t kResetRecordMagic = 0x57444F47U;
__attribute__((section(".noinit"))) volatile ResetRecord g_reset_record;

// Time comes from TIMER0 running free (a 32-bit down-counter at SYSCLK, wrapping every 171 s),
// extended to 64 bits on every read; the tick reads it every period, far more often than it wraps.
// It is kept apart from SysTick so that reading time never depends on the tick's reload moment.
std::uint64_t g_time_counts = 0;
std::uint32_t g_last_raw = 0xFFFFFFFFU;
constexpr std::uint32_t kNsPerCount = 1'000'000'000U / kSysClockHz;
static_assert(1'000'000'000U % kSysClockHz == 0U, "SYSCLK must divide a second in whole ns");

std::uint32_t g_reload = 0;                // SysTick counts per period minus one
volatile std::uint32_t g_ticks_taken = 0;  // SysTick interrupts since boot
void (*g_tick_handler)(void*) = nullptr;
void* g_tick_context = nullptr;

// Semihosting (Arm's "angel" interface) as QEMU implements it for M-profile: BKPT 0xAB.
std::uint32_t semihost(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 __asm("r0") = op;
  register const void* r1 __asm("r1") = arg;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}
constexpr std::uint32_t kSysGetCmdline = 0x15;
constexpr std::uint32_t kSysExitExtended = 0x20;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;

char g_cmdline[128] = {};

}  // namespace

std::uint32_t systick_clock_hz() {
  // SysTick's processor clock is not SYSCLK on every model of this board (QEMU 7.2's mps2-an500
  // counts it at half), so measure it once against TIMER0 over 1 ms of SYSCLK.
  static std::uint32_t measured_hz = 0;
  if (measured_hz != 0U) {
    return measured_hz;
  }
  constexpr std::uint32_t kWindowCounts = kSysClockHz / 1000U;
  systick().ctrl = 0;
  systick().load = 0x00FFFFFFU;
  systick().val = 0;
  systick().ctrl = 0x5;  // processor clock, enabled, no interrupt
  const std::uint32_t systick_start = systick().val;
  const std::uint32_t timer_start = timer0().value;
  for (std::uint32_t spin = 0; spin < 10'000'000U && timer_start - timer0().value < kWindowCounts;
       ++spin) {
  }
  const std::uint32_t systick_counts = (systick_start - systick().val) & 0x00FFFFFFU;
  systick().ctrl = 0;
  // Round to 100 kHz: the window's edges are only known to a few counts.
  measured_hz = (systick_counts * 1000U + 50'000U) / 100'000U * 100'000U;
  return measured_hz;
}

ResetReason take_reset_reason() {
  const bool recorded = g_reset_record.magic == kResetRecordMagic;
  const std::uint32_t reason = g_reset_record.reason;
  g_reset_record.magic = 0;
  g_reset_record.reason = 0;
  return recorded && reason == static_cast<std::uint32_t>(ResetReason::kWatchdog)
             ? ResetReason::kWatchdog
             : ResetReason::kPowerOn;
}

void watchdog_start(std::uint32_t timeout_ns) {
  const std::uint64_t counts = std::uint64_t{timeout_ns} * kSysClockHz / 1'000'000'000ULL;
  watchdog_lock() = kWatchdogUnlock;
  watchdog().control = 0;
  watchdog().load = static_cast<std::uint32_t>(counts);
  watchdog().intclr = 1U;
  // The interrupt on the first expiry, the reset on the second should the NMI not reset.
  watchdog().control = kWatchdogIntEn | kWatchdogResEn;
  watchdog_lock() = 0U;  // any other value locks
}

void watchdog_kick() {
  watchdog_lock() = kWatchdogUnlock;
  watchdog().intclr = 1U;
  watchdog_lock() = 0U;
}

void watchdog_stop() {
  watchdog_lock() = kWatchdogUnlock;
  watchdog().control = 0;
  watchdog_lock() = 0U;
}

void timer_init() {
  timer0().ctrl = 0;
  timer0().reload = 0xFFFFFFFFU;
  timer0().value = 0xFFFFFFFFU;
  g_last_raw = 0xFFFFFFFFU;
  g_time_counts = 0;
  timer0().ctrl = 0x1;  // enable, no interrupt
}

void uart_init() {
  uart0().bauddiv = 16;  // smallest legal divisor; QEMU ignores the rate
  uart0().ctrl = 0x1;    // TX enable
}

void Uart1Link::init() {
  uart1().bauddiv = 16;  // smallest legal divisor; QEMU ignores the rate
  uart1().ctrl = 0x3;    // TX and RX enable
}

std::size_t Uart1Link::write(const std::uint8_t* data, std::size_t length) {
  std::size_t n = 0;
  for (; n < length && (uart1().state & kUartTxFull) == 0U; ++n) {
    uart1().data = data[n];
  }
  return n;
}

std::size_t Uart1Link::read(std::uint8_t* data, std::size_t capacity) {
  std::size_t n = 0;
  for (; n < capacity && (uart1().state & kUartRxFull) != 0U; ++n) {
    data[n] = static_cast<std::uint8_t>(uart1().data);
  }
  return n;
}

void uart_put(char c) {
  for (std::uint32_t spin = 0; spin < 1'000'000U && (uart0().state & 0x1U) != 0U; ++spin) {
  }
  uart0().data = static_cast<std::uint8_t>(c);
}

const char* semihosting_cmdline() {
  struct {
    char* buffer;
    std::uint32_t length;
  } block{g_cmdline, sizeof(g_cmdline) - 1U};
  if (semihost(kSysGetCmdline, &block) != 0U) {
    g_cmdline[0] = '\0';
  }
  return g_cmdline;
}

}  // namespace rovernav::bsp

extern "C" {

void board_console_write(const char* text, std::size_t length) {
  for (std::size_t i = 0; i < length; ++i) {
    if (text[i] == '\n') {
      rovernav::bsp::uart_put('\r');
    }
    rovernav::bsp::uart_put(text[i]);
  }
}

[[noreturn]] void board_halt(int status) {
  const std::uint32_t block[2] = {rovernav::bsp::kAdpStoppedApplicationExit,
                                  static_cast<std::uint32_t>(status)};
  (void)rovernav::bsp::semihost(rovernav::bsp::kSysExitExtended, block);
  for (;;) {  // only reached without a debugger or emulator to take the exit
    __asm volatile("wfi");
  }
}

std::uint64_t board_monotonic_ns() {
  using namespace rovernav::bsp;
  std::uint32_t primask = 0;
  __asm volatile("mrs %0, primask\n cpsid i" : "=r"(primask)::"memory");
  const std::uint32_t raw = timer0().value;
  g_time_counts += g_last_raw - raw;  // a down-counter: elapsed counts, modulo 2^32
  g_last_raw = raw;
  const std::uint64_t counts = g_time_counts;
  __asm volatile("msr primask, %0" ::"r"(primask) : "memory");
  return counts * kNsPerCount;
}

bool board_tick_start(std::uint32_t period_ns, void (*handler)(void*), void* context) {
  using namespace rovernav::bsp;
  const std::uint64_t counts = std::uint64_t{period_ns} * systick_clock_hz() / 1'000'000'000ULL;
  if (handler == nullptr || counts < 2U || counts > 0x01000000U) {
    return false;
  }
  g_tick_handler = handler;
  g_tick_context = context;
  g_reload = static_cast<std::uint32_t>(counts - 1U);
  systick().load = g_reload;
  systick().val = 0;
  systick().ctrl = 0x7;  // processor clock, interrupt, enable
  return true;
}

void board_idle() {
  // Under QEMU's -icount a WFI idles in host time (so a loaded host makes the board miss ticks),
  // and with sleep=off its idle warp sleeps through every other SysTick deadline. Polling for the
  // interrupt keeps virtual time equal to instruction time and the ticks exact. The poll is bounded
  // by a few tick periods.
  using namespace rovernav::bsp;
  const std::uint32_t before = g_ticks_taken;
  for (std::uint32_t spin = 0; spin < 50'000'000U && g_ticks_taken == before; ++spin) {
  }
}

void board_tick_stop() {
  rovernav::bsp::systick().ctrl = 0;
  rovernav::bsp::g_tick_handler = nullptr;
}

// The watchdog expired: the kicks stopped. Record why, then reset the board into safe mode.
[[noreturn]] void NMI_Handler() {
  using namespace rovernav::bsp;
  g_reset_record.reason = static_cast<std::uint32_t>(ResetReason::kWatchdog);
  g_reset_record.magic = kResetRecordMagic;
  rovernav::platform::console_print("WATCHDOG expired t_ns=");
  rovernav::platform::console_print_uint(board_monotonic_ns());
  rovernav::platform::console_print(", reset\n");
  __asm volatile("dsb" ::: "memory");
  *reinterpret_cast<volatile std::uint32_t*>(kAircr) = 0x05FA0004U;  // VECTKEY, SYSRESETREQ
  __asm volatile("dsb" ::: "memory");
  for (;;) {
  }
}

void SysTick_Handler() {
  using namespace rovernav::bsp;
  g_ticks_taken = g_ticks_taken + 1U;
  if (g_tick_handler != nullptr) {
    g_tick_handler(g_tick_context);
  }
}
}

extern "C" std::uint32_t __stack_limit, __stack_top;

namespace rovernav::bsp {

std::uint32_t stack_used_bytes() {
  const std::uint32_t* p = &__stack_limit;
  while (p < &__stack_top && *p == kStackPaint) {
    ++p;
  }
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__stack_top) -
                                    reinterpret_cast<std::uintptr_t>(p));
}

void print_stack_use() {
  platform::console_print("STACK used_bytes=");
  platform::console_print_uint(stack_used_bytes());
  platform::console_print(" size_bytes=");
  platform::console_print_uint(stack_size_bytes());
  platform::console_print("\n");
}

std::uint32_t stack_size_bytes() {
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(&__stack_top) -
                                    reinterpret_cast<std::uintptr_t>(&__stack_limit));
}

}  // namespace rovernav::bsp
