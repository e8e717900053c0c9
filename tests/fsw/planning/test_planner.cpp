// The planner: streamline steering, goal radius, stagnation nudge, and the guard.
#include <cmath>
#include <random>

#include "fsw/events/events.hpp"
#include "fsw/geometry/pose2.hpp"
#include "fsw/motion/step.hpp"
#include "fsw/planning/obstacle_geometry.hpp"
#include "fsw/planning/planner.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::planning;

namespace {

constexpr double kDeg = geometry::kPi / 180.0;

geometry::Pose2 ideal_step(const geometry::Pose2& p, motion::StepKind k) {
  geometry::Pose2 n = p;
  if (k == motion::StepKind::kTurnLeft) {
    n.theta_rad = geometry::wrap_angle_rad(p.theta_rad + config::kTurnStepRad);
  } else if (k == motion::StepKind::kTurnRight) {
    n.theta_rad = geometry::wrap_angle_rad(p.theta_rad - config::kTurnStepRad);
  } else if (k == motion::StepKind::kForward) {
    n.x_m += config::kForwardStepM * std::cos(p.theta_rad);
    n.y_m += config::kForwardStepM * std::sin(p.theta_rad);
  }
  return n;
}

}  // namespace

TEST_GROUP(Planner) {
  Planner planner;
  void setup() override {
    events::log().clear();
    CHECK(planner.configure(default_planner_config()));
  }
};

TEST(Planner, WithoutAGoalThereIsNothingToPlan) {
  CHECK(planner.plan({0.0, 0.0, 0.0}).status == PlanStatus::kNoGoal);
}

TEST(Planner, FreeFieldSteersStraightAtTheGoal) {
  // GIVEN no obstacles and a goal up and to the right
  CHECK(planner.set_goal(3.0, 4.0));
  // WHEN it plans from the origin  THEN the streamline is the goal direction (eq. 23)
  const PlanResult r = planner.plan({0.0, 0.0, 1.0});
  CHECK(r.status == PlanStatus::kSteer);
  DOUBLES_EQUAL(std::atan2(4.0, 3.0), r.streamline_rad, 1e-12);
  DOUBLES_EQUAL(r.streamline_rad, r.heading_rad, 1e-12);
  DOUBLES_EQUAL(5.0, r.goal_distance_m, 1e-12);
  DOUBLES_EQUAL(1.0, r.speed_ratio, 1e-12);
  CHECK_FALSE(r.guarded);
  CHECK_FALSE(r.nudged);
}

TEST(Planner, TheGoalIsReachedWithinItsRadius) {
  CHECK(planner.set_goal(1.0, 1.0));
  CHECK(planner.plan({1.0 + 0.19, 1.0, 0.0}).status == PlanStatus::kGoalReached);
  CHECK(planner.plan({1.0 + 0.21, 1.0, 0.0}).status == PlanStatus::kSteer);
}

TEST(Planner, TheStreamlineBendsAroundAnObstacle) {
  // GIVEN a cylinder between the rover and the goal, the rover a little above the axis
  CHECK(planner.set_goal(6.0, 0.0));
  CHECK(planner.obstacles().add_commanded(make_cylinder(3.0, 0.0, 0.5), {0, 0, 0}) ==
        MapStatus::kAdded);
  const PlanResult r = planner.plan({2.2, 0.3, 0.0});
  // THEN the flow turns up and around it (v > 0), unguarded: the paper's planner
  CHECK(r.streamline_rad > 10.0 * kDeg);
  CHECK_FALSE(r.guarded);
  // AND it is the direction of the flow with the free stream toward the goal (eq. 23-24)
  const Velocity v = planner.velocity_at(2.2, 0.3, std::atan2(-0.3, 6.0 - 2.2));
  DOUBLES_EQUAL(std::atan2(v.v, v.u), r.streamline_rad, 1e-12);
}

TEST(Planner, AStagnationPointIsNudgedToTheLeft) {
  // GIVEN no margins, a cylinder and the rover exactly at its front stagnation point
  PlannerConfig c = default_planner_config();
  c.flow_margin_m = 0.0;
  c.clearance_m = 0.0;
  CHECK(planner.configure(c));
  CHECK(planner.set_goal(5.0, 0.0));
  CHECK(planner.obstacles().add_commanded(make_cylinder(0.0, 0.0, 0.5), {-2, 0, 0}) ==
        MapStatus::kAdded);
  const PlanResult r = planner.plan({-0.5 - 1e-6, 0.0, 0.0});
  // THEN the flow there has (almost) no speed, and the nudged streamline leads left (+y)
  CHECK(r.speed_ratio < 1e-3);
  CHECK(r.nudged);
  CHECK(r.streamline_rad > 0.0 && r.streamline_rad < geometry::kPi);
  // AND the same input gives the same answer (deterministic)
  const PlanResult again = planner.plan({-0.5 - 1e-6, 0.0, 0.0});
  DOUBLES_EQUAL(r.heading_rad, again.heading_rad, 0.0);
}

