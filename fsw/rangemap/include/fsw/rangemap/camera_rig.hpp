#pragma once
// The calibrated stereo pair as the range map sees it: the search regions along the epipolar
// curve (the other camera's image of a pixel's ray, through the CAHVOR models) between the ranges
// of interest, and the triangulation of a match (section 2.1.3).
#include <cstdint>

#include <Eigen/Core>

#include "fsw/camera/cahvor.hpp"
#include "fsw/rangemap/triangulator.hpp"
#include "fsw/stereo/epipolar.hpp"

namespace rovernav::rangemap {

//! A calibrated pair and its search bounds.
struct CameraRigConfig {
  camera::Cahvor left;
  camera::Cahvor right;
  double min_range_m;         //!< nearest distance from the left camera searched, > 0
  double max_range_m;         //!< farthest, > min_range_m
  std::uint16_t row_band_px;  //!< rows searched either side of the epipolar curve
  std::uint16_t col_band_px;  //!< columns searched beyond each end
  double max_ray_gap_m;       //!< matches whose rays pass farther apart are not triangulated
};

//! The config for a pair with the flight defaults (ranges, bands, ray gap).
CameraRigConfig default_camera_rig_config(const camera::Cahvor& left, const camera::Cahvor& right);

//! Search geometry and triangulation of a calibrated pair.
class CameraRig final : public stereo::EpipolarGeometry, public Triangulator {
 public:
  CameraRig() = default;
  //! False (and unconfigured) unless the models form a valid pair and the bounds make sense.
  bool configure(const CameraRigConfig& config);
  //! The epipolar curve: the left ray's points between the range bounds projected into the right
  //! camera, widened by the bands; false when one does not project into it.
  bool right_region(const Eigen::Vector2d& left_px, stereo::SearchRegion* region) const override;
  //! The same from the right camera into the left one.
  bool left_region(const Eigen::Vector2d& right_px, stereo::SearchRegion* region) const override;
  //! Midpoint of the rays' closest approach; false when the rays miss by more than
  //! max_ray_gap_m or meet behind a camera. range_m is the distance from the left camera.
  bool triangulate(const Eigen::Vector2d& left_px, const Eigen::Vector2d& right_px,
                   Eigen::Vector3d* point_m, double* range_m) const override;
  //! The configuration in use.
  const CameraRigConfig& config() const { return config_; }

 private:
  bool region(const camera::Cahvor& from, double from_fold_tau, const camera::Cahvor& to,
              double to_fold_tau, const Eigen::Vector2d& px, stereo::SearchRegion* region) const;

  CameraRigConfig config_{};
  double left_fold_tau_ = 0.0;  //!< camera::fold_limit_tau() of each model, kept per pair
  double right_fold_tau_ = 0.0;
  bool configured_ = false;
};

}  // namespace rovernav::rangemap
