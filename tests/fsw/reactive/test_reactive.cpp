// Reactive avoidance: a corridor the rover's width plus margins up to the danger distance.
#include <cmath>

#include "../support/synthetic_range_map.hpp"
#include "fsw/reactive/reactive.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using rovernav::test::add_ground;
using rovernav::test::add_mound_face;
using rovernav::test::add_rock;
using rovernav::test::Plane;
using rovernav::test::SyntheticRangeMap;

namespace {

// Tilted ground: 3 cm per metre uphill ahead, so that 3 m out the ground is 9 cm above the
// rover's own ground plane z = 0 (above the 8 cm threshold: only a ground fit keeps it ground).
const Plane kGround{0.01, 0.03, -0.01};

SyntheticRangeMap ground_only() {
  SyntheticRangeMap map;
  add_ground(&map, kGround, 0.4, 3.0, -1.5, 1.5, 0.05);
  return map;
}

}  // namespace

TEST_GROUP(Reactive) {
  reactive::ReactiveAvoider avoider;
  void setup() override {
    CHECK(avoider.configure(reactive::default_reactive_config()));
  }
};

TEST(Reactive, FreeCorridorDrivesForward) {
  // GIVEN tilted ground, a rock beside the corridor and one beyond the danger distance
  SyntheticRangeMap map = ground_only();
  add_rock(&map, kGround, 0.6, 0.8, 0.50, 0.70, 0.15);   // left of the 0.45 m half width
  add_rock(&map, kGround, 1.3, 1.5, -0.10, 0.10, 0.15);  // straight ahead, but past 1.0 m
  // WHEN it decides  THEN it drives forward; the tilted ground made no obstacle points
  const reactive::ReactiveDecision d = avoider.decide(map);
  CHECK(d.step == motion::StepKind::kForward);
  LONGS_EQUAL(0, d.corridor_points);
  CHECK(d.left_points > 0U);  // the side rock was seen
  CHECK(d.ground.fitted);
  DOUBLES_EQUAL(kGround.sx, d.ground.dzdx, 1e-3);
  DOUBLES_EQUAL(kGround.sy, d.ground.dzdy, 1e-3);
}

TEST(Reactive, ABigRockBeyondTheDangerDistanceDoesNotBlock) {
  // GIVEN open ground and, 2 m ahead, a rock face with more points than the ground
  const Plane flat{0.0, 0.0, 0.0};
  SyntheticRangeMap map;
  add_ground(&map, flat, 0.4, 2.0, -1.2, 1.2, 0.05);
  add_mound_face(&map, flat, 2.45, 0.0, 0.45, 0.9, 0.015);
  // WHEN it decides  THEN the ground before it is ground: no obstacle point, drive on
  const reactive::ReactiveDecision d = avoider.decide(map);
  LONGS_EQUAL(0, d.corridor_points);
  LONGS_EQUAL(0, d.left_points + d.right_points);
  CHECK(d.step == motion::StepKind::kForward);
}

TEST(Reactive, ARockWithinTheMarginBesideTheRoverBlocks) {
  // GIVEN a rock clear of the rover's own half width (0.25 m) but within the corridor's margin,
  // where a turn in place would sweep a corner into it (the corners reach 0.39 m), its high
  // points 0.42 m off: a rock's outline reaches beyond them
  SyntheticRangeMap map = ground_only();
  add_rock(&map, kGround, 0.6, 0.8, 0.42, 0.42, 0.15);
  // WHEN it decides  THEN the corridor is blocked and it turns away, to the right
  const reactive::ReactiveDecision d = avoider.decide(map);
  CHECK(d.corridor_points > 0U);
  CHECK(d.step == motion::StepKind::kTurnRight);
}

TEST(Reactive, BlockedOnTheLeftTurnsRight) {
  SyntheticRangeMap map = ground_only();
  add_rock(&map, kGround, 0.6, 0.8, 0.05, 0.25, 0.15);
  const reactive::ReactiveDecision d = avoider.decide(map);
  CHECK(d.step == motion::StepKind::kTurnRight);
  CHECK(d.corridor_points > 0U);
  DOUBLES_EQUAL(0.6, d.nearest_m, 1e-6);
}

