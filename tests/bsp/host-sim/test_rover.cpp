#include <cmath>

#include "fsw/config/config.hpp"
#include "host_sim/sim/rover.hpp"
#include "host_sim/sim/world.hpp"
#include "tools/bench/dead_reckoning.hpp"
#include "tools/bench/scripted_roam.hpp"

// CppUTest last: its leak detector redefines operator new for what follows.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::sim;
using namespace rovernav::bench;

namespace {

constexpr double kTickS = config::kTickPeriodNs * 1e-9;
constexpr double kTwoPi = 6.283185307179586;

WorldConfig flat_config() {
  WorldConfig c;
  c.undulation_amplitude_m = 0.0;
  c.ripple_amplitude_m = 0.0;
  c.random_rock_count = 0;
  return c;
}

struct ScriptedStep {
  hal::Drive left;
  hal::Drive right;
  int ticks;
};

// Forward, reverse, turns in place both ways and pivots (one side off): lines, spins and arcs.
const ScriptedStep kScript[] = {
    {hal::Drive::kForward, hal::Drive::kForward, 200},
    {hal::Drive::kReverse, hal::Drive::kForward, 35},
    {hal::Drive::kForward, hal::Drive::kForward, 150},
    {hal::Drive::kForward, hal::Drive::kReverse, 70},
    {hal::Drive::kOff, hal::Drive::kForward, 60},
    {hal::Drive::kForward, hal::Drive::kOff, 45},
    {hal::Drive::kReverse, hal::Drive::kReverse, 120},
    {hal::Drive::kForward, hal::Drive::kForward, 200},
    {hal::Drive::kReverse, hal::Drive::kForward, 140},
    {hal::Drive::kForward, hal::Drive::kForward, 180},
};

double position_error_m(const geometry::Pose2& a, const geometry::Pose2& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

}  // namespace

TEST_GROUP(SimRover){};

TEST(SimRover, SlipFreeMotionMakesDeadReckoningExact) {
  // GIVEN a flat pit and a rover with slip off (per-wheel speed spread still on: arcs happen)
  const World world(flat_config());
  RoverConfig rc;
  rc.start = geometry::Pose2{3.0, 2.2, 0.3};
  Rover rover(world, rc, SlipConfig::none());
  DeadReckoner from_angles(rc.start, rover.encoders(), rc.wheel_radius_m, rc.half_wheel_base_m,
                           rc.encoder_counts_per_rev);
  DeadReckoner from_counts = from_angles;
  const double zero_rad[hal::kWheelCount] = {0, 0, 0, 0, 0, 0};
  from_angles.update_angles(zero_rad);  // reference: exact angles start at 0
  double dr_turned_rad = 0.0;
  double max_heading_error_rad = 0.0;
  double max_counts_error_m = 0.0;
  // WHEN a scripted sequence is driven and both dead reckoners integrate every tick
  for (const ScriptedStep& s : kScript) {
    rover.set_drive(hal::Side::kLeft, s.left);
    rover.set_drive(hal::Side::kRight, s.right);
    for (int k = 0; k < s.ticks; ++k) {
      rover.advance(kTickS);
      from_angles.update_angles(rover.wheel_angles_rad().data());
      const double before = from_counts.pose().theta_rad;
      from_counts.update(rover.encoders());
      dr_turned_rad += std::fabs(geometry::wrap_angle_rad(from_counts.pose().theta_rad - before));
      const geometry::Pose2 truth = rover.true_pose2();
      // THEN dead reckoning from the exact wheel angles is the truth (rounding only)
      DOUBLES_EQUAL(truth.x_m, from_angles.pose().x_m, 1e-9);
      DOUBLES_EQUAL(truth.y_m, from_angles.pose().y_m, 1e-9);
      DOUBLES_EQUAL(0.0, geometry::wrap_angle_rad(truth.theta_rad - from_angles.pose().theta_rad),
                    1e-9);
      max_heading_error_rad = std::max(
          max_heading_error_rad,
          std::fabs(geometry::wrap_angle_rad(truth.theta_rad - from_counts.pose().theta_rad)));
      max_counts_error_m =
          std::max(max_counts_error_m, position_error_m(truth, from_counts.pose()));
    }
  }
  // AND from the quantised counts it is within the quantisation bound. One count is q radians;
  // each side average lags its angle by [0, q), so the heading (R/2B)(phi_r - phi_l) is off by
  // less than R q / 2B and never accumulates. The position picks up at most R q per change of
  // direction (summation by parts over the per-tick length errors, which telescope along a
  // straight line) plus heading and arc-shape errors of at most R q / B per metre travelled.
  const double q = kTwoPi / rc.encoder_counts_per_rev;
  const double rq = rc.wheel_radius_m * q;
  const double heading_bound_rad = rq / (2.0 * rc.half_wheel_base_m);
  const double position_bound_m =
      rq * (2.0 + dr_turned_rad) + rover.distance_m() * rq / rc.half_wheel_base_m;
  CHECK(rover.distance_m() > 0.8);
  CHECK(max_heading_error_rad < heading_bound_rad);
  CHECK(max_counts_error_m < position_bound_m);
  // (and the bound is tight enough to mean something: a few millimetres after ~1 m)
  CHECK(position_bound_m < 0.005);
}

TEST(SimRover, WithSlipTheEncodersStillReportTheCommandedRotation) {
  // GIVEN the default slip, no wheel speed spread, flat sand
  const World world(flat_config());
  RoverConfig rc;
  rc.start = geometry::Pose2{2.0, 2.2, 0.0};
  SlipConfig sc;
  sc.wheel_speed_sd = 0.0;
  Rover rover(world, rc, sc);
  // WHEN both sides drive forward for 2 s
  rover.set_drive(hal::Side::kLeft, hal::Drive::kForward);
  rover.set_drive(hal::Side::kRight, hal::Drive::kForward);
  for (int k = 0; k < 200; ++k) {
    rover.advance(kTickS);
  }
  // THEN every encoder shows the nominal rotation (0.1 m/s for 2 s on a 6.5 cm wheel) exactly
  const double wheel_rad = rc.wheel_speed_m_s * 2.0 / rc.wheel_radius_m;
  const auto expected =
      static_cast<std::int32_t>(std::floor(wheel_rad * rc.encoder_counts_per_rev / kTwoPi + 1e-9));
  const hal::EncoderSample e = rover.encoders();
  for (std::size_t i = 0; i < hal::kWheelCount; ++i) {
    LONGS_EQUAL(expected, e.counts[i]);
  }
  // AND the body went less far than the wheels rolled (the slip the encoders cannot see)
  const double rolled_m = rc.wheel_speed_m_s * 2.0;
  CHECK(rover.distance_m() < 0.95 * rolled_m);
  CHECK(rover.distance_m() > 0.2 * rolled_m);
  DOUBLES_EQUAL(1.0 - rover.step_slip().forward, rover.distance_m() / rolled_m, 0.02);
}

TEST(SimRover, TurnsInPlaceUnderRotateWithSlip) {
  // GIVEN flat sand and the default slip
  const World world(flat_config());
  RoverConfig rc;
  rc.start = geometry::Pose2{4.0, 2.2, 0.0};
  Rover rover(world, rc, SlipConfig{});
  double wheel_says_rad = 0.0;
  double truth_rad = 0.0;
  // WHEN it makes twenty 10-degree turns to the left, ended by the encoders
  for (int k = 0; k < 20; ++k) {
    const double before = rover.true_pose2().theta_rad;
    const hal::EncoderSample e0 = rover.encoders();
    run_step(rover, StepKind::kTurnLeft, nullptr);
    const hal::EncoderSample e1 = rover.encoders();
    double dl = 0.0;
    double dr = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
      dl += (e1.counts[i] - e0.counts[i]) / 3.0;
      dr += (e1.counts[i + 3] - e0.counts[i + 3]) / 3.0;
    }
    wheel_says_rad += rc.wheel_radius_m * (dr - dl) * kTwoPi / rc.encoder_counts_per_rev /
                      (2.0 * rc.half_wheel_base_m);
    truth_rad += geometry::wrap_angle_rad(rover.true_pose2().theta_rad - before);
  }
  // THEN the encoders say ~200 degrees and the body turned markedly less
  DOUBLES_EQUAL(20.0 * config::kTurnStepRad, wheel_says_rad, 0.05);
  CHECK(truth_rad < 0.9 * wheel_says_rad);
  CHECK(truth_rad > 0.4 * wheel_says_rad);
  LONGS_EQUAL(20, rover.steps());  // a draw per period of motion between command changes
}

