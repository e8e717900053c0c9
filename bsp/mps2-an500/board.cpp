// mps2-an500 drivers: CMSDK UART0 console, SysTick tick and time, semihosting halt. These define
// the link-time hooks of platform/board_hooks.hpp.
#include "board.hpp"

#include <cstddef>
#include <cstdint>

#include "platform/board_hooks.hpp"

namespace rovernav::bsp {
namespace {

struct CmsdkUart {
  volatile std::uint32_t data;
  volatile std::uint32_t state;  // bit 0: TX buffer full
  volatile std::uint32_t ctrl;   // bit 0: TX enable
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
SysTick& systick() {
  return *reinterpret_cast<SysTick*>(kSysTickBase);
}

// Time is (completed SysTick periods) * period + the counted-down part of the current one. The
// SysTick interrupt is the only writer of g_periods.
volatile std::uint64_t g_periods = 0;
std::uint32_t g_reload = 0;  // counts per period minus one; 0 while stopped
std::uint32_t g_period_ns = 0;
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

void uart_init() {
  uart0().bauddiv = 16;  // smallest legal divisor; QEMU ignores the rate
  uart0().ctrl = 0x1;    // TX enable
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
  if (g_reload == 0U) {
    return 0;
  }
  std::uint64_t periods = 0;
  std::uint32_t val = 0;
  std::uint32_t primask = 0;
  __asm volatile("mrs %0, primask\n cpsid i" : "=r"(primask)::"memory");
  periods = g_periods;
  val = systick().val;
  // A wrap that the interrupt has not yet counted shows as COUNTFLAG; reading CTRL clears it, so
  // the interrupt handler counts by its own entry instead and we re-read VAL after the check.
  if ((*reinterpret_cast<volatile std::uint32_t*>(0xE000ED04) & (1U << 26)) != 0U) {
    periods += 1U;  // SysTick pending: a period ended but the handler has not run yet
    val = systick().val;
  }
  __asm volatile("msr primask, %0" ::"r"(primask) : "memory");
  const std::uint64_t counted = std::uint64_t{g_reload} - val;
  return periods * g_period_ns + counted * 1'000'000'000ULL / kSysClockHz;
}

bool board_tick_start(std::uint32_t period_ns, void (*handler)(void*), void* context) {
  using namespace rovernav::bsp;
  const std::uint64_t counts = std::uint64_t{period_ns} * kSysClockHz / 1'000'000'000ULL;
  if (handler == nullptr || counts < 2U || counts > 0x01000000U) {
    return false;
  }
  g_tick_handler = handler;
  g_tick_context = context;
  g_period_ns = period_ns;
  g_reload = static_cast<std::uint32_t>(counts - 1U);
  systick().load = g_reload;
  systick().val = 0;
  systick().ctrl = 0x7;  // processor clock, interrupt, enable
  return true;
}

void board_tick_stop() {
  rovernav::bsp::systick().ctrl = 0;
  rovernav::bsp::g_tick_handler = nullptr;
}

void SysTick_Handler() {
  using namespace rovernav::bsp;
  g_periods = g_periods + 1U;
  if (g_tick_handler != nullptr) {
    g_tick_handler(g_tick_context);
  }
}
}
