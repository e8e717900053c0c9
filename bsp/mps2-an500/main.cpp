// Flight image entry point on the mps2-an500: boot, run the schedule for a fixed number of ticks,
// report the event log and task statistics on UART0, and exit through semihosting.
//
// Boot modes, chosen by the semihosting command line (qemu `-append`):
//   (none)        the demo run; exit status 0
//   fail-assert   a deliberate programmer error (an unconfigured component is run); the fatal
//                 handler reports it and the image exits non-zero
#include "board.hpp"
#include "fsw/events/events.hpp"
#include "platform/assert.hpp"
#include "platform/board_hooks.hpp"
#include "platform/console.hpp"
#include "platform/tick.hpp"
#include "topology.hpp"

namespace {

constexpr std::uint32_t kDemoTicks = 100;
constexpr std::uint32_t kFailAssertAtTick = 5;

bool contains(const char* text, const char* word) {
  for (const char* start = text; *start != '\0'; ++start) {
    const char* a = start;
    const char* b = word;
    while (*a != '\0' && *b != '\0' && *a == *b) {
      ++a;
      ++b;
    }
    if (*b == '\0') {
      return true;
    }
  }
  return false;
}

void on_tick(void* context) {
  static_cast<rovernav::sched::Scheduler*>(context)->on_tick();
}

}  // namespace

int main() {
  using namespace rovernav;
  bsp::timer_init();
  bsp::uart_init();
  platform::console_print("rovernav flight image, board mps2-an500\n");
  const bool fail_assert = contains(bsp::semihosting_cmdline(), "fail-assert");

  RN_ASSERT(topology::configure());
  RN_ASSERT(platform::tick_start(config::kTickPeriodNs, on_tick, &topology::scheduler));

  heartbeat::Heartbeat unconfigured;  // the fail-assert mode's deliberate error
  while (topology::scheduler.stats().ticks < kDemoTicks) {
    if (fail_assert && topology::scheduler.stats().ticks >= kFailAssertAtTick) {
      unconfigured.run(0);
    }
    if (!topology::scheduler.run_background()) {
      platform::wait_for_interrupt();
    }
  }
  platform::tick_stop();

  events::dump_to_console();
  sched::dump_to_console(topology::scheduler);
  const navigation::NavigationStats& nav = topology::sequencer.stats();
  platform::console_print("NAV iterations=");
  platform::console_print_uint(nav.iterations);
  platform::console_print(" vision_used=");
  platform::console_print_uint(nav.vision_used);
  platform::console_print(" vision_failed_acquire=");
  platform::console_print_uint(
      nav.vision_failed[static_cast<std::size_t>(navigation::VisionFailure::kAcquire)]);
  platform::console_print(" turns_left=");
  platform::console_print_uint(nav.turns_left);
  platform::console_print(" forwards=");
  platform::console_print_uint(nav.forwards);
  platform::console_print("\n");
  bsp::print_stack_use();
  platform::console_print("BOOT OK ticks=");
  platform::console_print_uint(topology::scheduler.stats().ticks);
  platform::console_print("\n");
  board_halt(0);
}
