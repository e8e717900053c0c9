// The closed-form step of eq. (6) and the rotation helpers.
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "fsw/registration/rigid_motion.hpp"

// CppUTest last: its leak-detector macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav::registration;

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// Solves from pairs (x, R x + T) and checks that R and T come back to `tolerance`.
void check_recovers(const std::vector<Eigen::Vector3d>& xs, const Eigen::Matrix3d& r,
                    const Eigen::Vector3d& t, double tolerance) {
  RigidMotionAccumulator pairs;
  pairs.reset(Eigen::Vector3d(0.3, -0.2, 0.1), Eigen::Vector3d(-1.0, 2.0, 0.5));
  for (const Eigen::Vector3d& x : xs) {
    pairs.add(x, r * x + t);
  }
  Eigen::Matrix3d r_got;
  Eigen::Vector3d t_got;
  CHECK_TRUE(pairs.solve(&r_got, &t_got) == SolveStatus::kOk);
  CHECK_TRUE((r_got - r).cwiseAbs().maxCoeff() < tolerance);
  CHECK_TRUE((t_got - t).cwiseAbs().maxCoeff() < tolerance);
  DOUBLES_EQUAL(1.0, r_got.determinant(), 1e-12);
}

}  // namespace

TEST_GROUP(RigidMotion){};

TEST(RigidMotion, RecoversAKnownTransformExactlyFromNoiselessPairs) {
  // GIVEN random rotations (any angle) and translations, and noiseless pairs
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d r = random_rotation(rng);
    const Eigen::Vector3d t(u(rng), u(rng), u(rng));
    std::vector<Eigen::Vector3d> xs;
    for (int i = 0; i < 40; ++i) {
      xs.emplace_back(u(rng), u(rng), u(rng));
    }
    // THEN the closed form returns them to rounding error
    check_recovers(xs, r, t, 1e-12);
  }
}

TEST(RigidMotion, PlanarPairsGiveARotationNotAReflection) {
  // GIVEN points on a plane (the SVD's third direction is free: a naive solution may reflect)
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d r = random_rotation(rng);
    const Eigen::Vector3d t(u(rng), u(rng), u(rng));
    std::vector<Eigen::Vector3d> xs;
    for (int i = 0; i < 30; ++i) {
      xs.emplace_back(u(rng), u(rng), 0.0);
    }
    // THEN R is the true rotation with det +1
    check_recovers(xs, r, t, 1e-10);
  }
  // AND three points (the least that determine a motion) suffice
  check_recovers({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)},
                 Eigen::Matrix3d(Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, 2, 3).normalized())),
                 Eigen::Vector3d(0.1, 0.2, 0.3), 1e-12);
}

TEST(RigidMotion, ReportsTooFewAndDegeneratePairs) {
  RigidMotionAccumulator pairs;
  pairs.reset(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  // GIVEN two pairs  THEN too few
  pairs.add(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0));
  pairs.add(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(2, 0, 0));
  CHECK_TRUE(pairs.solve(&r, &t) == SolveStatus::kTooFewPairs);
  // GIVEN collinear pairs  THEN the rotation about the line is undetermined
  for (int i = 2; i < 10; ++i) {
    pairs.add(Eigen::Vector3d(i, 0, 0), Eigen::Vector3d(i + 1, 0, 0));
  }
  CHECK_TRUE(pairs.solve(&r, &t) == SolveStatus::kDegenerate);
  // GIVEN coincident pairs  THEN degenerate too; R and T untouched
  pairs.reset(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  for (int i = 0; i < 5; ++i) {
    pairs.add(Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(2, 2, 2));
  }
  CHECK_TRUE(pairs.solve(&r, &t) == SolveStatus::kDegenerate);
  CHECK_TRUE(r.isIdentity(0.0) && t.isZero(0.0));
  LONGS_EQUAL(5, pairs.count());
}

TEST(RigidMotion, RotationAngleAndYaw) {
  // GIVEN rotations about z  THEN the angle and the yaw are theirs, signed CCW
  for (const double a : {0.0, 1e-7, 0.1, -0.26, 3.0}) {
    const Eigen::Matrix3d r(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
    DOUBLES_EQUAL(std::fabs(a), rotation_angle_rad(r), 1e-12);
    DOUBLES_EQUAL(a, yaw_rad(r), 1e-12);
  }
  // GIVEN a heading change with 2 degrees of roll and pitch left over (rover on a slope)
  const double yaw = 0.2;
  const Eigen::Matrix3d tilted(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(2.0 * kPi / 180.0, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(-2.0 * kPi / 180.0, Eigen::Vector3d::UnitX()));
  // THEN the yaw stays within 0.001 rad of the heading change
  DOUBLES_EQUAL(yaw, yaw_rad(tilted), 1e-3);
  // AND rotations are told from non-rotations
  CHECK_TRUE(is_rotation(tilted, 1e-9));
  CHECK_FALSE(is_rotation(-tilted, 1e-6));
  CHECK_FALSE(is_rotation(1.01 * tilted, 1e-6));
  Eigen::Matrix3d nan = tilted;
  nan(1, 2) = std::nan("");
  CHECK_FALSE(is_rotation(nan, 1e-6));
}