TEST(Reactive, BlockedOnTheRightTurnsLeft) {
  SyntheticRangeMap map = ground_only();
  add_rock(&map, kGround, 0.6, 0.8, -0.25, -0.05, 0.15);
  CHECK(avoider.decide(map).step == motion::StepKind::kTurnLeft);
}

TEST(Reactive, BlockedInTheCentreTurnsTowardTheFreerSide) {
  // GIVEN a rock dead ahead, symmetric  THEN the full tie turns left (deterministic)
  SyntheticRangeMap centre = ground_only();
  add_rock(&centre, kGround, 0.6, 0.8, -0.14, 0.14, 0.15);  // columns at +-0.02 .. +-0.14
  const reactive::ReactiveDecision tie = avoider.decide(centre);
  CHECK(tie.step == motion::StepKind::kTurnLeft);
  LONGS_EQUAL(tie.left_points, tie.right_points);
  // GIVEN the same rock and more rocks in the right window  THEN a fresh choice turns left
  CHECK(avoider.configure(reactive::default_reactive_config()));  // forgets the turn
  SyntheticRangeMap right = centre;
  add_rock(&right, kGround, 0.7, 0.9, -0.70, -0.50, 0.15);
  CHECK(avoider.decide(right).step == motion::StepKind::kTurnLeft);
  // GIVEN the same rock and a nearer rock in the left window  THEN a fresh choice turns right
  CHECK(avoider.configure(reactive::default_reactive_config()));
  SyntheticRangeMap left = centre;
  add_rock(&left, kGround, 0.45, 0.55, 0.50, 0.70, 0.15);
  const reactive::ReactiveDecision d = avoider.decide(left);
  CHECK(d.step == motion::StepKind::kTurnRight);
  DOUBLES_EQUAL(0.45, d.left_clear_m, 1e-6);
}

TEST(Reactive, LowBumpsAndNoiseDoNotBlock) {
  // GIVEN a 5 cm bump in the corridor (under the 8 cm threshold) and one stray high point
  SyntheticRangeMap map = ground_only();
  add_rock(&map, kGround, 0.6, 0.8, -0.1, 0.1, 0.05);
  map.points.emplace_back(0.7f, 0.0f, static_cast<float>(kGround.at(0.7, 0.0) + 0.3));
  // THEN the corridor counts as free
  const reactive::ReactiveDecision d = avoider.decide(map);
  CHECK(d.step == motion::StepKind::kForward);
  LONGS_EQUAL(1, d.corridor_points);
}

TEST(Reactive, TheGroundFitKeepsASlopeFromBlocking) {
  // GIVEN a 10 cm per metre uphill slope and no rocks: at 0.85..1.0 m the ground is 8.5..10 cm
  // above the rover's own ground plane z = 0
  const Plane steep{0.0, 0.10, 0.0};
  SyntheticRangeMap map;
  add_ground(&map, steep, 0.4, 3.0, -1.5, 1.5, 0.05);
  // WHEN the ground is fitted  THEN the corridor is free
  CHECK(avoider.decide(map).step == motion::StepKind::kForward);
  // WHEN no fit is possible (no points in the fit range: the plane stays z = 0)  THEN the same
  // slope blocks the corridor, which is what the fit prevents
  reactive::ReactiveConfig no_fit = reactive::default_reactive_config();
  no_fit.ground.max_range_m = 0.1;
  reactive::ReactiveAvoider unfitted;
  CHECK(unfitted.configure(no_fit));
  const reactive::ReactiveDecision d = unfitted.decide(map);
  CHECK_FALSE(d.ground.fitted);
  CHECK(d.step != motion::StepKind::kForward);
  // AND a 9 cm rock on the slope is found by its height above the slope
  add_rock(&map, steep, 0.9, 0.95, -0.05, 0.05, 0.09);
  CHECK(avoider.decide(map).step != motion::StepKind::kForward);
}

