#include <CppUTest/TestHarness.h>

#include <time.h>

#include <atomic>
#include <thread>

#include "platform/critical_section.hpp"
#include "platform/tick.hpp"
#include "platform/time.hpp"

namespace platform = rovernav::platform;

TEST_GROUP(Time){};

TEST(Time, MonotonicNeverGoesBackwards) {
  std::uint64_t previous = platform::monotonic_ns();
  for (int i = 0; i < 10000; ++i) {
    const std::uint64_t now = platform::monotonic_ns();
    CHECK(now >= previous);
    previous = now;
  }
}

TEST(Time, MonotonicAdvancesWithRealTime) {
  // GIVEN a 20 ms sleep  THEN the clock moves by at least 20 ms and by less than 2 s
  const std::uint64_t start = platform::monotonic_ns();
  timespec nap{0, 20'000'000};
  nanosleep(&nap, nullptr);
  const std::uint64_t elapsed = platform::monotonic_ns() - start;
  CHECK(elapsed >= 20'000'000ULL);
  CHECK(elapsed < 2'000'000'000ULL);
}

namespace {
int g_ticks = 0;
void count_tick(void* context) {
  ++*static_cast<int*>(context);
}
}  // namespace

TEST(Time, PosixTickIsDeliveredOncePerWaitAtItsPeriod) {
  // GIVEN a 5 ms tick
  g_ticks = 0;
  CHECK(platform::tick_start(5'000'000, count_tick, &g_ticks));
  const std::uint64_t start = platform::monotonic_ns();
  // WHEN we wait ten times
  for (int i = 0; i < 10; ++i) {
    platform::wait_for_interrupt();
  }
  platform::tick_stop();
  // THEN ten ticks came, no sooner than ten periods
  LONGS_EQUAL(10, g_ticks);
  CHECK(platform::monotonic_ns() - start >= 50'000'000ULL);
  // AND a stopped tick delivers nothing
  platform::wait_for_interrupt();
  LONGS_EQUAL(10, g_ticks);
}

TEST(Time, TickRejectsZeroPeriodAndMissingHandler) {
  CHECK_FALSE(platform::tick_start(0, count_tick, &g_ticks));
  CHECK_FALSE(platform::tick_start(1000, nullptr, nullptr));
}

TEST(Time, CriticalSectionExcludesOthersAndNests) {
  // GIVEN this thread inside a nested critical section
  std::atomic<int> entered{0};
  std::thread other;
  {
    platform::CriticalSection outer;
    platform::CriticalSection inner;
    // WHEN another thread tries to enter one
    other = std::thread([&entered] {
      platform::CriticalSection mine;
      entered = 1;
    });
    timespec nap{0, 20'000'000};
    nanosleep(&nap, nullptr);
    // THEN it waits while we hold ours
    LONGS_EQUAL(0, entered.load());
  }
  // AND gets in once both levels are left
  other.join();
  LONGS_EQUAL(1, entered.load());
}