TEST(Planner, HeadOnTheGuardSlidesLeftAndTheStepIsSafe) {
  // GIVEN the rover on the axis just in front of a cylinder, facing it
  CHECK(planner.set_goal(5.0, 0.0));
  const Obstacle c = make_cylinder(0.0, 0.0, 0.5);
  CHECK(planner.obstacles().add_commanded(c, {-2, 0, 0}) == MapStatus::kAdded);
  const geometry::Pose2 pose{-0.62, 0.0, 0.0};
  const PlanResult r = planner.plan(pose);
  // THEN a step along the streamline would enter the grown obstacle: the guard takes over, to
  // the left on a tie, and a forward step along its heading is safe
  CHECK(r.guarded);
  CHECK(r.heading_rad > 30.0 * kDeg);
  CHECK(planner.step_clear(pose.x_m, pose.y_m, r.heading_rad));
  CHECK_FALSE(r.forward_clear);  // facing the cylinder, a forward step is refused
  CHECK(motion::choose_step(pose.theta_rad, r.heading_rad, r.forward_clear) ==
        motion::StepKind::kTurnLeft);
  LONGS_EQUAL(1, planner.stats().guard_engagements);
}

TEST(Planner, FlowLeadingAwayFromTheGoalEngagesTheGuard) {
  // GIVEN two cylinders in tandem 0.5 m apart, the rover in the gap between them: superposition
  // double-counts their blockage there and the flow points back, away from the goal
  CHECK(planner.set_goal(6.0, 0.0));
  CHECK(planner.obstacles().add_commanded(make_cylinder(0.0, 0.0, 0.8), {-2, 0, 0}) ==
        MapStatus::kAdded);
  CHECK(planner.obstacles().add_commanded(make_cylinder(2.1, 0.0, 0.8), {-2, 0, 0}) ==
        MapStatus::kAdded);
  const Velocity raw = planner.velocity_at(1.05, 0.05, 0.0);
  CHECK(raw.u < 0.0);  // the approximation's failure the guard looks for
  // WHEN the planner keeps the cylinder behind the rover in the flow
  PlannerConfig c = default_planner_config();
  c.drop_obstacles_behind = false;
  CHECK(planner.configure(c));
  CHECK(planner.set_goal(6.0, 0.0));
  const PlanResult r = planner.plan({1.05, 0.05, 0.0});
  // THEN the planner does not follow it
  CHECK(r.guarded);
  CHECK(std::cos(r.heading_rad) > std::cos(r.streamline_rad));
  // AND with the cylinder behind the rover left out (the default) the flow no longer points back
  CHECK(planner.configure(default_planner_config()));
  CHECK(planner.set_goal(6.0, 0.0));
  const PlanResult dropped = planner.plan({1.05, 0.05, 0.0});
  CHECK(std::cos(dropped.streamline_rad) > 0.0);
}

TEST(Planner, AnObstacleWhollyBehindTheRoverLeavesTheFlow) {
  // GIVEN a goal straight ahead and a cylinder (grown by the margin: 0.55 m) whose farthest point
  // ahead is 0.05 m behind the rover, off the line to the goal
  CHECK(planner.set_goal(5.0, 0.0));
  CHECK(planner.obstacles().add_commanded(make_cylinder(-0.6, 0.3, 0.5), {-3, 0, 0}) ==
        MapStatus::kAdded);
  // THEN the flow is the free stream: the streamline is the goal direction
  DOUBLES_EQUAL(0.0, planner.plan({0.0, 0.0, 0.0}).streamline_rad, 1e-12);
  // AND with the rover 0.1 m farther back (the cylinder reaches 0.05 m ahead of it) it is not
  CHECK(std::fabs(planner.plan({-0.1, 0.0, 0.0}).streamline_rad) > 1e-3);
  // AND with the rule off, the cylinder behind bends the flow too
  PlannerConfig c = default_planner_config();
  c.drop_obstacles_behind = false;
  CHECK(planner.configure(c));
  CHECK(planner.set_goal(5.0, 0.0));
  CHECK(std::fabs(planner.plan({0.0, 0.0, 0.0}).streamline_rad) > 1e-3);
}

TEST(Planner, TheGuardHoldsItsSideUntilTheGoalIsClearlyNearer) {
  // GIVEN the head-on case: the guard engages on the left at 5.62 m from the goal
  CHECK(planner.set_goal(5.0, 0.0));
  CHECK(planner.obstacles().add_commanded(make_cylinder(0.0, 0.0, 0.5), {-2, 0, 0}) ==
        MapStatus::kAdded);
  CHECK(planner.plan({-0.62, 0.0, 0.0}).guarded);
  // WHEN the rover is beside the cylinder, not yet nearer to the goal than 5.62 - 0.30 m
  const PlanResult beside = planner.plan({-0.45, 0.7, 0.0});
  // THEN it is still guarded; once 0.3 m nearer it follows the flow again
  CHECK(beside.guarded);
  const PlanResult past = planner.plan({0.6, 0.7, 0.0});
  CHECK_FALSE(past.guarded);
  LONGS_EQUAL(1, planner.stats().guard_engagements);
}

