#pragma once
// The simulated stereo pair: two cameras on the mast, described by CAHVOR models (fsw/camera) in
// the ROVER frame (x forward, y left, z up, origin on the ground under the rover centre). The
// defaults are the rover's nominal pair (fsw/config/camera_config.hpp): 10 cm baseline, centres
// 0.20 m forward and 0.50 m up, pitched 30 degrees down, 256 x 243, focal 73.9 px (a 120-degree
// pinhole field) with barrel distortion R = (0, -0.05, 0.003), which widens the distorted
// horizontal field to about 128 degrees.
#include <cstdint>

#include "fsw/camera/cahvor.hpp"
#include "host_sim/sim/renderer.hpp"

namespace rovernav::sim {

//! Mount and lens of the pair; the left camera is at +y.
struct StereoRigConfig {
  double mount_forward_m;  //!< x of both camera centres
  double mount_height_m;   //!< z of both camera centres
  double pitch_down_rad;   //!< optical axes below horizontal
  double baseline_m;       //!< distance between the centres (along y)
  double focal_px;         //!< fx = fy
  double r0;               //!< CAHVOR radial terms (tau = tan^2 of the angle off the axis)
  double r1;
  double r2;
  std::uint16_t width_px;
  std::uint16_t height_px;
  int ray_samples;  //!< rays per pixel side when rendering (1: one ray at the pixel centre)

  //! The nominal pair of fsw/config/camera_config.hpp, one ray per pixel.
  static StereoRigConfig nominal();
};

//! The pair's models and their precomputed rays.
class StereoRig {
 public:
  //! Builds both models with camera::cahvor_from_pinhole and unprojects every pixel once.
  explicit StereoRig(const StereoRigConfig& config);

  //! Left camera model (rover frame).
  const camera::Cahvor& left_model() const { return left_; }
  //! Right camera model (rover frame).
  const camera::Cahvor& right_model() const { return right_; }
  //! Rays of the left camera (rover frame), from camera::unproject.
  const CameraRays& left_rays() const { return left_rays_; }
  //! Rays of the right camera.
  const CameraRays& right_rays() const { return right_rays_; }
  //! The configuration.
  const StereoRigConfig& config() const { return config_; }

 private:
  StereoRigConfig config_;
  camera::Cahvor left_;
  camera::Cahvor right_;
  CameraRays left_rays_;
  CameraRays right_rays_;
};

}  // namespace rovernav::sim
