#include <CppUTest/TestHarness.h>

#include "fsw/events/events.hpp"
#include "fsw/sched/scheduler.hpp"

using namespace rovernav;

namespace {

std::uint64_t g_fake_ns = 0;
std::uint64_t fake_now() {
  return g_fake_ns;
}

//! A task that records its runs and takes a set time (advancing the fake clock).
class TimedTask final : public sched::Task {
 public:
  explicit TimedTask(std::uint64_t cost_ns) : cost_ns_(cost_ns) {}
  void run(std::uint32_t tick) override {
    ticks_[runs_ % 64] = tick;
    ++runs_;
    g_fake_ns += cost_ns_;
  }
  std::uint32_t runs_ = 0;
  std::uint32_t ticks_[64] = {};
  std::uint64_t cost_ns_;
};

//! A background job of a fixed number of slices.
class SlicedJob final : public sched::BackgroundJob {
 public:
  bool step() override {
    g_fake_ns += 1000;
    ++steps_;
    return steps_ < 3;
  }
  int steps_ = 0;
};

constexpr std::uint32_t kPeriodNs = 10'000'000;

//! Delivers one tick at the fake time `tick * period`.
void tick_at(sched::Scheduler& s, std::uint32_t tick_number) {
  g_fake_ns = std::uint64_t{tick_number} * kPeriodNs;
  s.on_tick();
}

}  // namespace

TEST_GROUP(Scheduler){void setup() override{g_fake_ns = 0;
events::log().clear();
}
}
;