TEST(Planner, NoForwardStepEverEntersAnObstacle) {
  // GIVEN a crowded field and 2000 random poses around it (seeded)
  CHECK(planner.set_goal(4.0, 0.0));
  const Obstacle obstacles[] = {
      make_cylinder(1.0, 0.3, 0.4), make_ellipse(2.2, -0.4, 0.7, 0.3, 0.5),
      make_ellipse(2.6, 1.1, 0.5, 0.2, -1.0), make_cylinder(0.2, -1.0, 0.3)};
  for (const Obstacle& o : obstacles) {
    CHECK(planner.obstacles().add_commanded(o, {-1, 0, 0}) == MapStatus::kAdded);
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-1.0, 4.0), y(-2.0, 2.0),
      th(-geometry::kPi, geometry::kPi), off(-4.9 * kDeg, 4.9 * kDeg);
  int forwards = 0;
  for (int i = 0; i < 2000; ++i) {
    const geometry::Pose2 pose{x(rng), y(rng), th(rng)};
    bool outside = true;
    for (const Obstacle& o : obstacles) {
      outside = outside && !contains(inflated(o, config::kFlowMarginM + config::kStepClearanceM),
                                     pose.x_m, pose.y_m);
    }
    if (!outside) {
      continue;
    }
    // The rover turned until it faced the planner's heading to within the tolerance
    const PlanResult first = planner.plan(pose);
    const geometry::Pose2 aligned{pose.x_m, pose.y_m, first.heading_rad + off(rng)};
    const PlanResult r = planner.plan(aligned);
    const motion::StepKind k =
        motion::choose_step(aligned.theta_rad, r.heading_rad, r.forward_clear);
    if (k != motion::StepKind::kForward) {
      continue;
    }
    ++forwards;
    // WHEN the step choice drives forward  THEN the step stays out of every true obstacle
    const geometry::Pose2 next = ideal_step(aligned, k);
    for (const Obstacle& o : obstacles) {
      CHECK(segment_min_radius_sq(o, aligned.x_m, aligned.y_m, next.x_m, next.y_m) >= 1.0);
    }
  }
  CHECK(forwards > 1000);  // the property was exercised
}

TEST(Planner, AStepIsClearExactlyWhenNoObstacleBlocksIt) {
  // GIVEN cylinders and tilted ellipses of many sizes and elongations (seeded)
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Obstacle field[16];
  for (int i = 0; i < 16; ++i) {
    const double a_m = 0.1 + 1.4 * u(rng);
    field[i] = (i % 2 == 0)
                   ? make_cylinder(6.0 * u(rng), 6.0 * u(rng), a_m)
                   : make_ellipse(6.0 * u(rng), 6.0 * u(rng), a_m, a_m * (0.1 + 0.9 * u(rng)),
                                  geometry::kPi * (2.0 * u(rng) - 1.0));
    CHECK(planner.obstacles().add_commanded(field[i], {0, 0, 0}) == MapStatus::kAdded);
  }
  const double grow_m = config::kFlowMarginM + config::kStepClearanceM;
  int clear = 0;
  int blocked = 0;
  for (int n = 0; n < 4000; ++n) {
    // WHEN a step starts about a step beyond the tip of an obstacle's major axis (as the guard
    // grows it), heading back at the tip, or anywhere at random
    const Obstacle& o = field[n % 16];
    const double tip_m = o.a_m + grow_m + config::kForwardStepM * (0.98 + 0.04 * u(rng));
    const double axis_rad = o.tilt_rad + ((n % 3 == 0) ? geometry::kPi : 0.0);
    const bool at_tip = n % 4 != 0;
    const double x_m = at_tip ? o.x_m + tip_m * std::cos(axis_rad) : 6.0 * u(rng);
    const double y_m = at_tip ? o.y_m + tip_m * std::sin(axis_rad) : 6.0 * u(rng);
    const double heading_rad =
        at_tip ? axis_rad + geometry::kPi + 0.02 * (u(rng) - 0.5) : geometry::kPi * u(rng);
    const double x1_m = x_m + config::kForwardStepM * std::cos(heading_rad);
    const double y1_m = y_m + config::kForwardStepM * std::sin(heading_rad);
    bool exact = true;
    for (const Obstacle& f : field) {
      exact = exact && !step_blocked(inflated(f, config::kFlowMarginM), config::kStepClearanceM,
                                     x_m, y_m, x1_m, y1_m);
    }
    // THEN the planner's step test, which skips the obstacles out of reach, agrees with the
    // exact test against every obstacle
    CHECK_EQUAL(exact, planner.step_clear(x_m, y_m, heading_rad));
    ++(exact ? clear : blocked);
  }
  CHECK(clear > 1000 && blocked > 1000);  // both answers near the reach's edge were exercised
}

