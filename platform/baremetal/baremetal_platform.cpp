// Baremetal backend of platform/ for Arm Cortex-M: PRIMASK critical sections, and the board's
// timer, tick and console through the link-time hooks of platform/board_hooks.hpp.
#include <cstdint>

#include "platform/assert.hpp"
#include "platform/board_hooks.hpp"
#include "platform/console.hpp"
#include "platform/critical_section.hpp"
#include "platform/tick.hpp"
#include "platform/time.hpp"

namespace rovernav::platform {
namespace {
FatalRecord g_fatal{nullptr, 0, nullptr, 0};
constexpr int kFatalExitStatus = 70;  // EX_SOFTWARE
}  // namespace

std::uint64_t monotonic_ns() {
  return board_monotonic_ns();
}

std::uint32_t critical_enter() {
  std::uint32_t primask = 0;
  __asm volatile("mrs %0, primask\n cpsid i" : "=r"(primask)::"memory");
  return primask;
}

void critical_exit(std::uint32_t state) {
  __asm volatile("msr primask, %0" ::"r"(state) : "memory");
}

void console_write(const char* text, std::size_t length) {
  board_console_write(text, length);
}

[[noreturn]] void fatal(const char* file, std::int32_t line, const char* reason) {
  (void)critical_enter();
  g_fatal = FatalRecord{file, line, reason, g_fatal.count + 1U};
  if (g_fatal.count == 1U) {  // a fault while reporting must not recurse
    console_print("FATAL ");
    console_print(file);
    console_print(":");
    console_print_int(line);
    console_print(": ");
    console_print(reason);
    console_print("\n");
  }
  board_halt(kFatalExitStatus);
}

const FatalRecord& last_fatal() {
  return g_fatal;
}

bool tick_start(std::uint32_t period_ns, TickHandler handler, void* context) {
  return board_tick_start(period_ns, handler, context);
}

void tick_stop() {
  board_tick_stop();
}

void wait_for_interrupt() {
  __asm volatile("wfi" ::: "memory");
}

}  // namespace rovernav::platform

// The C++ runtime hooks a freestanding image needs, each routed to the fatal handler: the heap
// does not exist, and a pure virtual call or a static destructor at exit is a programmer error.
extern "C" {
void* __dso_handle = nullptr;
int __cxa_atexit(void (*)(void*), void*, void*) {
  return 0;
}  // the image never exits normally
[[noreturn]] void __cxa_pure_virtual() {
  rovernav::platform::fatal(__FILE__, __LINE__, "pure virtual call");
}
}

#include <cstddef>
#include <new>
void* operator new(std::size_t) {
  rovernav::platform::fatal(__FILE__, __LINE__, "operator new");
}
void* operator new[](std::size_t) {
  rovernav::platform::fatal(__FILE__, __LINE__, "operator new[]");
}
void operator delete(void*) noexcept {
  rovernav::platform::fatal(__FILE__, __LINE__, "operator delete");
}
void operator delete[](void*) noexcept {
  rovernav::platform::fatal(__FILE__, __LINE__, "operator delete[]");
}
void operator delete(void*, std::size_t) noexcept {
  rovernav::platform::fatal(__FILE__, __LINE__, "operator delete");
}
void operator delete[](void*, std::size_t) noexcept {
  rovernav::platform::fatal(__FILE__, __LINE__, "operator delete[]");
}
