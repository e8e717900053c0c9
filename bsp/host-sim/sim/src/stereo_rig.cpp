#include "host_sim/sim/stereo_rig.hpp"

#include <cmath>

#include "fsw/config/camera_config.hpp"

namespace rovernav::sim {

namespace {

camera::Cahvor make_model(const StereoRigConfig& c, double y_m) {
  const double cp = std::cos(c.pitch_down_rad);
  const double sp = std::sin(c.pitch_down_rad);
  camera::PinholeSpec spec{};
  spec.centre_m = Eigen::Vector3d(c.mount_forward_m, y_m, c.mount_height_m);
  spec.axis = Eigen::Vector3d(cp, 0.0, -sp);
  spec.right = Eigen::Vector3d(0.0, -1.0, 0.0);  // image right is the rover's -y
  spec.down = Eigen::Vector3d(-sp, 0.0, -cp);
  spec.fx_px = c.focal_px;
  spec.fy_px = c.focal_px;
  spec.cx_px = 0.5 * (c.width_px - 1);
  spec.cy_px = 0.5 * (c.height_px - 1);
  spec.r0 = c.r0;
  spec.r1 = c.r1;
  spec.r2 = c.r2;
  spec.width_px = c.width_px;
  spec.height_px = c.height_px;
  return camera::cahvor_from_pinhole(spec);
}

UnprojectFn unprojector(const camera::Cahvor& model) {
  return [model](const Eigen::Vector2d& pixel, Eigen::Vector3d* origin, Eigen::Vector3d* dir) {
    return camera::unproject(model, pixel, origin, dir);
  };
}

}  // namespace

StereoRigConfig StereoRigConfig::nominal() {
  StereoRigConfig c{};
  c.mount_forward_m = config::kCameraMountForwardM;
  c.mount_height_m = config::kCameraMountHeightM;
  c.pitch_down_rad = config::kCameraPitchDownRad;
  c.baseline_m = config::kStereoBaselineM;
  c.focal_px = config::kCameraFocalPx;
  c.r0 = config::kCameraRadialR0;
  c.r1 = config::kCameraRadialR1;
  c.r2 = config::kCameraRadialR2;
  c.width_px = hal::kFrameWidthPx;
  c.height_px = hal::kFrameHeightPx;
  c.ray_samples = 1;
  return c;
}

StereoRig::StereoRig(const StereoRigConfig& config)
    : config_(config),
      left_(make_model(config, 0.5 * config.baseline_m)),
      right_(make_model(config, -0.5 * config.baseline_m)),
      left_rays_(config.width_px, config.height_px, config.ray_samples, unprojector(left_)),
      right_rays_(config.width_px, config.height_px, config.ray_samples, unprojector(right_)) {}

}  // namespace rovernav::sim
