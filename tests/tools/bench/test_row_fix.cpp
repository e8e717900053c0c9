// The obstructed trial's row of rocks as a line landmark in the closed loop: the flight software
// drives the simulated rover through the first iterations of the obstructed goal trial started
// in front of the row, with and without the row designated. Its own executable, so that CTest
// runs it beside the closed-loop group.
#include <cmath>

#include "tools/bench/trials.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::bench;

namespace {

constexpr std::uint64_t kSeed = 1;
constexpr std::uint32_t kIterations = 6;
constexpr double kRowXM = 4.5;  // the row's line across the pit (make_trial)

// The filter's error across the row (the row runs along Y).
double error_across_row_m(const TrialRecord& r) {
  return std::fabs(r.filter.x_m - r.truth.x_m);
}

}  // namespace

TEST_GROUP(BenchRowFix){};

TEST(BenchRowFix, TheObstructedTrialFixesItsPoseOnTheRow) {
  // GIVEN the obstructed goal trial at Level 2 with the row alone: no random rocks, and not the
  // walls as line landmarks, so that every line fix is the row's (BenchWallSighting tests walls).
  // A row's cluster is a sighting only when it is no longer than the row (associate_lines: a
  // semi-axis of at most half the row's length plus a rock radius and a margin, 1.2 m), and the
  // cluster's semi-axis is that of its bounding ellipse, which keeps the cluster's aspect: a
  // point off its axis by v makes the semi-axis at least v times the aspect. On a cluster as long
  // and thin as the whole row, the far side of a rock's top, which the map sees beside the near
  // faces, pushes it beyond 1.2 m, so that the whole row in view is seldom a sighting; a part of
  // the row is less thin and fits. So the rover starts 1.0 m before the row's middle, turned
  // 0.7 rad from facing it, where the view's edge cuts the row, and its first steps are turns in
  // place toward a way round the row, each of which cuts it elsewhere. The filter starts 0.15 m
  // off across the row and knows it (P0 0.1 m per axis, 0.01 rad): a filter that starts at the
  // true pose has no error across the row for the row to take out.
  // WHEN the flight software runs 6 iterations with the row designated, and without it
  TrialOptions options;
  options.seed = kSeed;
  options.iterations = kIterations;
  options.level_px = 2;
  options.landmark_sightings = 1;
  TrialSetup setup = make_trial(Scenario::kObstructed, options);
  CHECK(setup.walls.size() == 4U);
  LONGS_EQUAL(1, setup.rows.size());
  setup.walls.clear();
  setup.sim.world.random_rock_count = 0;
  setup.start = geometry::Pose2{kRowXM - 1.0, 2.25, 0.7};
  setup.sim.rover.start = setup.start;
  setup.filter_start_error = geometry::Pose2{0.15, 0.0, 0.0};
  setup.filter.p0_diag = estimation::Vector3(0.01, 0.01, 1e-4);
  TrialSetup no_rows = setup;
  no_rows.rows.clear();
  TrialResult with;
  TrialResult without;
  std::string error;
  CHECK_TEXT(run_trial(setup, nullptr, &with, &error), error.c_str());
  CHECK_TEXT(run_trial(no_rows, nullptr, &without, &error), error.c_str());
  LONGS_EQUAL(kIterations, with.records.size());
  LONGS_EQUAL(kIterations, without.records.size());
  // THEN the row is fused, and without it nothing fixes the pose (the row's rocks are designated
  // rocks too, but a cluster of several fits none)
  CHECK(with.localisation.line_fixes >= 1U);
  LONGS_EQUAL(0, without.localisation.line_fixes);
  LONGS_EQUAL(0, without.localisation.landmark_fixes);
  std::size_t fix = 0;
  while (fix < with.records.size() && with.records[fix].landmark_fixes == 0) {
    ++fix;
  }
  CHECK(fix < with.records.size());
  // AND the first fix takes out more than half of the error across the row that the same
  // iteration without the row still has. The filter's sigma across the row (0.1 m) is twice the
  // sighting's within 1.5 m (kLandmarkSigmaM, 0.05 m), so the update takes out four fifths of the
  // error it knows of; half leaves room for the sighting's own error. Without the row the error
  // stays: registration measures motion only, and turns in place add none across the row.
  const TrialRecord& after = with.records[fix];
  const TrialRecord& unfixed = without.records[fix];
  CHECK(error_across_row_m(unfixed) > 0.1);
  CHECK(error_across_row_m(after) < 0.5 * error_across_row_m(unfixed));
}