namespace {

//! Plans and steps an ideal rover until the goal or max_steps; false if a step enters `o` or
//! leaves the workspace. Returns the steps taken (max_steps + 1 when not reached).
int drive_to_goal(Planner& planner, geometry::Pose2 pose, const Obstacle* obstacles, int count,
                  int max_steps, bool* entered) {
  *entered = false;
  for (int step = 0; step <= max_steps; ++step) {
    const PlanResult r = planner.plan(pose);
    if (r.status == PlanStatus::kGoalReached) {
      return step;
    }
    const motion::StepKind k = motion::choose_step(pose.theta_rad, r.heading_rad, r.forward_clear);
    const geometry::Pose2 next = ideal_step(pose, k);
    for (int i = 0; i < count; ++i) {
      *entered = *entered ||
                 segment_min_radius_sq(obstacles[i], pose.x_m, pose.y_m, next.x_m, next.y_m) < 1.0;
    }
    pose = next;
  }
  return max_steps + 1;
}

}  // namespace

TEST(Planner, TheGuardFollowsAPocketWallOutOfThePocket) {
  // GIVEN the field of the bench's unobstructed trial, seed 1 (rovernav-bench, Level 2): two
  // designated ellipses and a cylinder that overlap into a pocket which the flow (it sees three
  // separate obstacles) leads the rover into
  CHECK(planner.set_goal(7.8, 3.2));
  const Obstacle field[] = {make_cylinder(1.3367, 4.0156, 0.4982),
                            make_ellipse(6.3622, 1.1816, 2.1941, 1.4089, -132.7882 * kDeg),
                            make_ellipse(2.6027, 2.2703, 1.3341, 0.7393, -18.1254 * kDeg),
                            make_cylinder(4.4581, 1.7691, 0.5476),
                            make_cylinder(2.0533, 0.6323, 0.6874)};
  for (const Obstacle& o : field) {
    CHECK(planner.obstacles().add_commanded(o, {1.0, 1.2, 0.3}) == MapStatus::kAdded);
  }
  // WHEN an ideal rover plans and steps from the trial's start for the trial's 200 iterations
  bool entered = false;
  const int steps = drive_to_goal(planner, {1.0, 1.2, 0.3}, field, 5, 200, &entered);
  // THEN it follows the pocket's wall out and round and reaches the goal, never entering an
  // obstacle (without the guard's memory of its heading it went back and forth in the pocket
  // until the limit: the first safe heading from the goal direction flipped between its walls)
  CHECK_FALSE(entered);
  CHECK(steps <= 200);
}

TEST(Planner, ANearGoalInClearLineIsDrivenToStraight) {
  // GIVEN the designated field of the bench's obstructed trial, seed 5 (its
  // obstructed_obstacles.csv): the rock row's ellipse, a second ellipse and a cylinder; the rover
  // 0.42 m short of the goal, the second ellipse about 0.96 m behind it, nearly on the line
  const Obstacle field[] = {make_ellipse(4.5, 2.25, 1.540512, 0.813765, 90.0 * kDeg),
                            make_ellipse(6.62109, 2.18091, 1.081467, 0.7811, -84.656455 * kDeg),
                            make_cylinder(2.650267, 3.090177, 0.585236)};
  const geometry::Pose2 start{7.58, 2.32, 0.0};
  for (bool final_approach : {false, true}) {
    PlannerConfig c = default_planner_config();
    c.final_approach_m = final_approach ? config::kFinalApproachM : 0.0;
    c.drop_obstacles_behind = false;  // the flow with every obstacle, as the paper builds it
    CHECK(planner.configure(c));
    CHECK(planner.set_goal(8.0, 2.3));
    planner.obstacles().clear();
    for (const Obstacle& o : field) {
      CHECK(planner.obstacles().add_commanded(o, start) == MapStatus::kAdded);
    }
    // WHEN an ideal rover plans and steps for 100 steps
    bool entered = false;
    const int steps = drive_to_goal(planner, start, field, 3, 100, &entered);
    CHECK_FALSE(entered);
    if (final_approach) {
      // THEN with the final approach it drives straight there: a turn and two steps forward
      LONGS_EQUAL(3, steps);
      CHECK(planner.stats().final_approaches >= 1U);
    } else {
      // THEN the paper's flow alone holds it beside the goal (eq. (23) swings the free stream by
      // 0.45 rad per 0.2 m sideways there, and the obstacle's cross-flow turns the streamline
      // 68-83 degrees off the goal, never enough for the guard)
      CHECK(steps > 100);
      LONGS_EQUAL(0, static_cast<long>(planner.stats().final_approaches));
    }
  }
  // AND without the final approach but with the ellipse behind the rover left out of the flow
  // (the default), the flow itself takes it there in the same three steps
  PlannerConfig c = default_planner_config();
  c.final_approach_m = 0.0;
  CHECK(planner.configure(c));
  CHECK(planner.set_goal(8.0, 2.3));
  bool entered = false;
  const int steps = drive_to_goal(planner, start, field, 3, 100, &entered);
  CHECK_FALSE(entered);
  LONGS_EQUAL(3, steps);
}

