// Posix backend of platform/: CLOCK_MONOTONIC, a recursive lock, stdout, abort().
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "platform/assert.hpp"
#include "platform/console.hpp"
#include "platform/critical_section.hpp"
#include "platform/tick.hpp"
#include "platform/time.hpp"

namespace rovernav::platform {
namespace {

std::recursive_mutex& global_lock() {
  static std::recursive_mutex lock;
  return lock;
}

FatalRecord g_fatal{nullptr, 0, nullptr, 0};

struct PosixTick {
  std::uint32_t period_ns = 0;
  TickHandler handler = nullptr;
  void* context = nullptr;
  std::uint64_t next_ns = 0;
};
PosixTick g_tick;

}  // namespace

std::uint64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::uint64_t>(now.tv_sec) * 1000000000ULL +
         static_cast<std::uint64_t>(now.tv_nsec);
}

std::uint32_t critical_enter() {
  global_lock().lock();
  return 0;
}

void critical_exit(std::uint32_t /*state*/) {
  global_lock().unlock();
}

void console_write(const char* text, std::size_t length) {
  std::fwrite(text, 1, length, stdout);
  std::fflush(stdout);
}

[[noreturn]] void fatal(const char* file, std::int32_t line, const char* reason) {
  g_fatal = FatalRecord{file, line, reason, g_fatal.count + 1U};
  std::fprintf(stderr, "FATAL %s:%d: %s\n", file, static_cast<int>(line), reason);
  std::fflush(stderr);
  std::abort();
}

const FatalRecord& last_fatal() {
  return g_fatal;
}

bool tick_start(std::uint32_t period_ns, TickHandler handler, void* context) {
  if (period_ns == 0U || handler == nullptr) {
    return false;
  }
  g_tick = PosixTick{period_ns, handler, context, monotonic_ns() + period_ns};
  return true;
}

void tick_stop() {
  g_tick = PosixTick{};
}

void wait_for_interrupt() {
  if (g_tick.handler == nullptr) {
    return;
  }
  const std::uint64_t now_ns = monotonic_ns();
  if (now_ns < g_tick.next_ns) {
    const std::uint64_t wait_ns = g_tick.next_ns - now_ns;
    timespec nap{static_cast<time_t>(wait_ns / 1000000000ULL),
                 static_cast<long>(wait_ns % 1000000000ULL)};
    nanosleep(&nap, nullptr);
  }
  g_tick.next_ns += g_tick.period_ns;
  g_tick.handler(g_tick.context);
}

}  // namespace rovernav::platform
