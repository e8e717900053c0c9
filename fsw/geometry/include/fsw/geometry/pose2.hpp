#pragma once
// Planar pose and angle helpers shared by estimation, planning, navigation and the bench.
#include <cmath>

namespace rovernav::geometry {

constexpr double kPi = 3.14159265358979323846;

//! A pose on the pit floor: position in metres and heading CCW from +X (world frame).
struct Pose2 {
  double x_m;
  double y_m;
  double theta_rad;
};

//! The angle wrapped into [-pi, pi).
inline double wrap_angle_rad(double angle_rad) {
  const double two_pi = 2.0 * kPi;
  double wrapped = std::fmod(angle_rad + kPi, two_pi);
  if (wrapped < 0.0) {
    wrapped += two_pi;
  }
  return wrapped - kPi;
}

//! `b` seen from `a`: the pose of b in a's frame (x forward, y left).
inline Pose2 relative_pose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta_rad);
  const double s = std::sin(a.theta_rad);
  const double dx = b.x_m - a.x_m;
  const double dy = b.y_m - a.y_m;
  return Pose2{c * dx + s * dy, -s * dx + c * dy, wrap_angle_rad(b.theta_rad - a.theta_rad)};
}

//! `a` moved by `delta` expressed in a's frame (the inverse of relative_pose).
inline Pose2 compose_pose(const Pose2& a, const Pose2& delta) {
  const double c = std::cos(a.theta_rad);
  const double s = std::sin(a.theta_rad);
  return Pose2{a.x_m + c * delta.x_m - s * delta.y_m, a.y_m + s * delta.x_m + c * delta.y_m,
               wrap_angle_rad(a.theta_rad + delta.theta_rad)};
}

}  // namespace rovernav::geometry