TEST(Reactive, RejectsBadConfigurations) {
  reactive::ReactiveAvoider other;
  reactive::ReactiveConfig c = reactive::default_reactive_config();
  c.danger_distance_m = 0.0;
  CHECK_FALSE(other.configure(c));
  c = reactive::default_reactive_config();
  c.ground.iterations = 0;
  CHECK_FALSE(other.configure(c));
  c = reactive::default_reactive_config();
  c.min_blocking_points = 0;
  CHECK_FALSE(other.configure(c));
  c = reactive::default_reactive_config();
  c.clear_margin_m = c.side_width_m + 0.01;  // beyond what the side windows see
  CHECK_FALSE(other.configure(c));
  c.clear_margin_m = -0.01;
  CHECK_FALSE(other.configure(c));
}

namespace {
// A rock fixed in the world: x0..x1, y0..y1 (m), 15 cm high.
struct WorldRock {
  double x0, x1, y0, y1;
};

// Flat ground and rocks fixed in the world, seen from a rover at the origin facing heading_rad:
// the points in the rover frame, within the cameras' view ahead.
SyntheticRangeMap seen_at_heading(double heading_rad, const WorldRock* rocks, int count) {
  SyntheticRangeMap world;
  const Plane flat{0.0, 0.0, 0.0};
  add_ground(&world, flat, -3.0, 3.0, -3.0, 3.0, 0.05);
  for (int k = 0; k < count; ++k) {
    add_rock(&world, flat, rocks[k].x0, rocks[k].x1, rocks[k].y0, rocks[k].y1, 0.15);
  }
  SyntheticRangeMap rover;
  const double c = std::cos(heading_rad);
  const double s = std::sin(heading_rad);
  for (const Eigen::Vector3f& p : world.points) {
    const double x = c * p.x() + s * p.y();
    const double y = -s * p.x() + c * p.y();
    if (x > 0.3 && x < 3.0 && std::fabs(y) < x) {
      rover.points.emplace_back(static_cast<float>(x), static_cast<float>(y), p.z());
    }
  }
  return rover;
}
}  // namespace

TEST(Reactive, ARockAheadDoesNotMakeItTurnBackAndForth) {
  // GIVEN a rock ahead reaching more to the right, and a second one on the left just outside the
  // cameras' view, which a left turn brings into it: choosing afresh at each stop, the second
  // rock sends it back right, which hides it again (left, right, left ... in place). Turn steps
  // realise half of their 10 degrees in the sand.
  const WorldRock rocks[2] = {{0.80, 1.00, -0.20, 0.05}, {0.45, 0.53, 0.57, 0.65}};
  const double kRealisedTurnRad = 0.5 * 10.0 * 3.14159265358979 / 180.0;
  double heading_rad = 0.0;
  motion::StepKind first = motion::StepKind::kNone;
  motion::StepKind step = motion::StepKind::kNone;
  int turns = 0;
  // WHEN it decides, turns as told, and looks again
  for (int n = 0; n < 72; ++n) {
    step = avoider.decide(seen_at_heading(heading_rad, rocks, 2)).step;
    if (step == motion::StepKind::kForward) {
      break;
    }
    first = first == motion::StepKind::kNone ? step : first;
    // THEN every turn goes the way the first one went
    CHECK(step == first);
    heading_rad += step == motion::StepKind::kTurnLeft ? kRealisedTurnRad : -kRealisedTurnRad;
    ++turns;
  }
  // AND it turned left, away from the first rock's larger part, until the corridor and its
  // margin were clear, then drives on
  CHECK(first == motion::StepKind::kTurnLeft);
  CHECK(turns > 1);
  CHECK(step == motion::StepKind::kForward);
  CHECK(avoider.committed_turn() == motion::StepKind::kTurnLeft);
  const reactive::ReactiveDecision clear = avoider.decide(seen_at_heading(heading_rad, rocks, 2));
  CHECK(clear.corridor_points + clear.margin_points < config::kReactiveMinBlockingPoints);
}