TEST(SimRover, SameSeedsSameCommandsSameMotion) {
  const World world(WorldConfig{});
  RoverConfig rc;
  rc.start = geometry::Pose2{1.0, 2.25, 0.0};
  Rover a(world, rc, SlipConfig{});
  Rover b(world, rc, SlipConfig{});
  SlipConfig other_seed;
  other_seed.seed = 99;
  Rover c(world, rc, other_seed);
  for (int k = 0; k < 6; ++k) {
    const StepKind kind = k % 3 == 2 ? StepKind::kTurnRight : StepKind::kForward;
    run_step(a, kind, nullptr);
    run_step(b, kind, nullptr);
    run_step(c, kind, nullptr);
  }
  DOUBLES_EQUAL(a.true_pose().x_m, b.true_pose().x_m, 0.0);
  DOUBLES_EQUAL(a.true_pose().y_m, b.true_pose().y_m, 0.0);
  DOUBLES_EQUAL(a.true_pose().theta_rad, b.true_pose().theta_rad, 0.0);
  DOUBLES_EQUAL(a.true_pose().roll_rad, b.true_pose().roll_rad, 0.0);
  CHECK(a.true_pose().x_m != c.true_pose().x_m);
}

TEST(SimRover, AttitudeFollowsTheGroundUnderTheWheels) {
  // GIVEN a wide rock under the rover's left wheels only (centre 20 cm left of the rover centre)
  WorldConfig wc = flat_config();
  wc.placed_rocks.push_back(Rock{5.0, 2.2, 0.35, 0.10});
  const World world(wc);
  RoverConfig rc;
  rc.start = geometry::Pose2{5.0, 2.0, 0.0};
  const Rover rover(world, rc, SlipConfig::none());
  const Pose3& p = rover.true_pose();
  // THEN the left side is up: roll > 0 (right side down), hardly any pitch, the body raised
  CHECK(p.roll_rad > 0.1);
  CHECK(std::fabs(p.pitch_rad) < 0.1);
  CHECK(p.z_m > 0.02);
  // AND the rover frame's left axis points up in the world
  const Eigen::Vector3d left_w = rover.world_from_rover().linear() * Eigen::Vector3d::UnitY();
  CHECK(left_w.z() > 0.1);
  // AND facing the other way (rock now on the right) the roll changes sign
  RoverConfig turned = rc;
  turned.start = geometry::Pose2{5.0, 2.0, 3.141592653589793};
  const Rover flipped(world, turned, SlipConfig::none());
  DOUBLES_EQUAL(-p.roll_rad, flipped.true_pose().roll_rad, 0.05);
}

