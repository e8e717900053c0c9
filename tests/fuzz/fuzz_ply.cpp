// libFuzzer target: arbitrary bytes through tools/common's PLY reader, ASCII and binary little
// endian (parse_ply, which read_ply calls on a file's bytes). Asserted for every input:
// - a refusal names the input ("in.ply: <problem>") and leaves the cloud empty;
// - an acceptance gives finite points, at most one per three input bytes (x, y and z take at
//   least a byte or a character each), and bit for bit the same points again from the project's
//   binary writer (ply_bytes) and from an ASCII file of them written in full precision.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "fuzz_require.hpp"
#include "tools/common/point_cloud_io.hpp"

namespace {

using rovernav::tools::PointCloud;

bool same_bits(const PointCloud& a, const PointCloud& b) {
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

std::string ascii_ply(const PointCloud& cloud) {
  std::string out = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(cloud.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  char line[96];
  for (const Eigen::Vector3f& p : cloud.points) {
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", static_cast<double>(p.x()),
                  static_cast<double>(p.y()), static_cast<double>(p.z()));
    out += line;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  PointCloud cloud;
  cloud.points.assign(3, Eigen::Vector3f(1.0F, 2.0F, 3.0F));
  std::string error;
  if (!rovernav::tools::parse_ply(bytes, "in.ply", &cloud, &error)) {
    FUZZ_REQUIRE(error.size() > 8 && error.compare(0, 8, "in.ply: ") == 0);
    FUZZ_REQUIRE(cloud.points.empty());
    return 0;
  }
  FUZZ_REQUIRE(error.empty());
  FUZZ_REQUIRE(3 * cloud.size() <= size);
  for (const Eigen::Vector3f& p : cloud.points) {
    FUZZ_REQUIRE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
  }

  PointCloud again;
  const std::string binary = rovernav::tools::ply_bytes(cloud.points.data(), cloud.size(), "fuzz");
  FUZZ_REQUIRE(rovernav::tools::parse_ply(binary, "again.ply", &again, &error));
  FUZZ_REQUIRE(same_bits(again, cloud));
  FUZZ_REQUIRE(rovernav::tools::parse_ply(ascii_ply(cloud), "again.ply", &again, &error));
  FUZZ_REQUIRE(same_bits(again, cloud));
  return 0;
}
