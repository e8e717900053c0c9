#pragma once
// What the PLY and PCD harnesses assert alike of tools/common's point-cloud readers.
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string>

#include "fuzz_require.hpp"
#include "tools/common/point_cloud_io.hpp"

namespace rovernav::fuzz {

using tools::PointCloud;

//! The same points, bit for bit.
inline bool same_bits(const PointCloud& a, const PointCloud& b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::memcmp(a.points[i].data(), b.points[i].data(), 3 * sizeof(float)) != 0) {
      return false;
    }
  }
  return true;
}

//! One "x y z" line per point, in full precision (round-trips every float).
inline std::string xyz_lines(const PointCloud& cloud) {
  std::string out;
  char line[96];
  for (const Eigen::Vector3f& p : cloud.points) {
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", static_cast<double>(p.x()),
                  static_cast<double>(p.y()), static_cast<double>(p.z()));
    out += line;
  }
  return out;
}

//! The reader's contract on one input of `size` bytes, named `name`: a refusal names the input
//! and leaves the cloud empty; an acceptance has no error, finite points and at most one point
//! per `min_point_bytes` input bytes. True when it accepted.
inline bool check_read(bool accepted, const std::string& error, const char* name,
                       const PointCloud& cloud, std::size_t size, std::size_t min_point_bytes) {
  const std::string prefix = std::string(name) + ": ";
  if (!accepted) {
    FUZZ_REQUIRE(error.size() > prefix.size() && error.compare(0, prefix.size(), prefix) == 0);
    FUZZ_REQUIRE(cloud.points.empty());
    return false;
  }
  FUZZ_REQUIRE(error.empty());
  FUZZ_REQUIRE(min_point_bytes * cloud.size() <= size);
  for (const Eigen::Vector3f& p : cloud.points) {
    FUZZ_REQUIRE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
  }
  return true;
}

}  // namespace rovernav::fuzz