TEST(Scheduler, RunsEachTaskAtItsRateDivisorInTableOrder) {
  // GIVEN tasks at divisors 1, 2 and 5
  TimedTask every(100), half(100), fifth(100);
  const sched::TaskEntry table[] = {
      {"every", &every, 1, 1'000}, {"half", &half, 2, 1'000}, {"fifth", &fifth, 5, 1'000}};
  sched::Scheduler s;
  CHECK(s.configure({table, 3, kPeriodNs, fake_now, nullptr}));
  // WHEN ten ticks arrive on time
  for (std::uint32_t t = 0; t < 10; ++t) {
    tick_at(s, t);
  }
  // THEN they ran 10, 5 and 2 times, on the ticks their divisors select
  LONGS_EQUAL(10, every.runs_);
  LONGS_EQUAL(5, half.runs_);
  LONGS_EQUAL(2, fifth.runs_);
  LONGS_EQUAL(0, fifth.ticks_[0]);
  LONGS_EQUAL(5, fifth.ticks_[1]);
  LONGS_EQUAL(8, half.ticks_[4]);
  LONGS_EQUAL(10, s.stats().ticks);
  LONGS_EQUAL(0, s.stats().slipped_ticks);
  STRCMP_EQUAL("half", s.task_name(1));
}

TEST(Scheduler, MeasuresRunTimeAndCountsBudgetOverruns) {
  // GIVEN a task that takes 300 ns against a 200 ns budget, and one within budget
  TimedTask slow(300), quick(50);
  const sched::TaskEntry table[] = {{"slow", &slow, 1, 200}, {"quick", &quick, 1, 200}};
  sched::Scheduler s;
  CHECK(s.configure({table, 2, kPeriodNs, fake_now, nullptr}));
  // WHEN four ticks run
  for (std::uint32_t t = 0; t < 4; ++t) {
    tick_at(s, t);
  }
  // THEN run times are measured per task and only the slow one overruns, with an event each
  LONGS_EQUAL(300, s.task_stats(0).last_ns);
  LONGS_EQUAL(300, s.task_stats(0).max_ns);
  LONGS_EQUAL(1200, s.task_stats(0).total_ns);
  LONGS_EQUAL(4, s.task_stats(0).overruns);
  LONGS_EQUAL(50, s.task_stats(1).last_ns);
  LONGS_EQUAL(0, s.task_stats(1).overruns);
  LONGS_EQUAL(4, events::log().count_of(sched::kEventTaskOverrun));
  LONGS_EQUAL(0, s.stats().tick_overruns);
}

TEST(Scheduler, CountsSlippedTicksFromGapsInTheTick) {
  TimedTask task(10);
  const sched::TaskEntry table[] = {{"task", &task, 1, 1'000}};
  sched::Scheduler s;
  CHECK(s.configure({table, 1, kPeriodNs, fake_now, nullptr}));
  // GIVEN ticks 0, 1, then 4 (two missed), then 5, then 9 (three missed)
  tick_at(s, 0);
  tick_at(s, 1);
  tick_at(s, 4);
  tick_at(s, 5);
  tick_at(s, 9);
  // THEN five ran and five slipped, with a slip event per gap
  LONGS_EQUAL(5, s.stats().ticks);
  LONGS_EQUAL(5, s.stats().slipped_ticks);
  LONGS_EQUAL(2, events::log().count_of(sched::kEventTickSlip));
}

TEST(Scheduler, JitterWithinHalfAPeriodIsNotASlip) {
  TimedTask task(10);
  const sched::TaskEntry table[] = {{"task", &task, 1, 1'000}};
  sched::Scheduler s;
  CHECK(s.configure({table, 1, kPeriodNs, fake_now, nullptr}));
  g_fake_ns = 0;
  s.on_tick();
  g_fake_ns = kPeriodNs + kPeriodNs * 4 / 10;  // late by 0.4 period
  s.on_tick();
  g_fake_ns = 2 * kPeriodNs;  // early by 0.4 period relative to the late one
  s.on_tick();
  LONGS_EQUAL(0, s.stats().slipped_ticks);
}

TEST(Scheduler, TickWorkLongerThanThePeriodIsATickOverrun) {
  TimedTask hog(kPeriodNs + 1);
  const sched::TaskEntry table[] = {{"hog", &hog, 1, kPeriodNs * 2}};
  sched::Scheduler s;
  CHECK(s.configure({table, 1, kPeriodNs, fake_now, nullptr}));
  tick_at(s, 0);
  LONGS_EQUAL(1, s.stats().tick_overruns);
  LONGS_EQUAL(0, s.task_stats(0).overruns);
}

TEST(Scheduler, BackgroundJobRunsInSlicesBetweenTicksAndIsTimed) {
  // GIVEN a three-slice background job beside a tick task
  TimedTask task(10);
  SlicedJob job;
  const sched::TaskEntry table[] = {{"task", &task, 1, 1'000}};
  sched::Scheduler s;
  CHECK(s.configure({table, 1, kPeriodNs, fake_now, &job}));
  // WHEN the main loop alternates background slices and ticks
  tick_at(s, 0);
  CHECK(s.run_background());
  tick_at(s, 1);
  CHECK(s.run_background());
  CHECK_FALSE(s.run_background());
  tick_at(s, 2);
  // THEN the job's slices did not delay or drop a tick, and its time is counted
  LONGS_EQUAL(3, task.runs_);
  LONGS_EQUAL(0, s.stats().slipped_ticks);
  LONGS_EQUAL(3, s.stats().background_steps);
  LONGS_EQUAL(3000, s.stats().background_ns);
}

TEST(Scheduler, NoBackgroundJobMeansNothingToDo) {
  TimedTask task(10);
  const sched::TaskEntry table[] = {{"task", &task, 1, 1'000}};
  sched::Scheduler s;
  CHECK(s.configure({table, 1, kPeriodNs, fake_now, nullptr}));
  CHECK_FALSE(s.run_background());
  LONGS_EQUAL(0, s.stats().background_steps);
}

TEST(Scheduler, RejectsBadTables) {
  TimedTask task(10);
  sched::Scheduler s;
  const sched::TaskEntry zero_divisor[] = {{"t", &task, 0, 1'000}};
  const sched::TaskEntry no_task[] = {{"t", nullptr, 1, 1'000}};
  const sched::TaskEntry zero_budget[] = {{"t", &task, 1, 0}};
  const sched::TaskEntry good[] = {{"t", &task, 1, 1'000}};
  CHECK_FALSE(s.configure({zero_divisor, 1, kPeriodNs, fake_now, nullptr}));
  CHECK_FALSE(s.configure({no_task, 1, kPeriodNs, fake_now, nullptr}));
  CHECK_FALSE(s.configure({zero_budget, 1, kPeriodNs, fake_now, nullptr}));
  CHECK_FALSE(s.configure({good, 0, kPeriodNs, fake_now, nullptr}));
  CHECK_FALSE(s.configure({good, config::kMaxScheduledTasks + 1, kPeriodNs, fake_now, nullptr}));
  CHECK_FALSE(s.configure({good, 1, 0, fake_now, nullptr}));
  CHECK_FALSE(s.configure({good, 1, kPeriodNs, nullptr, nullptr}));
  CHECK_FALSE(s.configured());
  CHECK(s.configure({good, 1, kPeriodNs, fake_now, nullptr}));
  CHECK(s.configured());
}
