// Instructions per scheduler tick with one heartbeat task.
#include <cstdio>

#include "fsw/heartbeat/heartbeat.hpp"
#include "fsw/sched/scheduler.hpp"
#include "instr_section.hpp"

namespace {
std::uint64_t g_now_ns = 0;
std::uint64_t fake_now() {
  return g_now_ns;
}
}  // namespace

int main() {
  using namespace rovernav;
  static heartbeat::Heartbeat beat;
  static sched::Scheduler scheduler;
  const sched::TaskEntry table[] = {{"heartbeat", &beat, 1, 1'000'000}};
  if (!beat.configure({1000}) || !scheduler.configure({table, 1, 10'000'000, fake_now, nullptr})) {
    return 1;
  }
  constexpr int kTicks = 1000;
  {
    bench::InstrSection section("scheduler: 1000 ticks, 1 task");
    for (int i = 0; i < kTicks; ++i) {
      g_now_ns += 10'000'000;
      scheduler.on_tick();
    }
  }
  std::printf("ticks run: %u\n", scheduler.stats().ticks);
  return 0;
}
