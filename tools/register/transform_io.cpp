#include "transform_io.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <Eigen/SVD>

namespace rovernav::tools {

namespace {
bool fail(const std::string& path, const std::string& problem, std::string* error) {
  *error = path + ": " + problem;
  return false;
}
}  // namespace

bool read_rigid_transform(const std::string& path, Eigen::Isometry3d* transform,
                          std::string* error) {
  std::ifstream in(path);
  if (!in) {
    return fail(path, std::string("cannot open: ") + std::strerror(errno), error);
  }
  double values[16];
  int count = 0;
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#') {
      continue;
    }
    std::istringstream words(line);
    std::string word;
    while (words >> word) {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0') {
        return fail(path, "not a number: '" + word + "'", error);
      }
      if (!std::isfinite(v)) {
        return fail(path, "non-finite entry '" + word + "'", error);
      }
      if (count == 16) {
        return fail(path, "more than 16 numbers (expected a 4 x 4 matrix)", error);
      }
      values[count++] = v;
    }
  }
  if (count != 16) {
    return fail(path, std::to_string(count) + " numbers, expected 16 (a 4 x 4 matrix)", error);
  }
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i) {
    m(i / 4, i % 4) = values[i];
  }
  if ((m.row(3) - Eigen::RowVector4d(0.0, 0.0, 0.0, 1.0)).cwiseAbs().maxCoeff() > 1e-6) {
    return fail(path, "not a rigid transform: the last row is not 0 0 0 1", error);
  }
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const double orthonormal_error =
      (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthonormal_error > 1e-4) {
    return fail(path,
                "not a rigid transform: the rotation part is not orthonormal (R^T R - I up to " +
                    std::to_string(orthonormal_error) + ")",
                error);
  }
  if (r.determinant() < 0.0) {
    return fail(path, "not a rigid transform: the rotation part is a reflection (det < 0)", error);
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  transform->setIdentity();
  transform->linear() = svd.matrixU() * svd.matrixV().transpose();
  transform->translation() = m.topRightCorner<3, 1>();
  return true;
}

std::string format_transform(const Eigen::Isometry3d& transform) {
  const Eigen::Matrix4d m = transform.matrix();
  std::string text;
  char line[160];
  for (int i = 0; i < 4; ++i) {
    std::snprintf(line, sizeof line, "%.9f %.9f %.9f %.9f\n", m(i, 0), m(i, 1), m(i, 2), m(i, 3));
    text += line;
  }
  return text;
}

}  // namespace rovernav::tools
