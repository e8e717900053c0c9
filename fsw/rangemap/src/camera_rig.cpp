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
  config_ = config;
  left_fold_tau_ = camera::fold_limit_tau(config.left);
  right_fold_tau_ = camera::fold_limit_tau(config.right);
  configured_ = true;
  return true;
}

bool CameraRig::region(const camera::Cahvor& from, double from_fold_tau, const camera::Cahvor& to,
                       double to_fold_tau, const Eigen::Vector2d& px,
                       stereo::SearchRegion* region) const {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;
  if (!camera::unproject(from, from_fold_tau, px, &origin, &direction)) {
    return false;
  }
  // The ray's points between the range bounds, evenly in inverse range (so evenly in
  // disparity), projected through the other camera's lens: the epipolar curve. Ranges are
  // measured from the left camera; for the way back the right ray's distances stand in for them
  // (they differ by at most the baseline).
  constexpr std::size_t kLast = config::kEpipolarCurveVertices - 1;
  const double inv_near = 1.0 / config_.min_range_m;
  const double inv_far = 1.0 / config_.max_range_m;
  for (std::size_t k = 0; k <= kLast; ++k) {
    const double inv_range = inv_near + (inv_far - inv_near) * static_cast<double>(k) / kLast;
    if (!camera::project(to, to_fold_tau, origin + direction / inv_range, &region->vertex_px[k])) {
      return false;
    }
  }
  region->vertex_count = config::kEpipolarCurveVertices;
  region->row_band_px = config_.row_band_px;
  region->col_band_px = config_.col_band_px;
  return true;
}

bool CameraRig::right_region(const Eigen::Vector2d& left_px, stereo::SearchRegion* out) const {
  RN_ASSERT(configured_);
  return region(config_.left, left_fold_tau_, config_.right, right_fold_tau_, left_px, out);
}

bool CameraRig::left_region(const Eigen::Vector2d& right_px, stereo::SearchRegion* out) const {
  RN_ASSERT(configured_);
  return region(config_.right, right_fold_tau_, config_.left, left_fold_tau_, right_px, out);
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