TEST(Planner, ANearGoalBehindAnObstacleIsLeftToTheFlow) {
  // GIVEN a goal 0.8 m ahead with a cylinder on the straight line to it, nearer than one step
  CHECK(planner.set_goal(0.8, 0.0));
  CHECK(planner.obstacles().add_commanded(make_cylinder(0.3, 0.0, 0.1), {0, 0, 0}) ==
        MapStatus::kAdded);
  // WHEN the rover plans from where it stands
  const PlanResult r = planner.plan({0.0, 0.0, 0.0});
  // THEN there is no final approach (the segment enters the obstacle) and the heading is not the
  // goal direction
  CHECK_FALSE(r.final_approach);
  CHECK(std::fabs(r.heading_rad) > config::kHeadingToleranceRad);
  // AND in clear line at the same distance it heads straight at the goal
  planner.obstacles().clear();
  const PlanResult clear = planner.plan({0.0, 0.0, 0.5});
  CHECK(clear.final_approach);
  DOUBLES_EQUAL(0.0, clear.heading_rad, 1e-12);
}

TEST(Planner, TheWorkspaceBoundsEveryForwardStep) {
  // GIVEN a workspace whose lower edge is y = 0 and a cylinder on the straight line to the goal,
  // nearer to that edge than the other way round it; no route (this is the guard's own rule)
  PlannerConfig c = default_planner_config();
  c.route_corridor_m = 0.0;
  CHECK(planner.configure(c));
  const Workspace pit{0.0, 0.0, 6.0, 3.0};
  CHECK(planner.set_workspace(pit));
  CHECK(planner.has_workspace());
  CHECK(planner.set_goal(4.0, 0.4));
  const Obstacle rock[] = {make_cylinder(2.0, 0.55, 0.5)};
  CHECK(planner.obstacles().add_commanded(rock[0], {0.5, 0.4, 0.0}) == MapStatus::kAdded);
  // THEN a step out of it is refused, a step along it or back into it is not
  CHECK_FALSE(planner.step_clear(0.5, 0.1, -90.0 * kDeg));
  CHECK(planner.step_clear(0.5, 0.1, 0.0));
  CHECK(planner.step_clear(0.5, -0.1, 90.0 * kDeg));  // outside (its estimate moved): back in
  CHECK_FALSE(planner.step_clear(0.5, -0.1, -90.0 * kDeg));
  // WHEN an ideal rover drives to the goal
  geometry::Pose2 pose{0.5, 0.4, 0.0};
  bool left = false;
  int steps = 0;
  for (; steps < 300; ++steps) {
    const PlanResult r = planner.plan(pose);
    if (r.status == PlanStatus::kGoalReached) {
      break;
    }
    pose = ideal_step(pose, motion::choose_step(pose.theta_rad, r.heading_rad, r.forward_clear));
    left = left || pose.y_m < pit.y_min_m + config::kStepClearanceM;
  }
  // THEN it never leaves the workspace; where the flow's way below the cylinder meets the edge it
  // changes sides and passes above (94 steps; without the change it followed the workspace's
  // edge all the way round, 167 steps)
  CHECK(steps < 120);
  CHECK_FALSE(left);
  // AND without the workspace the same rover takes the way below, out of it
  planner.clear_workspace();
  CHECK(planner.set_goal(4.0, 0.4));
  pose = {0.5, 0.4, 0.0};
  left = false;
  for (int i = 0; i < 300 && planner.plan(pose).status != PlanStatus::kGoalReached; ++i) {
    const PlanResult r = planner.plan(pose);
    pose = ideal_step(pose, motion::choose_step(pose.theta_rad, r.heading_rad, r.forward_clear));
    left = left || pose.y_m < 0.0;
  }
  CHECK(left);
}

