// Guidance: the mission's mode picks the planner or the avoider; the operator's workspace and
// obstacles reach the planner until the next mission.
// The project headers come first: CppUTest's leak-detector macros must not see the standard ones.
#include "fsw/guidance/guidance.hpp"
#include "fsw/planning/range_map_adaptor.hpp"

#include <CppUTest/TestHarness.h>

using namespace rovernav;

namespace {
planning::Planner g_planner;
planning::ObstacleExtractor g_extractor;
reactive::ReactiveAvoider g_reactive;
guidance::Guidance g_guidance;

guidance::GuidanceConfig mission(guidance::Mode mode, double goal_x_m, double goal_y_m) {
  return guidance::default_guidance_config(mode, goal_x_m, goal_y_m);
}
}  // namespace

TEST_GROUP(Guidance){void setup() override{
    CHECK(g_guidance.connect(guidance::GuidancePorts{&g_planner, &g_extractor, &g_reactive}));
}
}
;

TEST(Guidance, ConnectRefusesAMissingInstance) {
  guidance::Guidance g;
  CHECK_FALSE(g.connect(guidance::GuidancePorts{&g_planner, nullptr, &g_reactive}));
  CHECK_FALSE(g.configure(mission(guidance::Mode::kReactive, 0.0, 0.0)));
}

TEST(Guidance, UnconfiguredGuidanceRefusesObstaclesAndWorkspacesWithoutStopping) {
  // A command can arrive before any mission: refused, never a fatal assertion.
  guidance::Guidance g;
  CHECK(g.connect(guidance::GuidancePorts{&g_planner, &g_extractor, &g_reactive}));
  CHECK_FALSE(g.add_obstacle(planning::make_cylinder(1.0, 0.0, 0.2), geometry::Pose2{0, 0, 0}));
  CHECK_FALSE(g.set_workspace(planning::Workspace{0.0, 0.0, 5.0, 5.0}));
  CHECK_FALSE(g.set_goal(1.0, 1.0));
  CHECK_FALSE(g.set_mode(guidance::Mode::kReactive));
}

TEST(Guidance, BuiltInTestPasses) {
  CHECK(g_guidance.self_check());
}

TEST(Guidance, TheOperatorsWorkspaceReachesThePlannerUntilTheNextMission) {
  // GIVEN a go-to-goal mission
  CHECK(g_guidance.configure(mission(guidance::Mode::kGoToGoal, 5.0, 2.0)));
  CHECK_FALSE(g_guidance.planner().has_workspace());
  // WHEN the operator bounds it to a pit  THEN the planner holds the bound; a bad one is refused
  CHECK_FALSE(g_guidance.set_workspace(planning::Workspace{5.0, 0.0, 1.0, 4.5}));
  CHECK(g_guidance.set_workspace(planning::Workspace{0.4, 0.4, 8.7, 4.1}));
  CHECK(g_guidance.planner().has_workspace());
  CHECK_FALSE(g_guidance.planner().step_clear(1.0, 0.5, -1.5707963267948966));
  // AND an obstacle is held
  CHECK(g_guidance.add_obstacle(
      planning::Obstacle{planning::ObstacleKind::kCylinder, 3.0, 2.0, 0.3, 0.3, 0.0},
      geometry::Pose2{1.0, 1.0, 0.0}));
  LONGS_EQUAL(1, g_guidance.planner().obstacles().size());
  // AND the next mission starts unbounded, without obstacles
  CHECK(g_guidance.configure(mission(guidance::Mode::kGoToGoal, 5.0, 2.0)));
  CHECK_FALSE(g_guidance.planner().has_workspace());
  LONGS_EQUAL(0, g_guidance.planner().obstacles().size());
}

TEST(Guidance, GoToGoalSteersToTheGoalAndDeclaresItReached) {
  CHECK(g_guidance.configure(mission(guidance::Mode::kGoToGoal, 3.0, 0.0)));
  // GIVEN the rover at the origin facing the goal  THEN it drives forward
  guidance::Decision d = g_guidance.decide(geometry::Pose2{0.0, 0.0, 0.0}, nullptr);
  CHECK(motion::StepKind::kForward == d.step);
  CHECK_FALSE(d.goal_reached);
  DOUBLES_EQUAL(3.0, d.goal_distance_m, 1e-9);
  // AND facing away it turns
  d = g_guidance.decide(geometry::Pose2{0.0, 0.0, 3.0}, nullptr);
  CHECK(motion::StepKind::kTurnLeft == d.step || motion::StepKind::kTurnRight == d.step);
  // AND on the goal it stops, reached
  d = g_guidance.decide(geometry::Pose2{3.0, 0.0, 0.0}, nullptr);
  CHECK(d.goal_reached);
  CHECK(motion::StepKind::kNone == d.step);
}

TEST(Guidance, TheReactiveRoamTurnsInPlaceWhenBlindAndDrivesWhenClear) {
  CHECK(g_guidance.configure(mission(guidance::Mode::kReactive, 0.0, 0.0)));
  CHECK_FALSE(g_guidance.maps_obstacles());
  CHECK(motion::StepKind::kTurnLeft ==
        g_guidance.decide(geometry::Pose2{0.0, 0.0, 0.0}, nullptr).step);
  rangemap::FlightRangeMap empty;
  empty.reset(true);
  CHECK(motion::StepKind::kForward ==
        g_guidance.decide(geometry::Pose2{0.0, 0.0, 0.0}, &empty).step);
}

TEST(Guidance, IdleDoesNothingAndModesHaveNames) {
  CHECK(g_guidance.configure(mission(guidance::Mode::kIdle, 0.0, 0.0)));
  CHECK(motion::StepKind::kNone == g_guidance.decide(geometry::Pose2{0.0, 0.0, 0.0}, nullptr).step);
  STRCMP_EQUAL("reactive", guidance::mode_name(guidance::Mode::kReactive));
}
