// The obstructed trial's row of rocks as a line landmark in the closed loop: the flight software
// drives the simulated rover through the first 22 iterations of the obstructed goal trial of
// seed 3, with and without the row. Its own executable, so that CTest runs it beside the
// closed-loop group.
#include <cmath>

#include "tools/bench/trials.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav::bench;

TEST_GROUP(BenchRowFix){};

TEST(BenchRowFix, TheObstructedTrialFixesItsPoseOnTheRow) {
  // GIVEN the obstructed goal trial of seed 3 at Level 1, the row designated as a line landmark,
  // and the same trial without it; neither has the walls as line landmarks, so that every line
  // fix is the row's (BenchWallSighting tests walls). The route takes the rover round an end of
  // the row from the start, so it sees the row as one cluster seldom: of seeds 1-4, only seed 3
  // fuses it within 40 iterations, first at iteration 21
  TrialOptions options;
  options.seed = 3;
  options.iterations = 22;
  options.level_px = 1;
  options.landmark_sightings = 1;
  TrialSetup setup = make_trial(Scenario::kObstructed, options);
  CHECK(setup.walls.size() == 4U);
  setup.walls.clear();
  TrialSetup no_rows = setup;
  no_rows.rows.clear();
  TrialResult with;
  TrialResult without;
  std::string error;
  CHECK_TEXT(run_trial(setup, nullptr, &with, &error), error.c_str());
  CHECK_TEXT(run_trial(no_rows, nullptr, &without, &error), error.c_str());
  // THEN the row is fused, and it takes the filter's position error down by more than a third,
  // against the iteration before and against the same iteration without the row (measured: 2.5 ->
  // 1.4 cm, heading 0.020 -> 0.010 rad; when seed 1 fused the row at iteration 11, before the
  // route, the test asked for 1 cm less across the row, and here X falls by 0.9 cm)
  CHECK(with.localisation.line_fixes >= 1U);
  LONGS_EQUAL(0, without.localisation.line_fixes);
  const TrialRecord& before = with.records[with.records.size() - 2];
  const TrialRecord& after = with.records.back();
  const TrialRecord& unfixed = without.records.back();
  CHECK(after.landmark_fixes > 0);
  CHECK(position_error_m(after.filter, after.truth) <
        0.65 * position_error_m(before.filter, before.truth));
  CHECK(position_error_m(after.filter, after.truth) <
        0.65 * position_error_m(unfixed.filter, unfixed.truth));
  CHECK(std::fabs(
            rovernav::geometry::wrap_angle_rad(after.filter.theta_rad - after.truth.theta_rad)) <
        std::fabs(
            rovernav::geometry::wrap_angle_rad(before.filter.theta_rad - before.truth.theta_rad)));
}
