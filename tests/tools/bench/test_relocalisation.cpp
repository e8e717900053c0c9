// A lost filter's relocalisation on a pit wall in the closed loop: the flight software drives the
// simulated rover through the first iterations of a goal trial whose filter is started lost on
// purpose, in view of the pit's south wall. Its own executable, so that CTest runs it beside the
// closed-loop group.
#include <cmath>

#include "tools/bench/trials.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::bench;

namespace {

constexpr std::uint64_t kSeed = 1;
constexpr std::uint32_t kIterations = 6;

// The unobstructed goal trial made into a view of the south wall (Y = 0) alone, at Level 2 (the
// wall is one long cluster at any level): no random rocks; the rover 1.8 m from the wall, facing
// it, where the wall in view is a cluster metres long whose centroid lies within the 2.5 m a lost
// wall is looked for (kLandmarkMaxRangeM); the goal along the wall, so that the first steps are
// turns in place toward it, which keep the wall in view and add no error along it (a wall fixes
// the pose across it and the heading, never along it). The filter starts at the true start plus
// `filter_error`, sure of it: the bench's P0 is zero.
TrialSetup wall_in_view(const geometry::Pose2& filter_error) {
  TrialOptions options;
  options.seed = kSeed;
  options.iterations = kIterations;
  options.level_px = 2;
  TrialSetup setup = make_trial(Scenario::kUnobstructed, options);
  setup.sim.world.random_rock_count = 0;
  setup.start = geometry::Pose2{3.0, 1.8, -0.5 * geometry::kPi};
  setup.sim.rover.start = setup.start;
  setup.goal_x_m = 7.0;
  setup.goal_y_m = 1.8;
  setup.filter_start_error = filter_error;
  return setup;
}

TrialResult run_in_view(const TrialSetup& setup) {
  TrialResult result;
  std::string error;
  CHECK_TEXT(run_trial(setup, nullptr, &result, &error), error.c_str());
  LONGS_EQUAL(kIterations, result.records.size());
  return result;
}

double heading_error_rad(const TrialRecord& r) {
  return std::fabs(geometry::wrap_angle_rad(r.filter.theta_rad - r.truth.theta_rad));
}

}  // namespace

TEST_GROUP(BenchRelocalisation){};

TEST(BenchRelocalisation, ALostFilterFixesItsPoseOnAWallTwoMapsInARowConfirm) {
  // GIVEN the wall in view, the filter started 0.3 m farther from the wall than the rover is
  // and 0.3 rad off. With its heading off it places the wall's face nearer still (by
  // 1.8 m x (1 - cos 0.3) = 0.08 m), about 0.38 m from where it expects it: beyond its gate, which
  // for a filter this sure is sqrt(kLineGateChi2) x the point's sigma, 0.07 m at 1.8 m: 0.23 m.
  // So it is lost: the wall it plainly sees is no sighting.
  // WHEN the flight software runs 6 iterations
  const TrialResult lost = run_in_view(wall_in_view(geometry::Pose2{0.0, 0.3, 0.3}));
  // THEN it relocalises once, and not on the first map that shows it lost: two maps in a row must
  // agree. The wall is in view from the start, so the first three maps suffice.
  LONGS_EQUAL(1, lost.localisation.relocalisations);
  CHECK(lost.localisation.lost_wall_maps >= 2U);
  std::size_t fix = 0;
  while (fix < lost.records.size() && !lost.records[fix].relocalised) {
    ++fix;
  }
  CHECK(fix >= 1U);
  CHECK(fix <= 2U);
  // AND until then it stays lost: turns in place take nothing out
  const TrialRecord& before = lost.records[fix - 1U];
  CHECK(position_error_m(before.filter, before.truth) > 0.2);
  CHECK(heading_error_rad(before) > 0.2);
  // AND the fix leaves the filter within 0.05 rad of the true heading, the wall direction's sigma
  // as a heading sighting (kWallHeadingSigmaRad), and within 0.1 m of the true position: the
  // wall's point (0.07 m) takes out the error across it, and there was none along it
  const TrialRecord& fixed = lost.records[fix];
  CHECK(position_error_m(fixed.filter, fixed.truth) < 0.1);
  CHECK(heading_error_rad(fixed) < 0.05);
  // AND a filter started at the true pose, in the same view and the same 6 iterations, is never
  // taken for lost
  const TrialResult sure = run_in_view(wall_in_view(geometry::Pose2{0.0, 0.0, 0.0}));
  LONGS_EQUAL(0, sure.localisation.lost_wall_maps);
  LONGS_EQUAL(0, sure.localisation.relocalisations);
}