TEST(SimRover, NoseUpOnAnUphillIsNegativePitch) {
  // GIVEN a wide low rock under the front wheels
  WorldConfig wc = flat_config();
  wc.placed_rocks.push_back(Rock{5.25, 2.0, 0.33, 0.06});
  const World world(wc);
  RoverConfig rc;
  rc.start = geometry::Pose2{5.0, 2.0, 0.0};
  const Rover rover(world, rc, SlipConfig::none());
  // THEN the nose is up: pitch < 0 (pitch > 0 is nose down), the forward axis rises
  CHECK(rover.true_pose().pitch_rad < -0.02);
  CHECK((rover.world_from_rover().linear() * Eigen::Vector3d::UnitX()).z() > 0.02);
}

TEST(SimRover, WallsStopTheRoverAndTallRocksAreCountedAsCollisions) {
  // GIVEN a rover 0.5 m from the +X wall, facing it
  WorldConfig wc = flat_config();
  wc.placed_rocks.push_back(Rock{3.0, 2.0, 0.10, 0.15});
  const World world(wc);
  RoverConfig rc;
  rc.start = geometry::Pose2{8.6, 3.5, 0.0};
  Rover rover(world, rc, SlipConfig::none());
  // WHEN it drives forward for 10 s
  rover.set_drive(hal::Side::kLeft, hal::Drive::kForward);
  rover.set_drive(hal::Side::kRight, hal::Drive::kForward);
  rover.advance(10.0);
  // THEN its front stops at the wall
  CHECK(rover.true_pose().x_m + rc.half_length_m <= 9.1);
  CHECK(rover.true_pose().x_m + rc.half_length_m > 9.09);
  LONGS_EQUAL(1, rover.wall_contacts());
  // GIVEN another rover that drives through the tall rock
  RoverConfig rc2;
  rc2.start = geometry::Pose2{2.0, 2.0, 0.0};
  Rover second(world, rc2, SlipConfig::none());
  second.set_drive(hal::Side::kLeft, hal::Drive::kForward);
  second.set_drive(hal::Side::kRight, hal::Drive::kForward);
  second.advance(20.0);
  // THEN one collision is counted (the rover is not stopped by rocks)
  LONGS_EQUAL(1, second.rock_collisions());
  CHECK_FALSE(second.colliding());
  CHECK(second.true_pose().x_m > 3.5);
}

