#pragma once
// Rigid transforms as text for rovernav-register: 4 x 4, row major, T * source ~ target. Lines
// starting with '#' are comments; the 16 numbers may be spread over lines in any way.
#include <string>

#include <Eigen/Geometry>

namespace rovernav::tools {

//! Reads a rigid transform; false with `*error` ("<file>: <problem>") when the file is missing,
//! malformed, or not rigid (last row 0 0 0 1, rotation orthonormal within 1e-4, det +1). The
//! rotation is projected onto the nearest exact rotation (files carry rounded digits).
bool read_rigid_transform(const std::string& path, Eigen::Isometry3d* transform,
                          std::string* error);

//! The transform as four lines of four numbers, row major.
std::string format_transform(const Eigen::Isometry3d& transform);

}  // namespace rovernav::tools
