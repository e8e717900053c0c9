#pragma once
// Synthetic range maps for the planning and reactive tests: points in the rover frame (x forward,
// y left, z up) read through the same adaptor interface as the real range map.
#include <Eigen/Core>
#include <cmath>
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

//! A big rock as the cameras at the origin see it: points on the near half of an ellipsoid
//! mound centred at (cx, cy) on the ground, radius_m across and height_m high, on a grid of
//! step_m in y and z. Seen a few metres ahead it can hold most of a map's points.
inline void add_mound_face(SyntheticRangeMap* map, const Plane& g, double cx, double cy,
                           double radius_m, double height_m, double step_m) {
  for (double dy = -radius_m; dy <= radius_m + 1e-9; dy += step_m) {
    for (double z = 0.0; z <= height_m + 1e-9; z += step_m) {
      const double s = 1.0 - (dy / radius_m) * (dy / radius_m) - (z / height_m) * (z / height_m);
      if (s > 0.0) {
        const double x = cx - radius_m * std::sqrt(s);
        map->points.emplace_back(static_cast<float>(x), static_cast<float>(cy + dy),
                                 static_cast<float>(g.at(x, cy + dy) + z));
      }
    }
  }
}

}  // namespace rovernav::test
