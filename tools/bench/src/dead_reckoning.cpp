#include "tools/bench/dead_reckoning.hpp"

#include <cmath>

namespace rovernav::bench {

DeadReckoner::DeadReckoner(const geometry::Pose2& start, const hal::EncoderSample& first,
                           double wheel_radius_m, double half_wheel_base_m, int counts_per_rev)
    : pose_(start),
      wheel_radius_m_(wheel_radius_m),
      half_wheel_base_m_(half_wheel_base_m),
      rad_per_count_(6.283185307179586 / counts_per_rev) {
  for (std::size_t i = 0; i < hal::kWheelCount; ++i) {
    last_rad_[i] = first.counts[i] * rad_per_count_;
  }
}

void DeadReckoner::update(const hal::EncoderSample& sample) {
  double rad[hal::kWheelCount];
  for (std::size_t i = 0; i < hal::kWheelCount; ++i) {
    rad[i] = sample.counts[i] * rad_per_count_;
  }
  update_angles(rad);
}

void DeadReckoner::update_angles(const double* wheel_rad) {
  double side[2] = {0.0, 0.0};
  for (std::size_t i = 0; i < hal::kWheelCount; ++i) {
    side[i < hal::kWheelsPerSide ? 0 : 1] += (wheel_rad[i] - last_rad_[i]) / hal::kWheelsPerSide;
    last_rad_[i] = wheel_rad[i];
  }
  integrate(side[0], side[1]);
}

void DeadReckoner::integrate(double dphi_left_rad, double dphi_right_rad) {
  // eqs. (8)-(12): psi = (phi_r + phi_l) / 2, u = (dphi_r - dphi_l) / (dphi_r + dphi_l),
  // dX/dpsi = R cos theta, dY/dpsi = R sin theta, dtheta/dpsi = (R / B) u. With u constant over
  // the interval this is an arc; written with ds = R dpsi and dtheta = (R / B) u dpsi it also
  // covers the turn in place (dpsi -> 0, u -> infinity).
  const double ds_m = wheel_radius_m_ * (dphi_right_rad + dphi_left_rad) / 2.0;
  const double dtheta_rad =
      wheel_radius_m_ * (dphi_right_rad - dphi_left_rad) / (2.0 * half_wheel_base_m_);
  double fx = ds_m;
  double fy = 0.0;
  if (std::fabs(dtheta_rad) > 1e-12) {
    fx = ds_m * std::sin(dtheta_rad) / dtheta_rad;
    fy = ds_m * (1.0 - std::cos(dtheta_rad)) / dtheta_rad;
  }
  const double c = std::cos(pose_.theta_rad);
  const double s = std::sin(pose_.theta_rad);
  pose_.x_m += c * fx - s * fy;
  pose_.y_m += s * fx + c * fy;
  pose_.theta_rad = geometry::wrap_angle_rad(pose_.theta_rad + dtheta_rad);
}

}  // namespace rovernav::bench
