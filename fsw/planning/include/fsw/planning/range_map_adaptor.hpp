#pragma once
// How planning and reactive avoidance read a range map: through an adaptor, as nanoflann reads
// its points, so nothing is copied. An adaptor is any type with
//   std::size_t size() const;
//   Eigen::Vector3f point(std::size_t i) const;   // ROVER frame: x forward, y left, z up,
//                                                 // origin on the ground under the rover centre
// The range-map component provides one for its map; EmptyRangeMap is the trivial one.
#include <Eigen/Core>
#include <cstddef>

namespace rovernav::planning {

//! A range map with no points (boot self-checks, a rover with no range map yet).
struct EmptyRangeMap {
  std::size_t size() const { return 0; }
  Eigen::Vector3f point(std::size_t) const { return Eigen::Vector3f::Zero(); }
};

}  // namespace rovernav::planning
