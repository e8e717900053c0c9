// Guidance: the mission's mode picks the planner or the avoider; the operator's workspace and
// obstacles reach the planner until the next mission.
// The project headers come first: CppUTest's leak-detector macros must not see the standard ones.
#include "fsw/config/reactive_config.hpp"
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

namespace {

rangemap::FlightRangeMap g_map;

//! Flat ground ahead from 0.4 to 2 m, 1 m to each side, with a 15 cm rock of 10 cm radius at
//! (rock_x_m, rock_y_m) when rock_x_m > 0.
const rangemap::RangeMap& ground_map(double rock_x_m, double rock_y_m) {
  g_map.reset(true);
  const auto put = [](double x, double y, double z) {
    rangemap::RangePoint p{};
    p.x = fixed::MetresQ3_12::from(x);
    p.y = fixed::MetresQ3_12::from(y);
    p.z = fixed::MetresQ3_12::from(z);
    p.score_q15 = 29000;
    p.level_px = 4;
    (void)g_map.push(p);
  };
  for (double x = 0.4; x <= 2.0; x += 0.05) {
    for (double y = -1.0; y <= 1.0; y += 0.05) {
      put(x, y, 0.0);
    }
  }
  for (double dx = -0.1; rock_x_m > 0.0 && dx <= 0.1; dx += 0.02) {
    for (double dy = -0.1; dy <= 0.1; dy += 0.02) {
      put(rock_x_m + dx, rock_y_m + dy, 0.15);
    }
  }
  return g_map;
}

}  // namespace

TEST(Guidance, GoToGoalTurnsFromARockInItsPathWhateverThePoseSays) {
  // GIVEN a goal straight ahead, no obstacle known to the planner, and a rock the range map shows
  // in the next step's path (the pose is wrong, or the rock was never designated)
  CHECK(g_guidance.configure(mission(guidance::Mode::kGoToGoal, 4.0, 0.0)));
  const geometry::Pose2 pose{0.0, 0.0, 0.0};
  const double rock_x_m = config::kPathGuardReachM - 0.05;
  guidance::Decision d = g_guidance.decide(pose, &ground_map(rock_x_m, 0.05));
  // THEN the forward step the planner wanted becomes a turn, and it is counted and raised
  CHECK(motion::StepKind::kTurnLeft == d.step || motion::StepKind::kTurnRight == d.step);
  LONGS_EQUAL(1, g_guidance.path_blocks());
  const motion::StepKind turn = d.step;
  // AND it keeps turning the same way while the path is blocked, though the planner turns back
  d = g_guidance.decide(geometry::Pose2{0.0, 0.0, 0.2}, &ground_map(rock_x_m, 0.05));
  CHECK(turn == d.step);
  // AND once the path is clear it drives that way, over the avoider's commitment (the danger
  // distance), before the planner steers again: 0.4 rad off the goal, the planner turns back
  for (std::uint32_t k = 0; k < config::kReactiveCommitForwardSteps; ++k) {
    d = g_guidance.decide(geometry::Pose2{0.0, 0.0, 0.4}, &ground_map(0.0, 0.0));
    CHECK(motion::StepKind::kForward == d.step);
  }
  d = g_guidance.decide(geometry::Pose2{0.0, 0.0, 0.4}, &ground_map(0.0, 0.0));
  CHECK(motion::StepKind::kForward != d.step);
}

TEST(Guidance, GoToGoalDrivesPastARockBeyondItsNextStep) {
  // A rock farther than the next step's reach is the planner's business, not the guard's.
  CHECK(g_guidance.configure(mission(guidance::Mode::kGoToGoal, 4.0, 0.0)));
  const guidance::Decision d = g_guidance.decide(geometry::Pose2{0.0, 0.0, 0.0},
                                                 &ground_map(config::kPathGuardReachM + 0.25, 0.0));
  CHECK(motion::StepKind::kForward == d.step);
  LONGS_EQUAL(0, g_guidance.path_blocks());
}

