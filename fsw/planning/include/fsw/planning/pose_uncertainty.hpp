#pragma once
// How uncertain the rover's pose is, as the filter's covariance says (world frame), and how much
// nearer than the planner believes that lets an obstacle be.
#include <cmath>

namespace rovernav::planning {

//! The position block and heading variance of the filter's covariance (world frame).
struct PoseUncertainty {
  double xx_m2 = 0.0;
  double xy_m2 = 0.0;
  double yy_m2 = 0.0;
  double tt_rad2 = 0.0;
};

//! The larger eigenvalue of the symmetric 2 x 2 [xx xy; xy yy] (m^2), at least 0: the variance
//! along the position ellipse's major axis.
inline double major_variance_m2(double xx_m2, double xy_m2, double yy_m2) {
  const double half_trace = 0.5 * (xx_m2 + yy_m2);
  const double half_diff = 0.5 * (xx_m2 - yy_m2);
  const double major = half_trace + std::sqrt(half_diff * half_diff + xy_m2 * xy_m2);
  return major > 0.0 ? major : 0.0;
}

//! The standard deviation (m) of how far an obstacle may have moved relative to the rover since
//! it was placed with the rover's pose uncertainty `seen`, now `now`: the position ellipse's
//! growth since then (major axis), and for an obstacle placed from a range map (`from_map`), the
//! heading's growth turning it about the rover at distance_m. A designated obstacle is fixed in
//! the world frame (`seen` zero): only the rover's own position error moves it.
inline double relative_sd_m(const PoseUncertainty& now, const PoseUncertainty& seen, bool from_map,
                            double distance_m) {
  double var_m2 =
      major_variance_m2(now.xx_m2 - seen.xx_m2, now.xy_m2 - seen.xy_m2, now.yy_m2 - seen.yy_m2);
  const double turn_rad2 = now.tt_rad2 - seen.tt_rad2;
  if (from_map && turn_rad2 > 0.0) {
    var_m2 += distance_m * distance_m * turn_rad2;
  }
  return std::sqrt(var_m2);
}

}  // namespace rovernav::planning
