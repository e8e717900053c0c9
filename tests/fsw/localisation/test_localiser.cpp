// The localiser's lists of designated landmarks: validated, bounded, forgotten by the next
// mission.
// The project headers come first: CppUTest's leak-detector macros must not see the standard ones.
#include "fsw/localisation/localiser.hpp"

#include <cmath>

#include <CppUTest/TestHarness.h>

using namespace rovernav;

namespace {
estimation::Estimator g_estimator;
localisation::Localiser g_localiser;
}  // namespace

TEST_GROUP(Localiser){
    void setup() override{CHECK(g_estimator.configure(estimation::default_filter_config()));
CHECK(g_localiser.configure(localisation::default_landmark_config(), &g_estimator));
}
}
;

TEST(Localiser, RefusesABadConfigurationOrNoFilter) {
  localisation::LandmarkConfig bad = localisation::default_landmark_config();
  bad.sigma_m = -0.05;
  CHECK_FALSE(g_localiser.configure(bad, &g_estimator));
  bad = localisation::default_landmark_config();
  bad.min_sightings = 0;
  CHECK_FALSE(g_localiser.configure(bad, &g_estimator));
  CHECK_FALSE(g_localiser.configure(localisation::default_landmark_config(), nullptr));
}

TEST(Localiser, AnUnconfiguredLocaliserRefusesLandmarksWithoutStopping) {
  localisation::Localiser unconfigured;
  CHECK_FALSE(unconfigured.add_landmark(localisation::Landmark{1.0, 1.0, 0.2}));
  CHECK_FALSE(unconfigured.add_line_landmark(localisation::LineLandmark{0.0, 0.0, 1.0, 0.0, 0.0}));
  CHECK_FALSE(unconfigured.set_min_sightings(1));
}

TEST(Localiser, LandmarksAreValidatedBoundedAndForgottenByTheNextMission) {
  CHECK_FALSE(g_localiser.active());
  // THEN a rock without a positive, finite radius or position is refused
  CHECK_FALSE(g_localiser.add_landmark({2.0, 1.0, 0.0}));
  CHECK_FALSE(g_localiser.add_landmark({std::nan(""), 1.0, 0.3}));
  CHECK_FALSE(g_localiser.add_landmark({2.0, 1.0, HUGE_VAL}));
  // AND the list holds config::kMaxLandmarks rocks, no more
  for (std::size_t i = 0; i < config::kMaxLandmarks; ++i) {
    CHECK(g_localiser.add_landmark({0.1 * static_cast<double>(i), 1.0, 0.3}));
  }
  CHECK_FALSE(g_localiser.add_landmark({9.0, 1.0, 0.3}));
  CHECK(g_localiser.active());
  // AND the next mission starts with none
  CHECK(g_localiser.configure(localisation::default_landmark_config(), &g_estimator));
  CHECK_FALSE(g_localiser.active());
  CHECK(g_localiser.add_landmark({9.0, 1.0, 0.3}));
}

TEST(Localiser, RowsOfRocksAreValidatedAndBounded) {
  // THEN a row of no length, of negative radius, or not finite is refused
  CHECK_FALSE(g_localiser.add_line_landmark({4.5, 1.0, 4.5, 1.0, 0.2}));
  CHECK_FALSE(g_localiser.add_line_landmark({4.5, 1.0, 4.5, 3.0, -0.2}));
  CHECK_FALSE(g_localiser.add_line_landmark({4.5, 1.0, HUGE_VAL, 3.0, 0.2}));
  // AND the list holds config::kMaxLineLandmarks rows, no more
  for (std::size_t i = 0; i < config::kMaxLineLandmarks; ++i) {
    CHECK(g_localiser.add_line_landmark({1.0 + static_cast<double>(i), 1.0, 1.0, 3.0, 0.2}));
  }
  CHECK_FALSE(g_localiser.add_line_landmark({8.0, 1.0, 8.0, 3.0, 0.2}));
  // AND the next mission starts with none
  CHECK(g_localiser.configure(localisation::default_landmark_config(), &g_estimator));
  CHECK(g_localiser.add_line_landmark({8.0, 1.0, 8.0, 3.0, 0.2}));
}

TEST(Localiser, NoClustersFuseNothingAndLeaveTheFilterAsItWas) {
  CHECK(g_localiser.add_landmark({2.0, 1.0, 0.3}));
  CHECK(g_localiser.add_line_landmark({0.0, 0.0, 9.1, 0.0, 0.0}));
  const geometry::Pose2 before = g_estimator.state();
  const localisation::Fix fix = g_localiser.fuse(nullptr, 0, 0);
  LONGS_EQUAL(0, fix.fused);
  CHECK_FALSE(fix.relocalised);
  DOUBLES_EQUAL(before.x_m, g_estimator.state().x_m, 0.0);
  DOUBLES_EQUAL(before.theta_rad, g_estimator.state().theta_rad, 0.0);
  LONGS_EQUAL(0, g_localiser.stats().landmark_fixes + g_localiser.stats().line_fixes);
}
