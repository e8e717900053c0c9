#pragma once
// How uncertain the rover's pose is, as the filter's covariance says (world frame), and how much
// nearer than the planner believes that lets an obstacle be.
#include <cmath>

#include "fsw/config/planning_config.hpp"

namespace rovernav::planning {

//! The position block and heading variance of the filter's covariance (world frame).
struct PoseUncertainty {
  double xx_m2 = 0.0;
  double xy_m2 = 0.0;
  double yy_m2 = 0.0;
  double tt_rad2 = 0.0;
};

//! The larger eigenvalue of the symmetric 2 x 2 [xx xy; xy yy] (m^2), at least 0 (NaN stays
//! NaN): the variance along the position ellipse's major axis.
inline double major_variance_m2(double xx_m2, double xy_m2, double yy_m2) {
  const double half_trace = 0.5 * (xx_m2 + yy_m2);
  const double half_diff = 0.5 * (xx_m2 - yy_m2);
  const double major = half_trace + std::sqrt(half_diff * half_diff + xy_m2 * xy_m2);
  return major < 0.0 ? 0.0 : major;
}

//! The standard deviation (m) of how far an obstacle may have moved relative to the rover since
//! it was placed with the rover's pose uncertainty `seen`, now `now`. While the filter only
//! propagates, the error gathered since is independent of the one then: its covariance is now -
//! seen. After a fix that shrank the covariance, the obstacle placed before it is off by the fix's
//! correction, whose covariance is seen - now. Either way the bound is the difference's largest
//! eigenvalue in magnitude, for the position; for an obstacle placed from a range map
//! (`from_map`) the heading's difference also turns it about the rover at distance_m. A
//! designated obstacle is fixed in the world frame (`seen` zero): only the rover's own position
//! error moves it.
inline double relative_sd_m(const PoseUncertainty& now, const PoseUncertainty& seen, bool from_map,
                            double distance_m) {
  const double half_trace = 0.5 * ((now.xx_m2 - seen.xx_m2) + (now.yy_m2 - seen.yy_m2));
  const double half_diff = 0.5 * ((now.xx_m2 - seen.xx_m2) - (now.yy_m2 - seen.yy_m2));
  const double xy_m2 = now.xy_m2 - seen.xy_m2;
  double var_m2 = std::fabs(half_trace) + std::sqrt(half_diff * half_diff + xy_m2 * xy_m2);
  if (from_map) {
    var_m2 += distance_m * distance_m * std::fabs(now.tt_rad2 - seen.tt_rad2);
  }
  return std::sqrt(var_m2);
}

//! `sigmas` standard deviations of sd_m, rounded up to config::kPoseUncertaintyQuantumM (less a
//! micrometre, so that an exact multiple stays as it is); 0 when not finite (the filter's own
//! checks stop the rover on a covariance that is not).
inline double uncertainty_growth_m(double sd_m, double sigmas) {
  const double quantum_m = config::kPoseUncertaintyQuantumM;
  const double growth_m = std::ceil(sigmas * sd_m / quantum_m - 1e-4) * quantum_m;
  return std::isfinite(growth_m) && growth_m > 0.0 ? growth_m : 0.0;
}

}  // namespace rovernav::planning
