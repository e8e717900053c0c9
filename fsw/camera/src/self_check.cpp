// Built-in test of the camera model on the target: text round trip, projection, unprojection
// and triangulation of one point in front of the pair.
#include "fsw/camera/cahvor.hpp"
#include "fsw/config/camera_config.hpp"

namespace rovernav::camera {

namespace {

bool same_model(const Cahvor& x, const Cahvor& y) {
  constexpr double kTol = 1e-9;
  return x.width_px == y.width_px && x.height_px == y.height_px && (x.c - y.c).norm() <= kTol &&
         (x.a - y.a).norm() <= kTol && (x.h - y.h).norm() <= kTol * x.h.norm() &&
         (x.v - y.v).norm() <= kTol * x.v.norm() && (x.o - y.o).norm() <= kTol &&
         (x.r - y.r).norm() <= kTol;
}

bool text_round_trip(const Cahvor& m) {
  char text[config::kCahvorTextCapacity];
  const std::size_t length = write_cahvor(m, text, sizeof(text));
  if (length == 0) {
    return false;
  }
  Cahvor back;
  std::uint32_t error_line = 0;
  return parse_cahvor(text, length, &back, &error_line) == ParseStatus::kOk && same_model(m, back);
}

}  // namespace

bool self_check(const Cahvor& left, const Cahvor& right) {
  constexpr double kTol = 1e-6;
  if (!stereo_pair_valid(left, right) || !text_round_trip(left) || !text_round_trip(right)) {
    return false;
  }
  // A point 2 m along the left axis, a little off it, is seen by both cameras of any sane pair.
  const Eigen::Vector3d point =
      left.c + 2.0 * left.a + 0.1 * (left.h - left.a.dot(left.h) * left.a).normalized();
  Eigen::Vector2d left_px;
  Eigen::Vector2d right_px;
  if (!project(left, point, &left_px) || !project(right, point, &right_px)) {
    return false;
  }
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;
  if (!unproject(left, left_px, &origin, &direction) ||
      (direction - (point - left.c).normalized()).norm() > kTol) {
    return false;
  }
  Eigen::Vector3d triangulated;
  double gap_m = 0.0;
  return triangulate(left, right, left_px, right_px, &triangulated, &gap_m) &&
         (triangulated - point).norm() <= kTol && gap_m <= kTol;
}

}  // namespace rovernav::camera
