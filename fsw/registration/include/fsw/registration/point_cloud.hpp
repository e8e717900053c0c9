#pragma once
// Point clouds are read through an adaptor, never copied (as nanoflann does). Any type with
//   std::size_t size() const;
//   Eigen::Vector3f point(std::size_t i) const;   // metres, i < size()
// is a cloud: the range map provides exactly that. PointArrayView adapts a plain array.
#include <cstddef>

#include <Eigen/Core>

namespace rovernav::registration {

//! A cloud over `count` points stored contiguously at `points` (not owned, not copied).
class PointArrayView {
 public:
  PointArrayView() = default;
  PointArrayView(const Eigen::Vector3f* points, std::size_t count)
      : points_(points), count_(points == nullptr ? 0U : count) {}
  //! Number of points.
  std::size_t size() const { return count_; }
  //! Point i in metres; i < size().
  Eigen::Vector3f point(std::size_t i) const { return points_[i]; }

 private:
  const Eigen::Vector3f* points_ = nullptr;
  std::size_t count_ = 0;
};

}  // namespace rovernav::registration
