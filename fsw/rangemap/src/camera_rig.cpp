#include "fsw/rangemap/camera_rig.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "fsw/config/rangemap_config.hpp"
#include "platform/assert.hpp"

namespace rovernav::rangemap {

CameraRigConfig default_camera_rig_config(const camera::Cahvor& left, const camera::Cahvor& right) {
  return CameraRigConfig{left,
                         right,
                         config::kMinRangeM,
                         config::kMaxRangeM,
                         config::kEpipolarRowBandPx,
                         config::kEpipolarColBandPx,
                         config::kMaxRayGapM};
}

bool CameraRig::configure(const CameraRigConfig& config) {
  configured_ = false;
  if (!camera::stereo_pair_valid(config.left, config.right) || !std::isfinite(config.min_range_m) ||
      !std::isfinite(config.max_range_m) || !(config.min_range_m > 0.0) ||
      !(config.max_range_m > config.min_range_m) || !(config.max_ray_gap_m > 0.0)) {
    return false;
  }
  const Eigen::Matrix3d f = camera::fundamental_matrix(config.left, config.right);
  if (!f.allFinite() || f.norm() == 0.0) {
    return false;
  }
  config_ = config;
  fundamental_ = f;
  configured_ = true;
  return true;
}

bool CameraRig::region(const camera::Cahvor& from, const camera::Cahvor& to,
                       const Eigen::Vector3d& line, const Eigen::Vector2d& px,
                       stereo::SearchRegion* region) const {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;
  if (!camera::unproject(from, px, &origin, &direction)) {
    return false;
  }
  // Ranges are measured from the left camera; for the way back the right ray's distances
  // stand in for them (they differ by at most the baseline).
  Eigen::Vector2d near_px;
  Eigen::Vector2d far_px;
  if (!camera::project(to, origin + config_.min_range_m * direction, &near_px) ||
      !camera::project(to, origin + config_.max_range_m * direction, &far_px)) {
    return false;
  }
  if (!(line.x() * line.x() + line.y() * line.y() > 0.0)) {
    return false;
  }
  *region = stereo::region_on_line(line, near_px, far_px, config_.row_band_px, config_.col_band_px);
  return true;
}

bool CameraRig::right_region(const Eigen::Vector2d& left_px, stereo::SearchRegion* out) const {
  RN_ASSERT(configured_);
  return region(config_.left, config_.right, fundamental_ * left_px.homogeneous(), left_px, out);
}

bool CameraRig::left_region(const Eigen::Vector2d& right_px, stereo::SearchRegion* out) const {
  RN_ASSERT(configured_);
  return region(config_.right, config_.left, fundamental_.transpose() * right_px.homogeneous(),
                right_px, out);
}

bool CameraRig::triangulate(const Eigen::Vector2d& left_px, const Eigen::Vector2d& right_px,
                            Eigen::Vector3d* point_m, double* range_m) const {
  RN_ASSERT(configured_);
  double gap_m = 0.0;
  if (!camera::triangulate(config_.left, config_.right, left_px, right_px, point_m, &gap_m) ||
      !(gap_m <= config_.max_ray_gap_m)) {
    return false;
  }
  *range_m = (*point_m - config_.left.c).norm();
  return true;
}

}  // namespace rovernav::rangemap
