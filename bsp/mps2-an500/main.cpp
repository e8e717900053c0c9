// Flight image entry point on the mps2-an500: boot, run the schedule for a fixed number of ticks,
// report the event log and task statistics on UART0, and exit through semihosting.
//
// Boot modes, chosen by the semihosting command line (qemu `-append`):
//   (none)        the demo run; exit status 0
//   fail-assert   a deliberate programmer error (an unconfigured component is run); the fatal
//                 handler reports it and the image exits non-zero
//   hang-background  a background stage loops forever on purpose; the watchdog resets the board,
//                 which boots into safe mode (navigation idle) and exits status 0
//
// After a watchdog reset the image runs in safe mode whatever the command line: the sequencer
// stays idle (no iteration, motors off) while the tick still serves commands and telemetry.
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
constexpr std::uint32_t kHangAtTick = 5;
// Longer than the longest background step, a Level-1 range map at its board ceiling
// (tests/flight/board_ceilings.cmake) on a processor of 100 M instructions per second.
constexpr std::uint32_t kBackgroundStallTicks = 600;
// Several tick periods, so that a late tick now and then does not reset the board.
constexpr std::uint32_t kWatchdogTimeoutNs = 10U * rovernav::config::kTickPeriodNs;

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

// What the tick saw last period, to tell whether this one met its deadlines.
std::uint32_t g_seen_slipped = 0;
std::uint32_t g_seen_overruns = 0;
std::uint32_t g_seen_background_steps = 0;
std::uint32_t g_background_stall_ticks = 0;

// Kicks the watchdog only while every rate group met its deadline and the background moves.
void on_tick(void* context) {
  auto* scheduler = static_cast<rovernav::sched::Scheduler*>(context);
  scheduler->on_tick();
  const rovernav::sched::SchedulerStats& st = scheduler->stats();
  const bool deadlines_met =
      st.slipped_ticks == g_seen_slipped && st.tick_overruns == g_seen_overruns;
  g_seen_slipped = st.slipped_ticks;
  g_seen_overruns = st.tick_overruns;
  if (st.background_steps != g_seen_background_steps) {
    g_seen_background_steps = st.background_steps;
    g_background_stall_ticks = 0;
  } else if (g_background_stall_ticks < kBackgroundStallTicks) {
    ++g_background_stall_ticks;
  }
  if (deadlines_met && g_background_stall_ticks < kBackgroundStallTicks) {
    rovernav::bsp::watchdog_kick();
  }
}

// The hang-background mode's deliberate fault: a stage that never returns.
[[noreturn]] void hang_stage() {
  for (volatile std::uint32_t spin = 0;; spin = spin + 1U) {
  }
}

}  // namespace

int main() {
  using namespace rovernav;
  bsp::timer_init();
  bsp::uart_init();
  platform::console_print("rovernav flight image, board mps2-an500\n");
  const bsp::ResetReason reset_reason = bsp::take_reset_reason();
  const bool safe_mode = reset_reason == bsp::ResetReason::kWatchdog;
  const char* cmdline = bsp::semihosting_cmdline();
  const bool fail_assert = !safe_mode && contains(cmdline, "fail-assert");
  const bool hang_background = !safe_mode && contains(cmdline, "hang-background");
  if (safe_mode) {
    platform::console_print("SAFE MODE reason=watchdog\n");
  }

  RN_ASSERT(topology::configure(safe_mode ? navigation::Mode::kIdle : navigation::Mode::kReactive));
  if (safe_mode) {
    topology::fault_protection.enter_safe_mode(health::Fault::kWatchdog, 0);
  }
  bsp::watchdog_start(kWatchdogTimeoutNs);
  RN_ASSERT(platform::tick_start(config::kTickPeriodNs, on_tick, &topology::scheduler));

  heartbeat::Heartbeat unconfigured;  // the fail-assert mode's deliberate error
  while (topology::scheduler.stats().ticks < kDemoTicks) {
    if (fail_assert && topology::scheduler.stats().ticks >= kFailAssertAtTick) {
      unconfigured.run(0);
    }
    if (hang_background && topology::scheduler.stats().ticks >= kHangAtTick) {
      hang_stage();
    }
    if (!topology::scheduler.run_background()) {
      platform::wait_for_interrupt();
    }
  }
  platform::tick_stop();
  bsp::watchdog_stop();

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
