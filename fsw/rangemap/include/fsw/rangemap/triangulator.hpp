#pragma once
// Turns a match into a 3-D point (section 2.1.3, last paragraph): implemented by the calibrated
// camera pair; absent for a rectified pair without metric calibration.
#include <Eigen/Core>

namespace rovernav::rangemap {

//! Match-to-point triangulation of a calibrated stereo pair.
class Triangulator {
 public:
  //! The point (metres, the camera models' frame) seen at left_px and right_px and its range from
  //! the left camera; false when the rays do not meet in front of both cameras.
  virtual bool triangulate(const Eigen::Vector2d& left_px, const Eigen::Vector2d& right_px,
                           Eigen::Vector3d* point_m, double* range_m) const = 0;

 protected:
  ~Triangulator() = default;
};

}  // namespace rovernav::rangemap