TEST(SimRover, DefaultSlipMakesDeadReckoningDriftLikeThePaper) {
  // GIVEN ten default pits and the default slip
  double mean_sum_m = 0.0;
  for (int seed = 1; seed <= 10; ++seed) {
    WorldConfig wc;
    wc.seed = static_cast<std::uint64_t>(seed);
    wc.keep_clear.push_back(KeepClear{1.0, 2.25, 0.6});
    const World world(wc);
    RoverConfig rc;
    rc.start = geometry::Pose2{1.0, 2.25, 0.0};
    SlipConfig sc;
    sc.seed = 1000 + static_cast<std::uint64_t>(seed);
    Rover rover(world, rc, sc);
    // WHEN the rover roams 80 reactive steps
    const RoamResult r = scripted_roam(rover, 80, 0.7, 2000 + static_cast<std::uint64_t>(seed));
    mean_sum_m += r.dr_mean_error_m;
  }
  // THEN dead reckoning's mean error is about the paper's 1.34 m (bench-sim-check --slip
  // measured 1.386 m over 30 seeds; over these 10 it must stay within 1.0 .. 2.0 m)
  const double mean_m = mean_sum_m / 10.0;
  CHECK(mean_m > 1.0);
  CHECK(mean_m < 2.0);
}

TEST(SimRover, AStalledSideDoesNotTurnForItsTimeThenTurnsAgain) {
  // GIVEN a rover on flat ground, no slip, driving forward, its left side stalled for 1 s
  const World world(flat_config());
  RoverConfig rc;
  rc.start = geometry::Pose2{3.0, 2.0, 0.0};
  Rover rover(world, rc, SlipConfig::none());
  rover.set_drive(hal::Side::kLeft, hal::Drive::kForward);
  rover.set_drive(hal::Side::kRight, hal::Drive::kForward);
  rover.stall_side(hal::Side::kLeft, 1.0);
  const hal::EncoderSample start = rover.encoders();
  // WHEN 1 s passes
  rover.advance(1.0);
  const hal::EncoderSample stalled = rover.encoders();
  // THEN the left wheels did not turn, the right ones did, and the body turned left (a pivot
  // about the blocked side) instead of driving straight
  for (std::size_t i = 0; i < hal::kWheelsPerSide; ++i) {
    LONGS_EQUAL(start.counts[i], stalled.counts[i]);
    CHECK(stalled.counts[3 + i] - start.counts[3 + i] > 200);
  }
  CHECK(rover.true_pose().theta_rad > 0.1);
  DOUBLES_EQUAL(0.0, rover.stall_left_s(hal::Side::kLeft), 1e-9);
  // AND afterwards the left side turns again
  rover.advance(0.5);
  CHECK(rover.encoders().counts[0] - stalled.counts[0] > 100);
}