namespace {

// The designated field of the bench's obstructed trial, seed 26 (its obstructed_obstacles.csv):
// the rock row's ellipse and five cylinders, one of which closes the way between the row's lower
// end and the pit's south wall into a pocket. The pit's workspace, start and goal.
const Obstacle kSeed26[] = {make_ellipse(4.5, 2.25, 1.540512, 0.813765, 90.0 * kDeg),
                            make_cylinder(5.874316, 0.826282, 0.689889),
                            make_cylinder(0.638492, 0.626748, 0.630332),
                            make_cylinder(6.861467, 3.616808, 0.708628),
                            make_cylinder(8.492686, 3.231991, 0.622887),
                            make_cylinder(0.713183, 3.549234, 0.624195)};
const Workspace kPitWorkspace{0.3905, 0.3905, 8.7095, 4.1095};

struct Drive {
  int steps = 0;
  bool entered = false;
  double lowest_y_past_row_m = 1e9;  // below the row's lower end (X 4.5 - 5.5 m)
};

Drive drive_seed_26(Planner& planner, double route_corridor_m) {
  PlannerConfig c = default_planner_config();
  c.route_corridor_m = route_corridor_m;
  CHECK(planner.configure(c));
  CHECK(planner.set_workspace(kPitWorkspace));
  CHECK(planner.set_goal(8.0, 2.3));
  planner.obstacles().clear();
  geometry::Pose2 pose{1.0, 2.0, 0.0};
  for (const Obstacle& o : kSeed26) {
    CHECK(planner.obstacles().add_commanded(o, pose) == MapStatus::kAdded);
  }
  Drive d;
  for (; d.steps <= 300; ++d.steps) {
    const PlanResult r = planner.plan(pose);
    if (r.status == PlanStatus::kGoalReached) {
      break;
    }
    const geometry::Pose2 next =
        ideal_step(pose, motion::choose_step(pose.theta_rad, r.heading_rad, r.forward_clear));
    for (const Obstacle& o : kSeed26) {
      d.entered =
          d.entered || segment_min_radius_sq(o, pose.x_m, pose.y_m, next.x_m, next.y_m) < 1.0;
    }
    pose = next;
    if (pose.x_m > 4.5 && pose.x_m < 5.5) {
      d.lowest_y_past_row_m = std::fmin(d.lowest_y_past_row_m, pose.y_m);
    }
  }
  return d;
}

}  // namespace

TEST(Planner, TheRouteTakesTheFlowRoundTheOpenEndOfTheRow) {
  // GIVEN the bench's obstructed seed 26, where the flow from the start goes round the row's lower
  // end into the pocket between a cylinder and the south wall
  // WHEN an ideal rover drives it without the route, and with it
  const Drive flow_only = drive_seed_26(planner, 0.0);
  LONGS_EQUAL(0, static_cast<long>(planner.stats().routed));
  const Drive routed = drive_seed_26(planner, config::kRouteCorridorM);
  CHECK(planner.stats().routed > 0U);
  LONGS_EQUAL(0, static_cast<long>(planner.stats().route_failures));
  // THEN without it the rover goes into the pocket below the row (to y = 0.54 m) and, the guard
  // bringing it back out, needs 154 steps; with it the flow aims round the row's upper end
  // (the way the route knows is open) and the rover arrives in 79, never below the row
  CHECK_FALSE(flow_only.entered);
  CHECK_FALSE(routed.entered);
  CHECK(flow_only.lowest_y_past_row_m < 0.8);
  CHECK(flow_only.steps > 140);
  CHECK(routed.lowest_y_past_row_m > 3.0);
  CHECK(routed.steps <= 90);
}

TEST(Planner, InClearLineTheFlowAimsAtTheGoal) {
  // GIVEN the pit's workspace and a rock beside the straight line to the goal
  CHECK(planner.set_workspace(kPitWorkspace));
  CHECK(planner.set_goal(6.0, 2.0));
  CHECK(planner.obstacles().add_commanded(make_cylinder(3.0, 3.0, 0.5), {1.0, 2.0, 0.0}) ==
        MapStatus::kAdded);
  // WHEN the rover plans with the goal in clear line
  const PlanResult clear = planner.plan({1.0, 2.0, 0.0});
  // THEN the free stream points at the goal: the paper's planner
  CHECK_FALSE(clear.routed);
  DOUBLES_EQUAL(6.0, clear.aim_x_m, 0.0);
  DOUBLES_EQUAL(2.0, clear.aim_y_m, 0.0);
  // WHEN a rock stands on the line
  CHECK(planner.obstacles().add_commanded(make_cylinder(3.5, 2.0, 0.5), {1.0, 2.0, 0.0}) ==
        MapStatus::kAdded);
  const PlanResult blocked = planner.plan({1.0, 2.0, 0.0});
  // THEN it points at the point of the route where the straight line from the rover last clears
  // the rock: beside it (3.71, 1.36), not beyond it
  CHECK(blocked.routed);
  CHECK(blocked.aim_x_m > 1.0 && blocked.aim_x_m < 3.5 + 0.62);
  CHECK(std::fabs(blocked.aim_y_m - 2.0) > 0.5);
  CHECK(planner.step_clear(1.0, 2.0, std::atan2(blocked.aim_y_m - 2.0, blocked.aim_x_m - 1.0)));
  LONGS_EQUAL(1, static_cast<long>(planner.stats().routed));
  // AND without a workspace there is no route
  planner.clear_workspace();
  CHECK_FALSE(planner.plan({1.0, 2.0, 0.0}).routed);
}

