#pragma once
// A rectified synthetic stereo pair: a mildly textured background plane at one disparity and a
// strongly textured box (a rock) in front of it at a larger disparity, with a pinhole camera
// pair that triangulates its matches.
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "fsw/rangemap/triangulator.hpp"
#include "synthetic_texture.hpp"

namespace rovernav::test {

struct SceneBox {
  int x0, y0, x1, y1;  // in the left image
};

class SyntheticScene {
 public:
  SyntheticScene(int width, int height, double background_disparity, double rock_disparity,
                 SceneBox rock)
      : width_(width),
        height_(height),
        d_bg_(background_disparity),
        d_rock_(rock_disparity),
        rock_(rock),
        ground_tex_(21),
        rock_tex_(22) {
    left_.resize(static_cast<std::size_t>(width) * height);
    right_.resize(left_.size());
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        left_[index(x, y)] = SyntheticTexture::to_grey(sample(x, y, false));
        right_[index(x, y)] = SyntheticTexture::to_grey(sample(x, y, true));
      }
    }
  }
  const std::vector<std::uint8_t>& left() const { return left_; }
  const std::vector<std::uint8_t>& right() const { return right_; }
  bool on_rock(int x, int y) const {
    return x >= rock_.x0 && x < rock_.x1 && y >= rock_.y0 && y < rock_.y1;
  }
  double disparity_at(int x, int y) const { return on_rock(x, y) ? d_rock_ : d_bg_; }

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
  // Intensity of left pixel (x, y), or of right pixel (x, y) with the rock occluding.
  double sample(int x, int y, bool right) const {
    const double u_rock = right ? x + d_rock_ : x;
    if (u_rock >= rock_.x0 && u_rock < rock_.x1 && y >= rock_.y0 && y < rock_.y1) {
      return rock_tex_.at(u_rock, y);
    }
    const double u = right ? x + d_bg_ : x;
    return 128.0 + 0.12 * (ground_tex_.at(u, y) - 128.0);
  }
  int width_;
  int height_;
  double d_bg_;
  double d_rock_;
  SceneBox rock_;
  SyntheticTexture ground_tex_;
  SyntheticTexture rock_tex_;
  std::vector<std::uint8_t> left_;
  std::vector<std::uint8_t> right_;
};

//! A rectified pinhole pair: x right, y down, z forward, left camera at the origin.
class PinholeTriangulator final : public rangemap::Triangulator {
 public:
  PinholeTriangulator(double focal_px, double baseline_m, double cx_px, double cy_px)
      : f_(focal_px), b_(baseline_m), cx_(cx_px), cy_(cy_px) {}
  bool triangulate(const Eigen::Vector2d& left_px, const Eigen::Vector2d& right_px,
                   Eigen::Vector3d* point_m, double* range_m) const override {
    const double d = left_px.x() - right_px.x();
    if (d <= 0.0) {
      return false;
    }
    const double z = f_ * b_ / d;
    *point_m = Eigen::Vector3d((left_px.x() - cx_) * z / f_, (left_px.y() - cy_) * z / f_, z);
    *range_m = point_m->norm();
    return true;
  }

 private:
  double f_, b_, cx_, cy_;
};

}  // namespace rovernav::test
