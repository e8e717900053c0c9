// The bench's short closed-loop regression: the flight software (host-sim topology) drives the
// simulated rover for a few iterations of a reactive roam (and of the goal trials, for their
// landmarks).
#include <cmath>

#include "tools/bench/trials.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav::bench;

namespace {

constexpr std::uint32_t kIterations = 8;
// The checks that do not measure accuracy run at Level 2, a quarter of the default Level 1's
// range-map work, so that the group stays around a minute in the debug build.
constexpr std::uint8_t kQuickLevelPx = 2;

TrialResult run_roam(std::uint64_t seed, bool slip,
                     std::uint8_t level_px = TrialOptions{}.level_px) {
  TrialOptions options;
  options.seed = seed;
  options.iterations = kIterations;
  options.slip = slip;
  options.level_px = level_px;
  TrialResult result;
  std::string error;
  CHECK_TEXT(run_trial(make_trial(Scenario::kReactive, options), nullptr, &result, &error),
             error.c_str());
  return result;
}

}  // namespace

TEST_GROUP(BenchClosedLoop){};

TEST(BenchClosedLoop, TheRoverMovesTheFilterBeatsDeadReckoningNothingCollides) {
  // GIVEN a reactive roam in soft sand with slip  WHEN the flight software runs 8 iterations at
  // the bench's default level
  const TrialResult result = run_roam(1, true);
  // THEN every iteration is recorded and the rover went somewhere
  LONGS_EQUAL(kIterations, result.records.size());
  CHECK(result.row.distance_m > 0.5);
  // AND vision was used, and the filtered track is closer to the truth than dead reckoning's
  CHECK(result.stats.vision_used >= kIterations / 2U);
  CHECK(result.row.filter_mean_m < result.row.dr_mean_m);
  CHECK(result.row.final_filter_m < result.row.final_dr_m);
  // AND no rock was touched
  LONGS_EQUAL(0, result.row.collisions);
}

TEST(BenchClosedLoop, TheRoamFixesItsPoseOnAWall) {
  // GIVEN the reactive roam of seed 22 at Level 1 with the pit's walls as line landmarks (the
  // default; it sights the south wall at iteration 3, after a registration at iteration 2 left
  // its heading 0.1 rad off), and the same roam without landmarks
  TrialOptions options;
  options.seed = 22;
  options.iterations = 4;
  options.level_px = 1;
  const TrialSetup setup = make_trial(Scenario::kReactive, options);
  CHECK(setup.walls.size() == 4U);
  CHECK(setup.rows.empty());
  options.landmark_sightings = 0;
  TrialResult with;
  TrialResult without;
  std::string error;
  CHECK_TEXT(run_trial(setup, nullptr, &with, &error), error.c_str());
  CHECK_TEXT(run_trial(make_trial(Scenario::kReactive, options), nullptr, &without, &error),
             error.c_str());
  // THEN a wall is fused, every fix a line's (the roam has no designated rocks), none without
  CHECK(with.localisation.line_fixes >= 1U);
  LONGS_EQUAL(0, with.localisation.landmark_fixes);
  LONGS_EQUAL(0, without.localisation.line_fixes);
  // AND at each fix the heading is nearer the truth than without it (measured 0.086 against
  // 0.091 rad) and the position no farther (5 mm: both are within 3 mm of the truth there)
  LONGS_EQUAL(without.records.size(), with.records.size());
  int fixes = 0;
  for (std::size_t i = 0; i < with.records.size(); ++i) {
    const TrialRecord& r = with.records[i];
    if (r.landmark_fixes > 0) {
      const TrialRecord& o = without.records[i];
      fixes += r.landmark_fixes;
      CHECK(std::fabs(rovernav::geometry::wrap_angle_rad(r.filter.theta_rad - r.truth.theta_rad)) <
            std::fabs(rovernav::geometry::wrap_angle_rad(o.filter.theta_rad - o.truth.theta_rad)));
      CHECK(position_error_m(r.filter, r.truth) < position_error_m(o.filter, o.truth) + 0.005);
    }
  }
  LONGS_EQUAL(with.localisation.line_fixes, fixes);
}

TEST(BenchClosedLoop, TheSameSeedGivesTheSameRun) {
  const TrialResult a = run_roam(2, true, kQuickLevelPx);
  const TrialResult b = run_roam(2, true, kQuickLevelPx);
  LONGS_EQUAL(a.records.size(), b.records.size());
  for (std::size_t i = 0; i < a.records.size(); ++i) {
    // Bit-identical: the simulator and the flight software are deterministic for a seed.
    CHECK(a.records[i].truth.x_m == b.records[i].truth.x_m);
    CHECK(a.records[i].filter.x_m == b.records[i].filter.x_m);
    CHECK(a.records[i].filter.theta_rad == b.records[i].filter.theta_rad);
    CHECK(a.records[i].vision == b.records[i].vision);
  }
}

TEST(BenchClosedLoop, WithoutSlipDeadReckoningFollowsTheTruth) {
  // GIVEN no slip  THEN dead reckoning from the encoders stays within quantisation of the truth
  const TrialResult result = run_roam(3, false, kQuickLevelPx);
  for (const TrialRecord& r : result.records) {
    CHECK(position_error_m(r.dead_reckoned, r.truth) < 0.01);
  }
}

TEST(BenchClosedLoop, AGoalTrialFixesItsPoseOnTheDesignatedRocks) {
  // GIVEN the unobstructed goal trial of seed 1, its designated rocks given as landmarks
  TrialOptions options;
  options.seed = 1;
  options.iterations = 8;  // seed 1 sights two rocks at the start and one at iteration 7
  options.level_px = kQuickLevelPx;
  options.landmark_sightings = 1;
  TrialResult with;
  std::string error;
  CHECK_TEXT(run_trial(make_trial(Scenario::kUnobstructed, options), nullptr, &with, &error),
             error.c_str());
  // THEN rocks are sighted and fused, and each fix leaves the filter near the truth
  int fixes = 0;
  for (const TrialRecord& r : with.records) {
    if (r.landmark_fixes > 0) {
      fixes += r.landmark_fixes;
      CHECK(position_error_m(r.filter, r.truth) < 0.05);
      CHECK(std::fabs(rovernav::geometry::wrap_angle_rad(r.filter.theta_rad - r.truth.theta_rad)) <
            0.03);
    }
  }
  CHECK(fixes >= 2);
  LONGS_EQUAL(fixes, with.localisation.landmark_fixes);
  // AND without landmarks (the paper's setup) there is no fix
  options.landmark_sightings = 0;
  TrialResult without;
  CHECK_TEXT(run_trial(make_trial(Scenario::kUnobstructed, options), nullptr, &without, &error),
             error.c_str());
  LONGS_EQUAL(0, without.localisation.landmark_fixes);
}
