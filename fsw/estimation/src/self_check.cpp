#include <cmath>

#include "fsw/estimation/estimator.hpp"

namespace rovernav::estimation {

bool self_check(Estimator& scratch) {
  FilterConfig config = default_filter_config();
  if (!scratch.configure(config)) {
    return false;
  }
  // A quarter circle pivoting about the stopped left side: radius B, heading + pi/2.
  const double dphi_right_rad = geometry::kPi * config.half_base_m / config.wheel_radius_m;
  scratch.propagate(0.0, dphi_right_rad);
  const double b = config.half_base_m;
  const geometry::Pose2 expected{b, b, 0.5 * geometry::kPi};
  const geometry::Pose2 dr = scratch.dead_reckoning();
  const double tol = 1e-9;
  bool ok = std::fabs(dr.x_m - expected.x_m) < tol && std::fabs(dr.y_m - expected.y_m) < tol &&
            std::fabs(dr.theta_rad - expected.theta_rad) < tol;
  const double trace_before = scratch.covariance().trace();
  // The exact motion agrees with the prediction: used, state unchanged, trace reduced.
  const VisionOutcome out = scratch.update_vision(expected);
  const geometry::Pose2 s = scratch.state();
  ok = ok && out.status == VisionStatus::kUsed && out.mahalanobis_sq < tol &&
       std::fabs(s.x_m - expected.x_m) < tol && std::fabs(s.y_m - expected.y_m) < tol &&
       scratch.covariance().trace() < trace_before;
  return scratch.configure(config) && ok;
}

}  // namespace rovernav::estimation
