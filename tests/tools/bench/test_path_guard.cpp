// The path guard in the closed loop: a goal trial whose filter is pushed 0.4 m off the truth on
// purpose still touches no rock, because a forward step that the latest range map shows running
// into a rock is refused whatever the filter believes. Its own executable, so that CTest runs it
// beside the other closed-loop groups.
#include <cmath>

#include "fsw/guidance/guidance.hpp"
#include "tools/bench/trials.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::bench;

namespace {

// The obstructed trial of seed 1 at Level 4 without landmarks (the paper's setup), the filter
// started 0.4 m north of the true start and sure of it (the bench's P0 is zero). Believing itself
// 0.4 m farther from the pit's south wall and the row's southern rock than it is, the planner
// leads the rover round the row's southern end into that rock: without the guard the rover
// touches it in iteration 77 (measured by switching the guard off). 80 iterations cover that.
constexpr std::uint64_t kSeed = 1;
constexpr std::uint32_t kIterations = 80;
constexpr double kPushM = 0.4;

std::uint32_t count_events(const TrialResult& result, std::uint16_t id) {
  std::uint32_t n = 0;
  for (const TrialEvent& e : result.faults.events) {
    n += e.event.id == id ? 1U : 0U;
  }
  return n;
}

}  // namespace

TEST_GROUP(BenchPathGuard){};

TEST(BenchPathGuard, AGoalTrialWhoseFilterIsPushedOffTouchesNoRock) {
  // GIVEN the trial with its filter pushed 0.4 m off
  TrialOptions options;
  options.seed = kSeed;
  options.iterations = kIterations;
  options.level_px = 4;
  options.landmark_sightings = 0;
  TrialSetup setup = make_trial(Scenario::kObstructed, options);
  setup.filter_start_error = geometry::Pose2{0.0, kPushM, 0.0};
  // WHEN the flight software drives it
  TrialResult result;
  std::string error;
  CHECK_TEXT(run_trial(setup, nullptr, &result, &error), error.c_str());
  LONGS_EQUAL(kIterations, result.records.size());
  // THEN the filter stayed pushed off: no landmark pulled it back, and registration measures
  // motion, not where the rover is
  std::uint32_t pushed = 0;
  for (const TrialRecord& r : result.records) {
    pushed += std::hypot(r.filter.x_m - r.truth.x_m, r.filter.y_m - r.truth.y_m) > 0.3 ? 1U : 0U;
  }
  CHECK(pushed >= kIterations * 9U / 10U);
  // AND the guard refused forward steps into what the range map showed, and no rock was touched
  CHECK(count_events(result, guidance::kEventPathBlocked) >= 1U);
  LONGS_EQUAL(0, result.row.collisions);
}

TEST(BenchPathGuard, AGoalTrialWhosePoseGrowsTooUncertainForTheRowsGapsStopsAndSaysSo) {
  // GIVEN the obstructed trial of seed 2 at Level 4 without landmarks: the row's ends leave the
  // rover's centre 0.32 m beside the walls, so 3 sigma of the growing position uncertainty soon
  // exceeds what the route keeps free there
  TrialOptions options;
  options.seed = 2;
  options.iterations = 60;
  options.level_px = 4;
  options.landmark_sightings = 0;
  options.pose_margin_sigmas = 3.0;
  // WHEN the flight software drives it with a 3-sigma pose margin
  TrialResult result;
  std::string error;
  CHECK_TEXT(run_trial(make_trial(Scenario::kObstructed, options), nullptr, &result, &error),
             error.c_str());
  // THEN it stops short of the goal, once, and says so; no rock was touched
  LONGS_EQUAL(1, count_events(result, guidance::kEventPoseTooUncertain));
  CHECK(result.records.size() < options.iterations);
  CHECK(result.true_goal_distance_m > 1.0);
  LONGS_EQUAL(0, result.row.collisions);
  // AND with the paper's planner, which trusts the pose, the same trial drives on
  options.pose_margin_sigmas = 0.0;
  TrialResult trusting;
  CHECK_TEXT(run_trial(make_trial(Scenario::kObstructed, options), nullptr, &trusting, &error),
             error.c_str());
  LONGS_EQUAL(0, count_events(trusting, guidance::kEventPoseTooUncertain));
  CHECK(trusting.records.size() > 2U * result.records.size());
}
