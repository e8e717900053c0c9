#pragma once
// The rate-group scheduler: a const table of (task, rate divisor, budget) run from the board's
// tick, plus one background job that runs between ticks (the vision pipeline). Like F Prime's
// RateGroupDriver it counts per-task run time, budget overruns and slipped ticks.
#include <array>
#include <cstddef>
#include <cstdint>

#include "fsw/config/config.hpp"
#include "fsw/events/events.hpp"

namespace rovernav::sched {

//! Something the tick runs. `tick` counts ticks since the scheduler started, from 0.
class Task {
 public:
  virtual void run(std::uint32_t tick) = 0;

 protected:
  ~Task() = default;
};

//! The background slot. step() does one bounded slice of work and returns true while more
//! remains; it runs in thread context and the tick preempts it (board) or waits for the slice
//! to end (host).
class BackgroundJob {
 public:
  virtual bool step() = 0;

 protected:
  ~BackgroundJob() = default;
};

//! One row of a board's schedule table.
struct TaskEntry {
  const char* name;
  Task* task;
  std::uint32_t rate_divisor;  //!< runs on ticks where tick % rate_divisor == 0
  std::uint32_t budget_ns;     //!< a run longer than this is an overrun
};

//! Telemetry of one task.
struct TaskStats {
  std::uint32_t runs;
  std::uint32_t overruns;
  std::uint64_t last_ns;
  std::uint64_t max_ns;
  std::uint64_t total_ns;
};

//! Telemetry of the scheduler as a whole.
struct SchedulerStats {
  std::uint32_t ticks;          //!< ticks whose work ran
  std::uint32_t slipped_ticks;  //!< ticks that came and went while earlier tick work still ran
  std::uint32_t tick_overruns;  //!< ticks whose work took longer than the tick period
  std::uint32_t background_steps;
  std::uint64_t background_ns;
};

//! Clock the scheduler measures with (platform::monotonic_ns on boards; a fake in tests).
using ClockFn = std::uint64_t (*)();

struct Config {
  const TaskEntry* table;
  std::size_t task_count;
  std::uint32_t tick_period_ns;
  ClockFn now_ns;
  BackgroundJob* background;  //!< may be null
};

//! Event ids.
enum EventId : std::uint16_t {
  kEventTaskOverrun = events::kSchedulerBase + 1,  //!< arg0 task index, arg1 run time in us
  kEventTickSlip = events::kSchedulerBase + 2,     //!< arg0 ticks slipped, arg1 total slipped
};

class Scheduler {
 public:
  Scheduler() = default;

  //! Validates and stores the table; false (and unconfigured) when a row or the period is bad.
  bool configure(const Config& config);

  //! Runs the tick's due tasks, in table order. Called from the tick.
  void on_tick();

  //! Runs one slice of the background job; returns true while it has more work.
  bool run_background();

  const SchedulerStats& stats() const { return stats_; }
  //! Statistics of table row i (i < task_count).
  const TaskStats& task_stats(std::size_t i) const;
  std::size_t task_count() const { return config_.task_count; }
  const char* task_name(std::size_t i) const;
  bool configured() const { return configured_; }

 private:
  Config config_{nullptr, 0, 0, nullptr, nullptr};
  bool configured_ = false;
  bool started_ = false;
  std::uint32_t tick_ = 0;
  std::uint64_t last_tick_start_ns_ = 0;
  SchedulerStats stats_{0, 0, 0, 0, 0};
  std::array<TaskStats, config::kMaxScheduledTasks> task_stats_{};
};

}  // namespace rovernav::sched

namespace rovernav::sched {
//! Writes the scheduler's and every task's statistics to the platform console, one line each:
//! `TASK name=<n> runs=<r> overruns=<o> last_ns=<l> max_ns=<m> total_ns=<t>` and
//! `SCHED ticks=<t> slipped=<s> tick_overruns=<o> background_steps=<b> background_ns=<n>`.
void dump_to_console(const Scheduler& scheduler);
}  // namespace rovernav::sched
