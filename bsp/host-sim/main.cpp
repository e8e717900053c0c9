// The flight software as a host process: boot, run the schedule for a number of ticks on the
// posix tick, report the event log and task statistics on stdout.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "fsw/events/events.hpp"
#include "platform/assert.hpp"
#include "platform/console.hpp"
#include "platform/tick.hpp"
#include "platform/time.hpp"
#include "topology.hpp"

namespace {
void on_tick(void* context) {
  static_cast<rovernav::sched::Scheduler*>(context)->on_tick();
}

void usage(FILE* out) {
  std::fprintf(out,
               "usage: rovernav-host-sim [--ticks N]\n"
               "Runs the flight schedule on the host for N ticks (default 100, 10 ms each),\n"
               "then prints the event log and the task statistics.\n");
}
}  // namespace

int main(int argc, char** argv) {
  using namespace rovernav;
  long ticks = 100;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      usage(stdout);
      return 0;
    }
    if (std::strcmp(argv[i], "--ticks") == 0 && i + 1 < argc) {
      char* end = nullptr;
      ticks = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || ticks <= 0 || ticks > 1'000'000) {
        std::fprintf(stderr, "rovernav-host-sim: --ticks wants a whole number 1..1000000\n");
        return 2;
      }
      continue;
    }
    std::fprintf(stderr, "rovernav-host-sim: unknown argument '%s'\n", argv[i]);
    usage(stderr);
    return 2;
  }
  platform::console_print("rovernav flight software, board host-sim\n");
  RN_ASSERT(topology::configure(nullptr, platform::monotonic_ns));  // no simulator: no hardware
  RN_ASSERT(platform::tick_start(config::kTickPeriodNs, on_tick, &topology::scheduler));
  while (topology::scheduler.stats().ticks < static_cast<std::uint32_t>(ticks)) {
    if (!topology::scheduler.run_background()) {
      platform::wait_for_interrupt();
    }
  }
  platform::tick_stop();
  events::dump_to_console();
  sched::dump_to_console(topology::scheduler);
  return 0;
}
