#include "fsw/sched/scheduler.hpp"

#include "platform/assert.hpp"

namespace rovernav::sched {

bool Scheduler::configure(const Config& config) {
  configured_ = false;
  if (config.table == nullptr || config.task_count == 0U ||
      config.task_count > config::kMaxScheduledTasks || config.tick_period_ns == 0U ||
      config.now_ns == nullptr) {
    return false;
  }
  for (std::size_t i = 0; i < config.task_count; ++i) {
    const TaskEntry& row = config.table[i];
    if (row.task == nullptr || row.rate_divisor == 0U || row.budget_ns == 0U) {
      return false;
    }
  }
  config_ = config;
  task_stats_.fill(TaskStats{0, 0, 0, 0, 0});
  stats_ = SchedulerStats{0, 0, 0, 0, 0};
  tick_ = 0;
  started_ = false;
  configured_ = true;
  return true;
}

void Scheduler::on_tick() {
  RN_ASSERT(configured_);
  const std::uint64_t start_ns = config_.now_ns();
  if (started_) {
    // Ticks are periodic: a gap of k periods means k - 1 ticks were never delivered.
    const std::uint64_t gap_ns = start_ns - last_tick_start_ns_;
    const std::uint64_t periods = (gap_ns + config_.tick_period_ns / 2U) / config_.tick_period_ns;
    if (periods > 1U) {
      const auto slipped = static_cast<std::uint32_t>(periods - 1U);
      stats_.slipped_ticks += slipped;
      events::raise(kEventTickSlip, platform::Severity::kWarning,
                    static_cast<std::int32_t>(slipped),
                    static_cast<std::int32_t>(stats_.slipped_ticks));
    }
  }
  started_ = true;
  last_tick_start_ns_ = start_ns;

  std::uint64_t task_start_ns = start_ns;
  for (std::size_t i = 0; i < config_.task_count; ++i) {
    const TaskEntry& row = config_.table[i];
    if (tick_ % row.rate_divisor != 0U) {
      continue;
    }
    row.task->run(tick_);
    const std::uint64_t end_ns = config_.now_ns();
    const std::uint64_t run_ns = end_ns - task_start_ns;
    task_start_ns = end_ns;
    TaskStats& s = task_stats_[i];
    ++s.runs;
    s.last_ns = run_ns;
    s.total_ns += run_ns;
    s.max_ns = (run_ns > s.max_ns) ? run_ns : s.max_ns;
    if (run_ns > row.budget_ns) {
      ++s.overruns;
      events::raise(kEventTaskOverrun, platform::Severity::kWarning, static_cast<std::int32_t>(i),
                    static_cast<std::int32_t>(run_ns / 1000U));
    }
  }
  if (task_start_ns - start_ns > config_.tick_period_ns) {
    ++stats_.tick_overruns;
  }
  ++stats_.ticks;
  ++tick_;
}

bool Scheduler::run_background() {
  RN_ASSERT(configured_);
  if (config_.background == nullptr) {
    return false;
  }
  const std::uint64_t start_ns = config_.now_ns();
  const bool more = config_.background->step();
  stats_.background_ns += config_.now_ns() - start_ns;
  ++stats_.background_steps;
  return more;
}

const TaskStats& Scheduler::task_stats(std::size_t i) const {
  RN_ASSERT(i < config_.task_count);
  return task_stats_[i];
}

const char* Scheduler::task_name(std::size_t i) const {
  RN_ASSERT(i < config_.task_count);
  return config_.table[i].name;
}

}  // namespace rovernav::sched

#include "platform/console.hpp"

namespace rovernav::sched {

void dump_to_console(const Scheduler& scheduler) {
  using platform::console_print;
  using platform::console_print_uint;
  for (std::size_t i = 0; i < scheduler.task_count(); ++i) {
    const TaskStats& s = scheduler.task_stats(i);
    console_print("TASK name=");
    console_print(scheduler.task_name(i));
    console_print(" runs=");
    console_print_uint(s.runs);
    console_print(" overruns=");
    console_print_uint(s.overruns);
    console_print(" last_ns=");
    console_print_uint(s.last_ns);
    console_print(" max_ns=");
    console_print_uint(s.max_ns);
    console_print(" total_ns=");
    console_print_uint(s.total_ns);
    console_print("\n");
  }
  const SchedulerStats& st = scheduler.stats();
  console_print("SCHED ticks=");
  console_print_uint(st.ticks);
  console_print(" slipped=");
  console_print_uint(st.slipped_ticks);
  console_print(" tick_overruns=");
  console_print_uint(st.tick_overruns);
  console_print(" background_steps=");
  console_print_uint(st.background_steps);
  console_print(" background_ns=");
  console_print_uint(st.background_ns);
  console_print("\n");
}

}  // namespace rovernav::sched
