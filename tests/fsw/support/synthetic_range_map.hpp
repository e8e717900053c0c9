#pragma once
// Synthetic range maps for the planning and reactive tests: points in the rover frame (x forward,
// y left, z up) read through the same adaptor interface as the real range map.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace rovernav::test {

//! A point cloud with the adaptor interface (size(), point(i)).
struct SyntheticRangeMap {
  std::vector<Eigen::Vector3f> points;
  std::size_t size() const { return points.size(); }
  Eigen::Vector3f point(std::size_t i) const { return points[i]; }
};

//! Ground z = z0 + sx x + sy y.
struct Plane {
  double z0;
  double sx;
  double sy;
  double at(double x, double y) const { return z0 + sx * x + sy * y; }
};

//! Ground points on a grid over [x0, x1] x [y0, y1] with spacing step_m.
inline void add_ground(SyntheticRangeMap* map, const Plane& g, double x0, double x1, double y0,
                       double y1, double step_m) {
  for (double x = x0; x <= x1 + 1e-9; x += step_m) {
    for (double y = y0; y <= y1 + 1e-9; y += step_m) {
      map->points.emplace_back(static_cast<float>(x), static_cast<float>(y),
                               static_cast<float>(g.at(x, y)));
    }
  }
}

//! A rock: points on a grid over [x0, x1] x [y0, y1], height_m above the ground.
inline void add_rock(SyntheticRangeMap* map, const Plane& g, double x0, double x1, double y0,
                     double y1, double height_m, double step_m = 0.04) {
  for (double x = x0; x <= x1 + 1e-9; x += step_m) {
    for (double y = y0; y <= y1 + 1e-9; y += step_m) {
      map->points.emplace_back(static_cast<float>(x), static_cast<float>(y),
                               static_cast<float>(g.at(x, y) + height_m));
    }
  }
}

}  // namespace rovernav::test
