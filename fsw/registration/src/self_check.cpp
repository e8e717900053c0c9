#include "fsw/registration/self_check.hpp"

#include <cmath>

namespace rovernav::registration {

namespace {

constexpr std::size_t kSide = 24;
constexpr float kSpacingM = 0.04F;

// Rocks on the patch: x, y, squared radius (m^2), height (m).
constexpr float kRocks[9][4] = {
    {0.75F, 0.20F, 0.004F, 0.08F},  {0.95F, -0.25F, 0.006F, 0.06F}, {1.10F, 0.05F, 0.003F, 0.10F},
    {1.30F, 0.30F, 0.005F, 0.05F},  {1.45F, -0.10F, 0.004F, 0.09F}, {0.70F, -0.35F, 0.003F, 0.04F},
    {1.20F, -0.38F, 0.006F, 0.07F}, {0.90F, 0.40F, 0.002F, 0.05F},  {1.50F, 0.42F, 0.004F, 0.06F}};

// Ground with rocks, heights in metres (rational bumps: no transcendental calls per point).
float terrain_height_m(float x_m, float y_m) {
  float z = 0.02F * x_m;
  for (const auto& rock : kRocks) {
    const float d2 = (x_m - rock[0]) * (x_m - rock[0]) + (y_m - rock[1]) * (y_m - rock[1]);
    z += rock[3] / (1.0F + d2 / rock[2]);
  }
  return z;
}

// A jittered grid on the ground ahead of the rover, in the previous rover frame (the jitter, a
// fixed hash of the index, keeps a regular grid from matching itself one cell off).
Eigen::Vector3f patch_point(std::size_t i) {
  const float jitter_x = static_cast<float>((i * 7919U) % 17U) / 17.0F - 0.5F;
  const float jitter_y = static_cast<float>((i * 104729U) % 13U) / 13.0F - 0.5F;
  const float x_m = 0.6F + kSpacingM * (static_cast<float>(i % kSide) + 0.6F * jitter_x);
  const float y_m = -0.46F + kSpacingM * (static_cast<float>(i / kSide) + 0.6F * jitter_y);
  return Eigen::Vector3f(x_m, y_m, terrain_height_m(x_m, y_m));
}

// The same patch seen from the current rover frame: p_current = R^T (p_previous - T).
class MovedPatch {
 public:
  MovedPatch(const Eigen::Matrix3f& rotation, const Eigen::Vector3f& translation)
      : rotation_t_(rotation.transpose()), translation_(translation) {}
  std::size_t size() const { return kSide * kSide; }
  Eigen::Vector3f point(std::size_t i) const {
    return rotation_t_ * (patch_point(i) - translation_);
  }

 private:
  Eigen::Matrix3f rotation_t_;
  Eigen::Vector3f translation_;
};

class Patch {
 public:
  std::size_t size() const { return kSide * kSide; }
  Eigen::Vector3f point(std::size_t i) const { return patch_point(i); }
};

}  // namespace

Config self_check_config() {
  Config config = default_config();
  config.surface = Surface::kPoints;
  config.convergence_translation_m = 1.0e-7;
  config.convergence_rotation_rad = 1.0e-7;
  return config;
}

bool self_check(RangeMapIcp& icp, const Config& config) {
  const double yaw_rad = 2.0 * 3.14159265358979323846 / 180.0;
  const Eigen::Matrix3d rotation(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d translation(0.03, -0.01, 0.0);
  const MovedPatch source(rotation.cast<float>(), translation.cast<float>());
  const Patch target;
  bool ok = icp.configure(config);
  if (ok) {
    const Result result = icp.register_maps(source, target, Eigen::Isometry3d::Identity());
    ok = result.status == Status::kOk && result.converged &&
         std::fabs(result.dx_m - translation.x()) < 1.0e-4 &&
         std::fabs(result.dy_m - translation.y()) < 1.0e-4 &&
         std::fabs(result.dtheta_rad - yaw_rad) < 1.0e-4;
  }
  const bool configured = icp.configure(default_config());
  return ok && configured;
}

}  // namespace rovernav::registration
