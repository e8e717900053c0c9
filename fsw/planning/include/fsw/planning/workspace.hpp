#pragma once
// The rectangle the rover centre must stay in.

namespace rovernav::planning {

//! The rectangle the rover centre must stay in (world frame), e.g. a pit's walls less the radius
//! the footprint sweeps turning in place. The flow does not see it; the guard and the route do.
struct Workspace {
  double x_min_m;
  double y_min_m;
  double x_max_m;
  double y_max_m;
};

}  // namespace rovernav::planning
