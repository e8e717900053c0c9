#include <CppUTest/TestHarness.h>

#include "fsw/geometry/pose2.hpp"

using namespace rovernav::geometry;

TEST_GROUP(Pose2){};

TEST(Pose2, WrapsAnglesIntoHalfOpenPiInterval) {
  DOUBLES_EQUAL(0.0, wrap_angle_rad(2.0 * kPi), 1e-12);
  DOUBLES_EQUAL(-kPi, wrap_angle_rad(kPi), 1e-12);
  DOUBLES_EQUAL(kPi - 0.1, wrap_angle_rad(-kPi - 0.1), 1e-12);
  DOUBLES_EQUAL(0.5, wrap_angle_rad(0.5 + 6.0 * kPi), 1e-9);
}

TEST(Pose2, RelativeAndComposeAreInverses) {
  // GIVEN two poses  WHEN b is expressed in a's frame and a is moved by it  THEN b comes back
  const Pose2 a{1.0, -2.0, 0.7};
  const Pose2 b{-0.5, 3.0, -2.9};
  const Pose2 d = relative_pose(a, b);
  const Pose2 back = compose_pose(a, d);
  DOUBLES_EQUAL(b.x_m, back.x_m, 1e-12);
  DOUBLES_EQUAL(b.y_m, back.y_m, 1e-12);
  DOUBLES_EQUAL(b.theta_rad, back.theta_rad, 1e-12);
}

TEST(Pose2, RelativePoseIsInTheFirstPosesFrame) {
  // GIVEN a rover facing +Y  THEN a point 1 m further along +Y is 1 m straight ahead
  const Pose2 d = relative_pose(Pose2{0.0, 0.0, kPi / 2.0}, Pose2{0.0, 1.0, kPi / 2.0});
  DOUBLES_EQUAL(1.0, d.x_m, 1e-12);
  DOUBLES_EQUAL(0.0, d.y_m, 1e-12);
  DOUBLES_EQUAL(0.0, d.theta_rad, 1e-12);
}
