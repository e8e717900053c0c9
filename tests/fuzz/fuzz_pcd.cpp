// libFuzzer target: arbitrary bytes through tools/common's ASCII PCD reader (parse_pcd, which
// read_pcd calls on a file's bytes). Asserted for every input:
// - a refusal names the input ("in.pcd: <problem>") and leaves the cloud empty;
// - an acceptance gives finite points, at most one per five input bytes (a point holds at least
//   three values and two blanks), and bit for bit the same points again from a plain x y z PCD
//   of them written in full precision.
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

std::string plain_pcd(const PointCloud& cloud) {
  const std::string n = std::to_string(cloud.size());
  std::string out = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + n +
                    "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA ascii\n";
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
  if (!rovernav::tools::parse_pcd(bytes, "in.pcd", &cloud, &error)) {
    FUZZ_REQUIRE(error.size() > 8 && error.compare(0, 8, "in.pcd: ") == 0);
    FUZZ_REQUIRE(cloud.points.empty());
    return 0;
  }
  FUZZ_REQUIRE(error.empty());
  FUZZ_REQUIRE(5 * cloud.size() <= size);
  for (const Eigen::Vector3f& p : cloud.points) {
    FUZZ_REQUIRE(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
  }

  PointCloud again;
  FUZZ_REQUIRE(rovernav::tools::parse_pcd(plain_pcd(cloud), "again.pcd", &again, &error));
  FUZZ_REQUIRE(same_bits(again, cloud));
  return 0;
}