TEST(SimRover, ASlideMovesTheTruePoseInTheRoverFrameUnseenByTheEncoders) {
  const World world(flat_config());
  RoverConfig rc;
  rc.start = geometry::Pose2{3.0, 2.0, 1.5707963267948966};  // facing +Y
  Rover rover(world, rc, SlipConfig::none());
  const hal::EncoderSample before = rover.encoders();
  // WHEN it slides 0.25 m to its left and turns 0.15 rad
  DOUBLES_EQUAL(1.0, rover.slide(0.0, 0.25, 0.15), 0.0);
  // THEN to its left is -X in the world; the heading turned; the encoders saw nothing
  DOUBLES_EQUAL(2.75, rover.true_pose().x_m, 1e-12);
  DOUBLES_EQUAL(2.0, rover.true_pose().y_m, 1e-12);
  DOUBLES_EQUAL(1.5707963267948966 + 0.15, rover.true_pose().theta_rad, 1e-12);
  for (std::size_t i = 0; i < hal::kWheelCount; ++i) {
    LONGS_EQUAL(before.counts[i], rover.encoders().counts[i]);
  }
  DOUBLES_EQUAL(0.25, rover.distance_m(), 1e-12);
}

TEST(SimRover, ASlideIsClippedAtAWallAndPassesThroughRocks) {
  // GIVEN a rover 0.4 m from the +X wall (its front 0.1 m from it), facing it, and a tall rock
  // 1 m behind another rover
  WorldConfig wc = flat_config();
  wc.placed_rocks.push_back(Rock{2.0, 2.0, 0.10, 0.15});
  const World world(wc);
  RoverConfig rc;
  rc.start = geometry::Pose2{8.7, 3.0, 0.0};
  Rover rover(world, rc, SlipConfig::none());
  // WHEN it slides 0.5 m forward THEN the slide stops at the wall, in 1/64 parts, and counts
  const double made = rover.slide(0.5, 0.0, 0.0);
  CHECK(made > 0.0 && made < 1.0);
  CHECK(rover.true_pose().x_m + rc.half_length_m <= 9.1);
  CHECK(rover.true_pose().x_m + rc.half_length_m > 9.1 - 0.5 / 64.0);
  LONGS_EQUAL(1, rover.wall_contacts());
  // AND a slide into the wall from there is refused
  const double x = rover.true_pose().x_m;
  DOUBLES_EQUAL(0.0, rover.slide(0.5, 0.0, 0.0), 0.0);
  DOUBLES_EQUAL(x, rover.true_pose().x_m, 0.0);
  LONGS_EQUAL(2, rover.wall_contacts());
  // AND a slide onto a tall rock is made and counted as a collision
  RoverConfig rc2;
  rc2.start = geometry::Pose2{3.0, 2.0, 0.0};
  Rover second(world, rc2, SlipConfig::none());
  DOUBLES_EQUAL(1.0, second.slide(-1.0, 0.0, 0.0), 0.0);
  LONGS_EQUAL(1, second.rock_collisions());
  CHECK(second.colliding());
}
