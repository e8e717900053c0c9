#include "fsw/registration/self_check.hpp"

#include <cmath>

namespace rovernav::registration {

namespace {

constexpr std::size_t kSide = 24;
constexpr float kSpacingM = 0.04F;

// Ground with two rocks, heights in metres (rational bumps: no transcendental calls per point).
float terrain_height_m(float x_m, float y_m) {
  const float a = (x_m - 0.9F) * (x_m - 0.9F) + (y_m - 0.15F) * (y_m - 0.15F);
  const float b = (x_m - 1.3F) * (x_m - 1.3F) + (y_m + 0.2F) * (y_m + 0.2F);
  return 0.02F * x_m + 0.08F / (1.0F + a / 0.01F) + 0.05F / (1.0F + b / 0.02F);
}

// A grid on the ground ahead of the rover, in the previous rover frame.
Eigen::Vector3f patch_point(std::size_t i) {
  const float x_m = 0.6F + kSpacingM * static_cast<float>(i % kSide);
  const float y_m = -0.46F + kSpacingM * static_cast<float>(i / kSide);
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

bool self_check(RangeMapIcp& icp) {
  const double yaw_rad = 2.0 * 3.14159265358979323846 / 180.0;
  const Eigen::Matrix3d rotation(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d translation(0.03, -0.01, 0.0);
  const MovedPatch source(rotation.cast<float>(), translation.cast<float>());
  const Patch target;
  const Result result = icp.register_maps(source, target, Eigen::Isometry3d::Identity());
  return result.status == Status::kOk && std::fabs(result.dx_m - translation.x()) < 1.0e-3 &&
         std::fabs(result.dy_m - translation.y()) < 1.0e-3 &&
         std::fabs(result.dtheta_rad - yaw_rad) < 1.0e-3;
}

}  // namespace rovernav::registration