TEST(Reactive, TurningItDrivesOnOnlyWhenTheMarginIsClearToo) {
  // GIVEN a rock in the clear margin beside the corridor and nothing in the corridor
  SyntheticRangeMap margin = ground_only();
  add_rock(&margin, kGround, 0.6, 0.8, -0.53, -0.49, 0.15);
  // WHEN not turning  THEN the corridor alone decides: forward
  const reactive::ReactiveDecision fresh = avoider.decide(margin);
  CHECK(fresh.step == motion::StepKind::kForward);
  CHECK(fresh.margin_points > 0U);
  // WHEN it has just turned left away from a rock ahead  THEN the rock in the margin keeps it
  // turning left
  SyntheticRangeMap ahead = ground_only();
  add_rock(&ahead, kGround, 0.6, 0.8, -0.25, -0.05, 0.15);
  CHECK(avoider.decide(ahead).step == motion::StepKind::kTurnLeft);
  CHECK(avoider.decide(margin).step == motion::StepKind::kTurnLeft);
  // AND once the margin is clear it drives forward, and the margin alone no longer blocks
  CHECK(avoider.decide(ground_only()).step == motion::StepKind::kForward);
  CHECK(avoider.decide(margin).step == motion::StepKind::kForward);
}

TEST(Reactive, ABlockSoonAfterATurnKeepsItsDirection) {
  // GIVEN it turned left away from a rock on the right, then drove
  SyntheticRangeMap right_rock = ground_only();
  add_rock(&right_rock, kGround, 0.6, 0.8, -0.25, -0.05, 0.15);
  SyntheticRangeMap left_rock = ground_only();
  add_rock(&left_rock, kGround, 0.6, 0.8, 0.05, 0.25, 0.15);
  CHECK(avoider.decide(right_rock).step == motion::StepKind::kTurnLeft);
  for (std::uint32_t k = 1; k < config::kReactiveCommitForwardSteps; ++k) {
    CHECK(avoider.decide(ground_only()).step == motion::StepKind::kForward);
  }
  // WHEN a rock on the left blocks it within the danger distance of the turn  THEN it turns left
  // again, on past it, rather than back over the field it left
  CHECK(avoider.decide(left_rock).step == motion::StepKind::kTurnLeft);
  CHECK(avoider.committed_turn() == motion::StepKind::kTurnLeft);
  // WHEN it has driven the danger distance since  THEN the direction is forgotten, and the same
  // rock on the left is a fresh choice: right
  for (std::uint32_t k = 0; k < config::kReactiveCommitForwardSteps; ++k) {
    CHECK(avoider.decide(ground_only()).step == motion::StepKind::kForward);
  }
  CHECK(avoider.committed_turn() == motion::StepKind::kNone);
  CHECK(avoider.decide(left_rock).step == motion::StepKind::kTurnRight);
}

TEST(Reactive, AGuardsCorridorSeesOnlyItsOwnPath) {
  // GIVEN rocks the roam's corridor holds but the path guard's does not: one 0.8 m ahead (past
  // the guard's 0.6 m reach), one at 0.40 m beside (past its 0.35 m half width, within 0.45 m)
  SyntheticRangeMap map = ground_only();
  add_rock(&map, kGround, 0.75, 0.85, -0.05, 0.05, 0.15);
  add_rock(&map, kGround, 0.30, 0.40, 0.40, 0.40, 0.15);
  // WHEN each decides  THEN the roam's corridor turns, the guard's drives on
  reactive::ReactiveAvoider guard;
  CHECK(guard.configure(reactive::default_reactive_config()));
  CHECK(avoider.decide(map).step != motion::StepKind::kForward);
  const reactive::ReactiveDecision g =
      guard.decide_within(map, config::kPathGuardReachM, config::kPathGuardHalfWidthM);
  CHECK(g.step == motion::StepKind::kForward);
  LONGS_EQUAL(0, g.corridor_points);
  DOUBLES_EQUAL(config::kPathGuardReachM, g.nearest_m, 1e-12);
  // AND a rock within the guard's corridor blocks it
  add_rock(&map, kGround, 0.45, 0.50, -0.30, -0.25, 0.15);
  const reactive::ReactiveDecision b =
      guard.decide_within(map, config::kPathGuardReachM, config::kPathGuardHalfWidthM);
  CHECK(b.step != motion::StepKind::kForward);
  CHECK(b.corridor_points > 0U);
}