TEST(Planner, AGoalCutOffFromTheRoverLeavesTheFlowAimedAtTheGoal) {
  // GIVEN an ellipse across the whole pit between the rover and the goal
  CHECK(planner.set_workspace(kPitWorkspace));
  CHECK(planner.set_goal(6.0, 2.0));
  CHECK(planner.obstacles().add_commanded(make_ellipse(4.0, 2.25, 3.0, 0.3, 90.0 * kDeg),
                                          {1.0, 2.0, 0.0}) == MapStatus::kAdded);
  // WHEN the rover plans
  const PlanResult r = planner.plan({1.0, 2.0, 0.0});
  // THEN there is no route and the flow aims at the goal, as without the route
  CHECK_FALSE(r.routed);
  LONGS_EQUAL(1, static_cast<long>(planner.stats().route_failures));
  DOUBLES_EQUAL(6.0, r.aim_x_m, 0.0);
  PlannerConfig c = default_planner_config();
  c.route_corridor_m = 0.0;
  static Planner flow_only;  // static, as the flight code holds it (a route grid is ~180 KB)
  CHECK(flow_only.configure(c));
  CHECK(flow_only.set_workspace(kPitWorkspace));
  CHECK(flow_only.set_goal(6.0, 2.0));
  CHECK(flow_only.obstacles().add_commanded(make_ellipse(4.0, 2.25, 3.0, 0.3, 90.0 * kDeg),
                                            {1.0, 2.0, 0.0}) == MapStatus::kAdded);
  DOUBLES_EQUAL(flow_only.plan({1.0, 2.0, 0.0}).heading_rad, r.heading_rad, 0.0);
}

namespace {

// A row of designated rocks across the pit at x = 4 m with one gap, 0.6 m between the rocks'
// edges (configuration space), from y = 2.8 to 3.4 m.
void add_row_with_a_gap(Planner* planner) {
  const geometry::Pose2 start{1.0, 2.0, 0.0};
  for (const double y_m : {0.5, 1.4, 2.3, 3.9}) {
    CHECK(planner->obstacles().add_commanded(make_cylinder(4.0, y_m, 0.5), start) ==
          MapStatus::kAdded);
  }
}

}  // namespace

TEST(Planner, ThePosesUncertaintyGrowsTheRocksAndSaysWhenItClosesTheGap) {
  // GIVEN the row with its one gap, the rover west of it and the goal east
  CHECK(planner.set_workspace(kPitWorkspace));
  CHECK(planner.set_goal(7.0, 2.0));
  add_row_with_a_gap(&planner);
  const geometry::Pose2 rover{1.0, 2.0, 0.0};
  // WHEN the pose is sure THEN the route goes through the gap
  const PlanResult sure = planner.plan(rover);
  CHECK(sure.routed);
  CHECK_FALSE(sure.uncertainty_closes_route);
  // WHEN the position is uncertain by sigma 0.03 m: every rock grows by 0.09 m and the gap, now
  // 0.42 m, still passes
  const PlanResult unsure = planner.plan(rover, PoseUncertainty{0.0009, 0.0, 0.0009, 0.0});
  CHECK(unsure.routed);
  CHECK_FALSE(unsure.uncertainty_closes_route);
  DOUBLES_EQUAL(0.09, planner.obstacles().max_growth_m(), 1e-12);
  // AND a step the sure rover may take toward a rock is refused when the rock may be 0.09 m nearer:
  // it ends 0.05 m short of the rock at (4, 2.3) grown by the flow margin and the clearance
  const geometry::Pose2 near_rock{3.18, 2.3, 0.0};
  CHECK(planner.plan(near_rock).forward_clear);
  CHECK_FALSE(planner.plan(near_rock, PoseUncertainty{0.0009, 0.0, 0.0009, 0.0}).forward_clear);
  // WHEN it is uncertain by sigma 0.10 m: the rocks grow by 0.30 m and close the gap
  const PlanResult lost = planner.plan(rover, PoseUncertainty{0.01, 0.0, 0.01, 0.0});
  // THEN the planner says the uncertainty alone closes the way
  CHECK_FALSE(lost.routed);
  CHECK(lost.uncertainty_closes_route);
  // AND the same uncertainty with the way open wide says nothing
  planner.obstacles().clear();
  CHECK(planner.obstacles().add_commanded(make_cylinder(4.0, 2.0, 0.5), rover) ==
        MapStatus::kAdded);
  const PlanResult open = planner.plan(rover, PoseUncertainty{0.01, 0.0, 0.01, 0.0});
  CHECK(open.routed);
  CHECK_FALSE(open.uncertainty_closes_route);
}

