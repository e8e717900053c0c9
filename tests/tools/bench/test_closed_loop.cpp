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
// The checks that do not measure the map's accuracy run at Level 2, a quarter of the default
// Level 1's range-map work, so that the group stays short in the debug build.
constexpr std::uint8_t kQuickLevelPx = 2;
// The landmark checks are built so that any seed shows what they test; these are the ones run.
constexpr std::uint64_t kWallSeed = 1;
constexpr std::uint32_t kWallIterations = 3;
constexpr std::uint64_t kRockSeed = 1;
constexpr std::uint32_t kRockIterations = 3;

double heading_error_rad(const TrialRecord& r) {
  return std::fabs(rovernav::geometry::wrap_angle_rad(r.filter.theta_rad - r.truth.theta_rad));
}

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
  // GIVEN a reactive roam at Level 2 in view of the south wall (Y = 0) alone, with the pit's
  // walls as line landmarks (the default), and the same roam without landmarks: no random rocks;
  // the rover 1.6 m from the wall, facing it 0.67 rad off its normal. A wall's point fixes the
  // heading only through its lever arm: seen aslant, the point lies to one side of the heading
  // (from here about 0.5 m across the wall per radian of heading); seen face-on it fixes the
  // position across the wall alone. The filter starts 0.15 rad off the true heading and knows it
  // (P0 0.15 rad, 0.03 m per axis).
  // WHEN the flight software runs 3 iterations of each: the reactive avoider steers by the range
  // map, so both roams take one path
  TrialOptions options;
  options.seed = kWallSeed;
  options.iterations = kWallIterations;
  options.level_px = kQuickLevelPx;
  TrialSetup setup = make_trial(Scenario::kReactive, options);
  CHECK(setup.walls.size() == 4U);
  CHECK(setup.rows.empty());
  setup.sim.world.random_rock_count = 0;
  setup.start = rovernav::geometry::Pose2{3.0, 1.6, -0.9};
  setup.sim.rover.start = setup.start;
  setup.filter_start_error = rovernav::geometry::Pose2{0.0, 0.0, 0.15};
  setup.filter.p0_diag = rovernav::estimation::Vector3(9e-4, 9e-4, 0.0225);
  TrialSetup no_landmarks = setup;
  no_landmarks.landmark_sightings = 0;
  TrialResult with;
  TrialResult without;
  std::string error;
  CHECK_TEXT(run_trial(setup, nullptr, &with, &error), error.c_str());
  CHECK_TEXT(run_trial(no_landmarks, nullptr, &without, &error), error.c_str());
  // THEN a wall is fused, every fix a line's (the roam has no designated rocks), none without
  CHECK(with.localisation.line_fixes >= 1U);
  LONGS_EQUAL(0, with.localisation.landmark_fixes);
  LONGS_EQUAL(0, without.localisation.line_fixes);
  // AND each fix takes out more than a quarter of the heading error the roam without it has: the
  // filter's 0.15 rad sigma moves the point it predicts 0.075 m across the wall, above the
  // point's own sigma (0.06 m at 1.7 m), so the update takes out about half; a quarter leaves
  // room for the point's own error. The position moves by less than its own sigma (0.03 m).
  LONGS_EQUAL(without.records.size(), with.records.size());
  int fixes = 0;
  for (std::size_t i = 0; i < with.records.size(); ++i) {
    const TrialRecord& r = with.records[i];
    if (r.landmark_fixes > 0) {
      const TrialRecord& o = without.records[i];
      fixes += r.landmark_fixes;
      CHECK(heading_error_rad(r) < 0.75 * heading_error_rad(o));
      CHECK(position_error_m(r.filter, r.truth) < position_error_m(o.filter, o.truth) + 0.03);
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
  // GIVEN the unobstructed goal trial at Level 2 with two designated rocks alone in view of the
  // start (no random rocks, and not the walls as line landmarks, so that every fix is a rock's):
  // 0.25 m rocks 1.3 and 1.6 m ahead, 0.8 m either side, within the 1.5 m or so where a rock's
  // sighting is good to 5 cm (kLandmarkSigmaM). The filter starts 0.14 m off the true position
  // and knows it (P0 0.1 m per axis, 0.01 rad); and the same trial without landmarks.
  // WHEN the flight software runs 3 iterations of each
  TrialOptions options;
  options.seed = kRockSeed;
  options.iterations = kRockIterations;
  options.level_px = kQuickLevelPx;
  options.landmark_sightings = 1;
  TrialSetup setup = make_trial(Scenario::kUnobstructed, options);
  setup.walls.clear();
  setup.sim.world.random_rock_count = 0;
  for (const rovernav::geometry::Pose2& at :
       {rovernav::geometry::Pose2{1.3, 0.8, 0.0}, rovernav::geometry::Pose2{1.6, -0.8, 0.0}}) {
    const rovernav::geometry::Pose2 rock = rovernav::geometry::compose_pose(setup.start, at);
    setup.sim.world.placed_rocks.push_back(rovernav::sim::Rock{rock.x_m, rock.y_m, 0.25, 0.2});
  }
  setup.filter_start_error = rovernav::geometry::Pose2{0.1, -0.1, 0.0};
  setup.filter.p0_diag = rovernav::estimation::Vector3(0.01, 0.01, 1e-4);
  TrialSetup no_landmarks = setup;
  no_landmarks.landmark_sightings = 0;
  TrialResult with;
  TrialResult without;
  std::string error;
  CHECK_TEXT(run_trial(setup, nullptr, &with, &error), error.c_str());
  CHECK_TEXT(run_trial(no_landmarks, nullptr, &without, &error), error.c_str());
  // THEN both rocks are sighted and fused, and each fix leaves the filter within 0.07 m of the
  // true position, twice the sigma per axis that two sightings of 5-6 cm leave of the filter's
  // 0.1 m, where the same iteration without landmarks (the paper's setup: no fix) is still more
  // than 0.1 m off; and within 0.03 rad of the true heading, three times the sigma it started with
  LONGS_EQUAL(without.records.size(), with.records.size());
  int fixes = 0;
  for (std::size_t i = 0; i < with.records.size(); ++i) {
    const TrialRecord& r = with.records[i];
    if (r.landmark_fixes > 0) {
      fixes += r.landmark_fixes;
      CHECK(position_error_m(r.filter, r.truth) < 0.07);
      CHECK(heading_error_rad(r) < 0.03);
      const TrialRecord& o = without.records[i];
      CHECK(position_error_m(o.filter, o.truth) > 0.1);
    }
  }
  CHECK(fixes >= 2);
  LONGS_EQUAL(fixes, with.localisation.landmark_fixes);
  LONGS_EQUAL(0, without.localisation.landmark_fixes);
}