TEST(Guidance, GoToGoalStopsAndSaysSoWhenTheGuardBlocksAndTheGoalComesNoNearer) {
  // GIVEN a goal ahead and a rock the range map keeps showing in the path, the rover going nowhere
  CHECK(g_guidance.configure(mission(guidance::Mode::kGoToGoal, 4.0, 0.0)));
  const rangemap::RangeMap& blocked = ground_map(config::kPathGuardReachM - 0.05, 0.0);
  const geometry::Pose2 pose{0.0, 0.0, 0.0};
  // WHEN it decides, the first decision's block and then kNoWayDecisions more
  for (std::uint32_t k = 0; k < config::kNoWayDecisions; ++k) {
    CHECK(motion::StepKind::kNone != g_guidance.decide(pose, &blocked).step);
  }
  events::log().clear();
  const guidance::Decision d = g_guidance.decide(pose, &blocked);
  // THEN it stops short of the goal, and says so with the guard's blocks and the goal distance
  CHECK(motion::StepKind::kNone == d.step);
  CHECK_FALSE(d.goal_reached);
  LONGS_EQUAL(1, static_cast<long>(events::log().count_of(guidance::kEventNoWayThrough)));
  const platform::Event last = events::log().at(events::log().size() - 1U);
  LONGS_EQUAL(guidance::kEventNoWayThrough, last.id);
  LONGS_EQUAL(config::kNoWayDecisions, static_cast<std::uint32_t>(last.arg0));
  LONGS_EQUAL(4000, last.arg1);
}

TEST(Guidance, GoToGoalKeepsGoingWhileTheGoalComesNearer) {
  // GIVEN the same rock in the path, but each decision a forward step nearer the goal (the guard
  // turns the rover, and its way round gains ground)  THEN it never gives up
  CHECK(g_guidance.configure(mission(guidance::Mode::kGoToGoal, 40.0, 0.0)));
  const rangemap::RangeMap& blocked = ground_map(config::kPathGuardReachM - 0.05, 0.0);
  for (std::uint32_t k = 0; k < 2U * config::kNoWayDecisions; ++k) {
    const geometry::Pose2 pose{0.21 * static_cast<double>(k), 0.0, 0.0};
    CHECK(motion::StepKind::kNone != g_guidance.decide(pose, &blocked).step);
  }
}

TEST(Guidance, GoToGoalStopsAndSaysSoWhenThePosesUncertaintyClosesTheGap) {
  // GIVEN the pit, a goal beyond a row of designated rocks whose one gap is 0.6 m wide
  CHECK(g_guidance.configure(mission(guidance::Mode::kGoToGoal, 7.0, 2.0)));
  CHECK(g_guidance.set_workspace(planning::Workspace{0.3905, 0.3905, 8.7095, 4.1095}));
  const geometry::Pose2 pose{1.0, 2.0, 0.0};
  for (const double y_m : {0.5, 1.4, 2.3, 3.9}) {
    CHECK(g_guidance.add_obstacle(planning::make_cylinder(4.0, y_m, 0.5), pose));
  }
  // WHEN the position is uncertain by sigma 0.03 m THEN it goes on
  events::log().clear();
  CHECK(motion::StepKind::kNone !=
        g_guidance.decide(pose, nullptr, planning::PoseUncertainty{0.0009, 0.0, 0.0009, 0.0}).step);
  LONGS_EQUAL(0, static_cast<long>(events::log().count_of(guidance::kEventPoseTooUncertain)));
  // WHEN it is uncertain by sigma 0.10 m: the rocks, 0.30 m nearer at 3 sigma, close the gap
  const guidance::Decision d =
      g_guidance.decide(pose, nullptr, planning::PoseUncertainty{0.01, 0.0, 0.01, 0.0});
  // THEN it stops short of the goal, and says so with the growth and the goal distance
  CHECK(motion::StepKind::kNone == d.step);
  CHECK_FALSE(d.goal_reached);
  LONGS_EQUAL(1, static_cast<long>(g_guidance.uncertainty_stops()));
  LONGS_EQUAL(1, static_cast<long>(events::log().count_of(guidance::kEventPoseTooUncertain)));
  const platform::Event last = events::log().at(events::log().size() - 1U);
  LONGS_EQUAL(guidance::kEventPoseTooUncertain, last.id);
  LONGS_EQUAL(300, last.arg0);
  LONGS_EQUAL(6000, last.arg1);
  // AND on the goal, as uncertain, it declares the goal reached instead
  const guidance::Decision at_goal = g_guidance.decide(
      geometry::Pose2{7.0, 2.0, 0.0}, nullptr, planning::PoseUncertainty{0.01, 0.0, 0.01, 0.0});
  CHECK(at_goal.goal_reached);
  LONGS_EQUAL(1, static_cast<long>(g_guidance.uncertainty_stops()));
  // AND the reactive roam never stops for it
  CHECK(g_guidance.set_mode(guidance::Mode::kReactive));
  CHECK(motion::StepKind::kNone !=
        g_guidance.decide(pose, nullptr, planning::PoseUncertainty{0.01, 0.0, 0.01, 0.0}).step);
  LONGS_EQUAL(1, static_cast<long>(g_guidance.uncertainty_stops()));
}
