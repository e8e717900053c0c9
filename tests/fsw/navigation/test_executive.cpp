// The project headers come first: CppUTest's leak-detector macros must not see the standard ones.
#include "fsw/events/events.hpp"
#include "fsw/navigation/executive.hpp"
#include "hal/loopback/loopback_wheels.hpp"
#include "hal/null/null_devices.hpp"

#include <cmath>

#include <CppUTest/TestHarness.h>

using namespace rovernav;

namespace {
// Large: static, as on the board.
navigation::Executive g_executive;
motion::StepExecutor g_motion;
hal::NullFrameGrabber g_grabber;
hal::LoopbackWheels g_wheels(1'000'000);

navigation::ExecutiveConfig mission(navigation::Mode mode) {
  camera::Cahvor left{};
  camera::Cahvor right{};
  camera::nominal_stereo_pair(&left, &right);
  return navigation::default_executive_config(&g_grabber, &g_motion, left, right, mode,
                                              geometry::Pose2{1.0, 2.0, 0.5});
}
}  // namespace

TEST_GROUP(Executive){void setup() override{events::log().clear();
CHECK(g_motion.configure(motion::default_motion_config(&g_wheels, &g_wheels)));
}
}
;

TEST(Executive, BuiltInTestPassesOnTheNominalPair) {
  camera::Cahvor left{};
  camera::Cahvor right{};
  camera::nominal_stereo_pair(&left, &right);
  CHECK(g_executive.self_check(left, right));
  CHECK(g_executive.finished());
}

TEST(Executive, AcceptsTheFlightDefaultsAndRefusesBadMissions) {
  CHECK(g_executive.configure(mission(navigation::Mode::kReactive)));
  navigation::ExecutiveConfig bad = mission(navigation::Mode::kReactive);
  bad.level_px = 3;
  CHECK_FALSE(g_executive.configure(bad));
  bad = mission(navigation::Mode::kReactive);
  bad.grabber = nullptr;
  CHECK_FALSE(g_executive.configure(bad));
  bad = mission(navigation::Mode::kReactive);
  bad.max_iterations = 0;
  CHECK_FALSE(g_executive.configure(bad));
}

TEST(Executive, VisionNoiseGrowsAsRegistrationPairsThinOut) {
  // GIVEN R measured at 500 pairs
  // THEN 500 pairs keep R, 250 pairs quadruple it, 1000 quarter it
  DOUBLES_EQUAL(1.0, navigation::vision_noise_scale(500, 500), 1e-15);
  DOUBLES_EQUAL(4.0, navigation::vision_noise_scale(500, 250), 1e-15);
  DOUBLES_EQUAL(0.25, navigation::vision_noise_scale(500, 1000), 1e-15);
  // AND the scale stays within its bounds however many pairs there are
  DOUBLES_EQUAL(config::kVisionNoiseScaleMin, navigation::vision_noise_scale(500, 5000), 1e-15);
  DOUBLES_EQUAL(config::kVisionNoiseScaleMax, navigation::vision_noise_scale(500, 30), 1e-15);
  // AND without a reference count (the flight default) R is used as configured
  DOUBLES_EQUAL(1.0, navigation::vision_noise_scale(0, 30), 1e-15);
  LONGS_EQUAL(0, navigation::default_executive_config(nullptr, nullptr, camera::Cahvor{},
                                                      camera::Cahvor{}, navigation::Mode::kIdle,
                                                      geometry::Pose2{0.0, 0.0, 0.0})
                     .vision_noise_reference_matches);
}

TEST(Executive, TheOperatorsWorkspaceReachesThePlannerUntilTheNextMission) {
  // GIVEN a go-to-goal mission
  CHECK(g_executive.configure(mission(navigation::Mode::kGoToGoal)));
  CHECK_FALSE(g_executive.planner().has_workspace());
  // WHEN the operator bounds it to a pit  THEN the planner holds the bound; a bad one is refused
  CHECK_FALSE(g_executive.set_workspace(planning::Workspace{5.0, 0.0, 1.0, 4.5}));
  CHECK(g_executive.set_workspace(planning::Workspace{0.4, 0.4, 8.7, 4.1}));
  CHECK(g_executive.planner().has_workspace());
  CHECK_FALSE(g_executive.planner().step_clear(1.0, 0.5, -1.5707963267948966));
  // AND the next mission starts unbounded
  CHECK(g_executive.configure(mission(navigation::Mode::kGoToGoal)));
  CHECK_FALSE(g_executive.planner().has_workspace());
}

TEST(Executive, LandmarksAreValidatedBoundedAndForgottenByTheNextMission) {
  // GIVEN a go-to-goal mission
  CHECK(g_executive.configure(mission(navigation::Mode::kGoToGoal)));
  // THEN a rock without a positive, finite radius or position is refused
  CHECK_FALSE(g_executive.add_landmark({2.0, 1.0, 0.0}));
  CHECK_FALSE(g_executive.add_landmark({std::nan(""), 1.0, 0.3}));
  CHECK_FALSE(g_executive.add_landmark({2.0, 1.0, HUGE_VAL}));
  // AND the list holds config::kMaxLandmarks rocks, no more
  for (std::size_t i = 0; i < config::kMaxLandmarks; ++i) {
    CHECK(g_executive.add_landmark({0.1 * static_cast<double>(i), 1.0, 0.3}));
  }
  CHECK_FALSE(g_executive.add_landmark({9.0, 1.0, 0.3}));
  // AND the next mission starts with none
  CHECK(g_executive.configure(mission(navigation::Mode::kGoToGoal)));
  CHECK(g_executive.add_landmark({9.0, 1.0, 0.3}));
  // AND a mission with a bad landmark configuration is refused
  navigation::ExecutiveConfig bad = mission(navigation::Mode::kGoToGoal);
  bad.landmarks.sigma_m = -0.05;
  CHECK_FALSE(g_executive.configure(bad));
  bad = mission(navigation::Mode::kGoToGoal);
  bad.landmarks.min_sightings = 0;
  CHECK_FALSE(g_executive.configure(bad));
}

TEST(Executive, RowsOfRocksAreValidatedAndBounded) {
  // GIVEN a go-to-goal mission
  CHECK(g_executive.configure(mission(navigation::Mode::kGoToGoal)));
  // THEN a row of no length, of negative radius, or not finite is refused
  CHECK_FALSE(g_executive.add_line_landmark({4.5, 1.0, 4.5, 1.0, 0.2}));
  CHECK_FALSE(g_executive.add_line_landmark({4.5, 1.0, 4.5, 3.0, -0.2}));
  CHECK_FALSE(g_executive.add_line_landmark({4.5, 1.0, HUGE_VAL, 3.0, 0.2}));
  // AND the list holds config::kMaxLineLandmarks rows, no more
  for (std::size_t i = 0; i < config::kMaxLineLandmarks; ++i) {
    CHECK(g_executive.add_line_landmark({1.0 + static_cast<double>(i), 1.0, 1.0, 3.0, 0.2}));
  }
  CHECK_FALSE(g_executive.add_line_landmark({8.0, 1.0, 8.0, 3.0, 0.2}));
  // AND the next mission starts with none
  CHECK(g_executive.configure(mission(navigation::Mode::kGoToGoal)));
  CHECK(g_executive.add_line_landmark({8.0, 1.0, 8.0, 3.0, 0.2}));
}