TEST(Planner, TheWorkspacesWallsShrinkByThePositionsUncertainty) {
  // GIVEN the pit's workspace and the rover 0.15 m inside its south edge, heading south-east
  CHECK(planner.set_workspace(kPitWorkspace));
  CHECK(planner.set_goal(7.0, 0.6));
  const geometry::Pose2 rover{3.0, kPitWorkspace.y_min_m + 0.15, -0.5};
  // WHEN the pose is sure THEN a step south-east stays inside (it ends 0.054 m in, beyond the
  // clearance)
  CHECK(planner.plan(rover).forward_clear);
  // WHEN the position is uncertain by sigma 0.03 m THEN the wall may be 0.09 m nearer: refused
  CHECK_FALSE(planner.plan(rover, PoseUncertainty{0.0009, 0.0, 0.0009, 0.0}).forward_clear);
  // AND with the margin commanded to 0 (the paper's planner) the same step is taken
  CHECK(planner.set_pose_margin_sigmas(0.0));
  CHECK(planner.plan(rover, PoseUncertainty{0.0009, 0.0, 0.0009, 0.0}).forward_clear);
  // AND margins outside 0-5 are refused, the margin unchanged
  CHECK_FALSE(planner.set_pose_margin_sigmas(-0.1));
  CHECK_FALSE(planner.set_pose_margin_sigmas(5.5));
  CHECK_FALSE(planner.set_pose_margin_sigmas(NAN));
  DOUBLES_EQUAL(0.0, planner.pose_margin_sigmas(), 0.0);
  CHECK(planner.set_pose_margin_sigmas(config::kPoseUncertaintySigmas));
}

TEST(Planner, AWayClosedWhateverThePoseIsNotTheUncertaintys) {
  // GIVEN an ellipse across the whole pit between the rover and the goal
  CHECK(planner.set_workspace(kPitWorkspace));
  CHECK(planner.set_goal(6.0, 2.0));
  CHECK(planner.obstacles().add_commanded(make_ellipse(4.0, 2.25, 3.0, 0.3, 90.0 * kDeg),
                                          {1.0, 2.0, 0.0}) == MapStatus::kAdded);
  // WHEN the rover plans with an uncertain pose
  const PlanResult r = planner.plan({1.0, 2.0, 0.0}, PoseUncertainty{0.01, 0.0, 0.01, 0.0});
  // THEN there is no route, but the uncertainty is not what closes it
  CHECK_FALSE(r.routed);
  CHECK_FALSE(r.uncertainty_closes_route);
}

TEST(Planner, RejectsBadWorkspaces) {
  CHECK_FALSE(planner.set_workspace({0.0, 0.0, 0.0, 1.0}));
  CHECK_FALSE(planner.set_workspace({0.0, 2.0, 1.0, 1.0}));
  CHECK_FALSE(planner.set_workspace({NAN, 0.0, 1.0, 1.0}));
  CHECK_FALSE(planner.set_workspace({0.0, 0.0, 1.0, INFINITY}));
  CHECK_FALSE(planner.has_workspace());
}

TEST(Planner, RejectsBadConfigurationsAndGoals) {
  Planner other;
  PlannerConfig c = default_planner_config();
  c.goal_radius_m = 0.0;
  CHECK_FALSE(other.configure(c));
  c = default_planner_config();
  c.guard_steps = config::kGuardSearchSteps + 1;
  CHECK_FALSE(other.configure(c));
  c = default_planner_config();
  c.return_steps = c.guard_steps + 1;  // more than the search turns in one direction
  CHECK_FALSE(other.configure(c));
  c = default_planner_config();
  c.clearance_m = -0.1;
  CHECK_FALSE(other.configure(c));
  c = default_planner_config();
  c.final_approach_m = NAN;
  CHECK_FALSE(other.configure(c));
  c = default_planner_config();
  c.route_corridor_m = -0.1;
  CHECK_FALSE(other.configure(c));
  CHECK_FALSE(planner.set_goal(NAN, 0.0));
  LONGS_EQUAL(1, static_cast<long>(events::log().count_of(kEventGoalRejected)));
  CHECK_FALSE(planner.has_goal());
}

TEST_GROUP(StepGeometry){};

TEST(StepGeometry, SegmentsThatCrossGrazeOrMissAnEllipse) {
  const Obstacle e = make_ellipse(0.0, 0.0, 1.0, 0.5, 0.0);
  CHECK(segment_min_radius_sq(e, -2.0, 0.0, 2.0, 0.0) < 1.0);                // straight through
  CHECK(segment_min_radius_sq(e, -2.0, 0.6, 2.0, 0.6) > 1.0);                // passes above
  CHECK(segment_min_radius_sq(e, -2.0, 0.0, -1.1, 0.0) > 1.0);               // stops short
  DOUBLES_EQUAL(1.0, segment_min_radius_sq(e, -2.0, 0.5, 2.0, 0.5), 1e-12);  // tangent
  // GIVEN a start inside the clearance band  THEN only moves outward are allowed
  const Obstacle c = make_cylinder(0.0, 0.0, 1.0);
  CHECK(step_blocked(c, 0.1, 1.05, 0.0, 1.0, 0.1));        // deeper into the band
  CHECK_FALSE(step_blocked(c, 0.1, 1.05, 0.0, 1.2, 0.0));  // out of it
  CHECK(step_blocked(c, 0.1, 1.5, 0.0, 1.08, 0.0));        // from outside into the band
}
