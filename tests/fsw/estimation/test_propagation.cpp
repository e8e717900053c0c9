#include <cmath>
#include <limits>

#include "estimation_test_support.hpp"
#include "fsw/estimation/estimator.hpp"
#include "fsw/events/events.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::estimation;

namespace {

constexpr double kR = 0.065;  // wheel radius of the tests
constexpr double kB = 0.20;   // half wheel base of the tests

FilterConfig test_config(const geometry::Pose2& start) {
  FilterConfig c = default_filter_config();
  c.wheel_radius_m = kR;
  c.half_base_m = kB;
  c.q_per_psi = Vector3(1e-3, 2e-3, 3e-3);
  c.initial_pose = start;
  return c;
}

void check_pose(const geometry::Pose2& expected, const geometry::Pose2& actual, double tol) {
  DOUBLES_EQUAL(expected.x_m, actual.x_m, tol);
  DOUBLES_EQUAL(expected.y_m, actual.y_m, tol);
  DOUBLES_EQUAL(0.0, geometry::wrap_angle_rad(expected.theta_rad - actual.theta_rad), tol);
}

double max_abs_diff(const Matrix3& a, const Matrix3& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_GROUP(EstimatorPropagation){void setup() override{events::log().clear();
}
}
;

TEST(EstimatorPropagation, StraightDriveMatchesClosedFormPoseAndCovariance) {
  // GIVEN a rover at (1, 2) heading 0.3 rad with P0 = 0
  const double theta = 0.3;
  Estimator e;
  CHECK(e.configure(test_config({1.0, 2.0, theta})));
  // WHEN both sides turn 12 rad forward
  const double psi = 12.0;
  e.propagate(psi, psi);
  // THEN it moved R psi along its heading, and P is the closed-form integral of eq. (13):
  // Phi(S, s) = [1 0 -(S-s) R sin; 0 1 (S-s) R cos; 0 0 1], integrated against Q.
  check_pose({1.0 + kR * psi * std::cos(theta), 2.0 + kR * psi * std::sin(theta), theta}, e.state(),
             1e-12);
  const double qx = 1e-3, qy = 2e-3, qt = 3e-3;
  const double sn = std::sin(theta), cs = std::cos(theta);
  const double s3 = psi * psi * psi / 3.0, s2 = psi * psi / 2.0;
  Matrix3 expected;
  expected << qx * psi + qt * kR * kR * sn * sn * s3, -qt * kR * kR * sn * cs * s3,
      -qt * kR * sn * s2, -qt * kR * kR * sn * cs * s3, qy * psi + qt * kR * kR * cs * cs * s3,
      qt * kR * cs * s2, -qt * kR * sn * s2, qt * kR * cs * s2, qt * psi;
  CHECK(max_abs_diff(expected, e.covariance()) < 1e-14);
  check_pose(e.state(), e.dead_reckoning(), 1e-12);
}

TEST(EstimatorPropagation, BackwardDriveMovesBackAndStillAddsNoise) {
  // GIVEN a rover heading 0.3 rad  WHEN both sides turn 12 rad backwards
  const double theta = 0.3;
  Estimator e;
  CHECK(e.configure(test_config({0.0, 0.0, theta})));
  const double psi = 12.0;
  e.propagate(-psi, -psi);
  // THEN it moved back along its heading, and the noise grew with |dpsi|: the variances are those
  // of the forward drive, the position-heading correlations change sign
  check_pose({-kR * psi * std::cos(theta), -kR * psi * std::sin(theta), theta}, e.state(), 1e-12);
  const double qx = 1e-3, qt = 3e-3;
  const double sn = std::sin(theta), cs = std::cos(theta);
  DOUBLES_EQUAL(qx * psi + qt * kR * kR * sn * sn * psi * psi * psi / 3.0, e.covariance()(0, 0),
                1e-14);
  DOUBLES_EQUAL(qt * psi, e.covariance()(2, 2), 1e-15);
  DOUBLES_EQUAL(qt * kR * sn * psi * psi / 2.0, e.covariance()(0, 2), 1e-15);
  DOUBLES_EQUAL(-qt * kR * cs * psi * psi / 2.0, e.covariance()(1, 2), 1e-15);
  // WHEN it drives forward again by as much  THEN it is back, with more variance, not less
  const double trace_back = e.covariance().trace();
  e.propagate(psi, psi);
  check_pose({0.0, 0.0, theta}, e.state(), 1e-12);
  CHECK(e.covariance().trace() > trace_back);
}

TEST(EstimatorPropagation, ArcMatchesCircleGeometry) {
  // GIVEN sides turning the same way at different rates (u = 0.2)
  const geometry::Pose2 start{0.5, -1.0, -2.0};
  Estimator e;
  CHECK(e.configure(test_config(start)));
  // WHEN driven in one call
  e.propagate(8.0, 12.0);
  // THEN the pose is on the circle of radius B / u about the centre left of the start
  const double psi = 10.0, u = 0.2;
  const double radius = kB / u;
  const double dtheta = kR / kB * u * psi;
  const double cx = start.x_m - radius * std::sin(start.theta_rad);
  const double cy = start.y_m + radius * std::cos(start.theta_rad);
  const geometry::Pose2 expected{cx + radius * std::sin(start.theta_rad + dtheta),
                                 cy - radius * std::cos(start.theta_rad + dtheta),
                                 start.theta_rad + dtheta};
  check_pose(expected, e.state(), 1e-12);
  check_pose(expected, test::true_motion(start, 8.0, 12.0, kR, kB), 1e-12);
  check_pose(expected, e.dead_reckoning(), 1e-12);
}

TEST(EstimatorPropagation, PivotAboutOneStoppedSide) {
  // GIVEN the left side stopped and the right side turning (u = 1)
  Estimator e;
  CHECK(e.configure(test_config({0.0, 0.0, 0.0})));
  e.propagate(0.0, 4.0);
  // THEN the rover pivots about the left wheels: radius B, heading change R * 4 / (2B)
  const double dtheta = kR * 4.0 / (2.0 * kB);
  check_pose({kB * std::sin(dtheta), kB - kB * std::cos(dtheta), dtheta}, e.state(), 1e-12);
}

TEST(EstimatorPropagation, TurnInPlaceRotatesOnlyAndAddsQPerPsi) {
  // GIVEN a rover with P0  WHEN the sides turn 2 rad in opposite ways (left back, right forward)
  FilterConfig c = test_config({3.0, 4.0, 0.1});
  c.p0_diag = Vector3(0.5, 0.25, 0.125);
  Estimator e;
  CHECK(e.configure(c));
  e.propagate(-2.0, 2.0);
  // THEN eqs. (11)-(12): psi = 2, theta += (R/B) psi, no translation; F = 0 so P = P0 + Q psi
  check_pose({3.0, 4.0, 0.1 + kR / kB * 2.0}, e.state(), 1e-15);
  Matrix3 expected = Matrix3::Zero();
  expected.diagonal() = Vector3(0.5 + 2e-3, 0.25 + 4e-3, 0.125 + 6e-3);
  CHECK(max_abs_diff(expected, e.covariance()) < 1e-15);
  // WHEN it turns back clockwise  THEN the heading returns and the noise still grows
  e.propagate(2.0, -2.0);
  check_pose({3.0, 4.0, 0.1}, e.state(), 1e-15);
  DOUBLES_EQUAL(0.125 + 12e-3, e.covariance()(2, 2), 1e-15);
}

TEST(EstimatorPropagation, TurnsInPlaceCanHaveTheirOwnProcessNoise) {
  // GIVEN turns in place with their own Q, ten times the drive's in heading
  FilterConfig c = test_config({0.0, 0.0, 0.0});
  c.turn_noise_separate = true;
  c.q_turn_per_psi = Vector3(1e-4, 1e-4, 3e-2);
  Estimator e;
  CHECK(e.configure(c));
  // WHEN it turns in place by psi = 2  THEN P grows by the turn's Q times psi
  e.propagate(-2.0, 2.0);
  Matrix3 expected = Matrix3::Zero();
  expected.diagonal() = Vector3(2e-4, 2e-4, 6e-2);
  CHECK(max_abs_diff(expected, e.covariance()) < 1e-15);
  // WHEN it then drives  THEN the heading noise grows by the drive's Q (3e-3 per psi)
  e.propagate(1.0, 1.0);
  DOUBLES_EQUAL(6e-2 + 3e-3, e.covariance()(2, 2), 1e-12);
  // and without the switch the same turn adds the drive's Q
  c.turn_noise_separate = false;
  CHECK(e.configure(c));
  e.propagate(-2.0, 2.0);
  DOUBLES_EQUAL(6e-3, e.covariance()(2, 2), 1e-15);
}

TEST(EstimatorPropagation, MeanSlipIsTakenOutOfThePredictionNotOutOfDeadReckoning) {
  // GIVEN a terrain where drives lose 30 % and veer 0.1 rad/m, and turns in place lose 50 %
  FilterConfig c = test_config({0.0, 0.0, 0.0});
  c.drive_slip = 0.3;
  c.veer_rad_per_m = 0.1;
  c.turn_slip = 0.5;
  Estimator e;
  CHECK(e.configure(c));
  // WHEN the sides turn 2 rad in opposite ways  THEN the filter turns half of what the wheels
  // say, dead reckoning all of it, and the noise grows by Q psi as without slip
  e.propagate(-2.0, 2.0);
  DOUBLES_EQUAL(0.5 * kR / kB * 2.0, e.state().theta_rad, 1e-15);
  DOUBLES_EQUAL(kR / kB * 2.0, e.dead_reckoning().theta_rad, 1e-15);
  DOUBLES_EQUAL(6e-3, e.covariance()(2, 2), 1e-15);
  // WHEN it then drives straight for 1 rad of wheel rotation (kR metres)
  CHECK(e.configure(c));
  e.propagate(1.0, 1.0);
  // THEN the filter travels 0.7 kR on an arc that turns 0.1 rad/m of it; dead reckoning kR ahead
  const double s_m = 0.7 * kR;
  const double turn_rad = 0.1 * s_m;
  DOUBLES_EQUAL(turn_rad, e.state().theta_rad, 1e-15);
  DOUBLES_EQUAL(s_m * std::sin(turn_rad) / turn_rad, e.state().x_m, 1e-12);
  DOUBLES_EQUAL(s_m * (1.0 - std::cos(turn_rad)) / turn_rad, e.state().y_m, 1e-12);
  check_pose({kR, 0.0, 0.0}, e.dead_reckoning(), 1e-15);
}

TEST(EstimatorPropagation, UnequalOppositeSidesAreATurnInPlace) {
  // GIVEN sides turning opposite ways by different amounts  THEN eq. (11): psi = (dr - dl) / 2
  // and no translation (the net rotation is skid)
  Estimator e;
  CHECK(e.configure(test_config({0.0, 0.0, 0.0})));
  e.propagate(-1.0, 2.0);
  check_pose({0.0, 0.0, kR / kB * 1.5}, e.state(), 1e-15);
  DOUBLES_EQUAL(3e-3 * 1.5, e.covariance()(2, 2), 1e-15);
}

TEST(EstimatorPropagation, HeadingStaysWrapped) {
  // GIVEN a rover heading just under pi  WHEN it turns left by 0.5 rad  THEN theta wraps to -pi..
  Estimator e;
  CHECK(e.configure(test_config({0.0, 0.0, geometry::kPi - 0.1})));
  const double dpsi = 0.5 * kB / kR;
  e.propagate(-dpsi, dpsi);
  DOUBLES_EQUAL(-geometry::kPi + 0.4, e.state().theta_rad, 1e-12);
  DOUBLES_EQUAL(-geometry::kPi + 0.4, e.dead_reckoning().theta_rad, 1e-12);
}

TEST(EstimatorPropagation, ResultDoesNotDependOnHowTheStepIsCut) {
  // GIVEN the same arc driven in one call and in 1000 calls of a thousandth each
  FilterConfig c = test_config({0.0, 0.0, 0.7});
  c.q_per_psi = Vector3(0.01, 0.01, 0.01);  // P of order 1, so 1e-6 is a tight bound
  Estimator whole, pieces;
  CHECK(whole.configure(c));
  CHECK(pieces.configure(c));
  whole.propagate(20.0, 40.0);
  for (int i = 0; i < 1000; ++i) {
    pieces.propagate(0.02, 0.04);
  }
  // THEN state and covariance agree
  check_pose(whole.state(), pieces.state(), 1e-10);
  CHECK(whole.covariance()(0, 0) > 0.1);
  CHECK(max_abs_diff(whole.covariance(), pieces.covariance()) < 1e-6);
}

TEST(EstimatorPropagation, HalvingTheSubstepChangesNothingAbove1e6) {
  // GIVEN a long arc and a turn in place, integrated with substeps s and s/2 (and s/1000)
  FilterConfig c = test_config({0.0, 0.0, -0.4});
  c.q_per_psi = Vector3(0.01, 0.01, 0.01);
  Estimator coarse, half, fine;
  CHECK(coarse.configure(c));
  c.max_substep_psi_rad *= 0.5;
  CHECK(half.configure(c));
  c.max_substep_psi_rad *= 0.002;
  CHECK(fine.configure(c));
  for (Estimator* e : {&coarse, &half, &fine}) {
    e->propagate(-1.0, 1.5);
    e->propagate(0.3, 0.3);  // shorter than one substep: one substep in every case
    e->propagate(0.0, 0.01);
    e->propagate(3.0, 1.0);  // 2 rad of psi: 4, 8 and 64 (the cap) substeps
  }
  // THEN the covariance differs by less than 1e-6 (it is of order 0.01 to 0.1)
  CHECK(coarse.counters().substeps < half.counters().substeps);
  CHECK(half.covariance()(2, 2) > 0.01);
  CHECK(max_abs_diff(coarse.covariance(), half.covariance()) < 1e-6);
  CHECK(max_abs_diff(half.covariance(), fine.covariance()) < 1e-6);
  check_pose(coarse.state(), fine.state(), 1e-12);
}

TEST(EstimatorPropagation, ZeroMotionChangesNothing) {
  Estimator e;
  CHECK(e.configure(test_config({1.0, 1.0, 1.0})));
  e.propagate(0.0, 0.0);
  // THEN nothing moved and no noise was added
  DOUBLES_EQUAL(0.0, e.covariance().trace(), 0.0);
  LONGS_EQUAL(0, e.counters().propagations);
}

TEST(EstimatorPropagation, BadWheelInputIsIgnoredCountedAndRaised) {
  // GIVEN a configured filter  WHEN a wheel rotation is NaN, infinite or absurdly large
  Estimator e;
  CHECK(e.configure(test_config({0.0, 0.0, 0.0})));
  e.propagate(std::numeric_limits<double>::quiet_NaN(), 1.0);
  e.propagate(1.0, std::numeric_limits<double>::infinity());
  e.propagate(1.0e6, 1.0e6);
  // THEN the state is unchanged, and each was counted and raised
  check_pose({0.0, 0.0, 0.0}, e.state(), 0.0);
  DOUBLES_EQUAL(0.0, e.covariance().trace(), 0.0);
  LONGS_EQUAL(3, e.counters().bad_wheel_inputs);
  LONGS_EQUAL(3, events::log().count_of(kEventBadWheelInput));
}
