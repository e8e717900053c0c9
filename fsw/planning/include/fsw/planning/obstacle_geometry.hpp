#pragma once
// Exact straight-step tests against elliptic obstacles: the guard's geometry. A segment in the
// world maps to a segment in an obstacle's unit-circle frame (an affine map), where entering the
// obstacle is a one-line quadratic test.
#include <algorithm>
#include <complex>

#include "fsw/planning/potential_flow.hpp"

namespace rovernav::planning {

//! The smallest (x'/a)^2 + (y'/b)^2 along the segment (x0, y0) -> (x1, y1): < 1 means the
//! segment passes through the obstacle's interior.
inline double segment_min_radius_sq(const Obstacle& o, const Tilt& tilt, double x0_m, double y0_m,
                                    double x1_m, double y1_m) {
  const Complex q0 = unit_frame(o, tilt, x0_m, y0_m);
  const Complex d = unit_frame(o, tilt, x1_m, y1_m) - q0;
  const double dd = std::norm(d);
  double t = 0.0;
  if (dd > 0.0) {
    t = std::clamp(-(std::conj(q0) * d).real() / dd, 0.0, 1.0);
  }
  return std::norm(q0 + t * d);
}

//! segment_min_radius_sq() with the tilt's cosine and sine computed here.
inline double segment_min_radius_sq(const Obstacle& o, double x0_m, double y0_m, double x1_m,
                                    double y1_m) {
  return segment_min_radius_sq(o, tilt_of(o), x0_m, y0_m, x1_m, y1_m);
}

//! True when a straight move (x0, y0) -> (x1, y1) is unsafe for obstacle o: it enters o grown by
//! clearance_m. A move that starts inside the clearance band (the map changed under the rover)
//! is allowed only when it ends no deeper in the band and never crosses o itself.
inline bool step_blocked(const Obstacle& o, const Tilt& tilt, double clearance_m, double x0_m,
                         double y0_m, double x1_m, double y1_m) {
  const Obstacle grown = inflated(o, clearance_m);
  const double r0 = normalized_radius_sq(grown, tilt, x0_m, y0_m);
  if (r0 >= 1.0) {
    return segment_min_radius_sq(grown, tilt, x0_m, y0_m, x1_m, y1_m) < 1.0;
  }
  if (normalized_radius_sq(grown, tilt, x1_m, y1_m) < r0) {
    return true;
  }
  if (normalized_radius_sq(o, tilt, x0_m, y0_m) >= 1.0) {
    return segment_min_radius_sq(o, tilt, x0_m, y0_m, x1_m, y1_m) < 1.0;
  }
  return false;  // already inside o itself and moving outward: the only way out
}

//! step_blocked() with the tilt's cosine and sine computed here.
inline bool step_blocked(const Obstacle& o, double clearance_m, double x0_m, double y0_m,
                         double x1_m, double y1_m) {
  return step_blocked(o, tilt_of(o), clearance_m, x0_m, y0_m, x1_m, y1_m);
}

}  // namespace rovernav::planning
