#pragma once
// Helpers shared by the camera sources; not part of the component's interface.
#include <Eigen/Core>
#include <cstddef>

namespace rovernav::camera::internal {

//! Gennery's tau = tan^2 off O where the radial distortion stops being monotonic (+inf: never).
double fold_tau(const Eigen::Vector3d& r);

//! Writes v as a decimal that parse_decimal reads back; returns characters written or 0.
std::size_t format_decimal(double v, char* out, std::size_t capacity);

}  // namespace rovernav::camera::internal
