// A lost filter's relocalisation on a pit wall in the closed loop: the flight software drives the
// simulated rover through the first 35 iterations of the unobstructed goal trial of seed 9. Its
// own executable, so that CTest runs it beside the closed-loop group.
#include <cmath>

#include "tools/bench/trials.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav::bench;

TEST_GROUP(BenchRelocalisation){};

TEST(BenchRelocalisation, ALostFilterFixesItsPoseOnAWallTwoMapsInARowConfirm) {
  // GIVEN the unobstructed goal trial of seed 9 at Level 1: a registration the prediction misled
  // turned the filter's heading 0.3 rad from the truth (sure of itself: sigma 0.08 rad),
  // and from iteration 28 the south wall is in view as a line cluster that the filter places
  // 0.7-1.8 m from the wall, so that no line is sighted (tools/bench/README.md)
  TrialOptions options;
  options.seed = 9;
  options.iterations = 35;
  options.level_px = 1;
  TrialResult result;
  std::string error;
  CHECK_TEXT(run_trial(make_trial(Scenario::kUnobstructed, options), nullptr, &result, &error),
             error.c_str());
  LONGS_EQUAL(35, result.records.size());
  // THEN at iteration 33 the filter is lost: more than 0.2 m and 0.2 rad off (measured 0.27 m,
  // 0.30 rad); that map shows it lost on the wall, but one map alone does not fix it
  const TrialRecord& lost = result.records[33];
  const TrialRecord& fixed = result.records[34];
  CHECK(position_error_m(lost.filter, lost.truth) > 0.2);
  CHECK(std::fabs(rovernav::geometry::wrap_angle_rad(lost.filter.theta_rad -
                                                     lost.truth.theta_rad)) > 0.2);
  CHECK_FALSE(lost.relocalised);
  // AND the map of iteration 34 agrees with it on the same wall: one relocalisation, which
  // leaves the filter within 0.1 m and 0.05 rad of the truth (measured 0.054 m, 0.013 rad)
  CHECK(result.localisation.lost_wall_maps >= 2U);
  LONGS_EQUAL(1, result.localisation.relocalisations);
  CHECK(fixed.relocalised);
  CHECK(position_error_m(fixed.filter, fixed.truth) < 0.1);
  CHECK(std::fabs(rovernav::geometry::wrap_angle_rad(fixed.filter.theta_rad -
                                                     fixed.truth.theta_rad)) < 0.05);
}
