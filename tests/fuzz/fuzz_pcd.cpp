// libFuzzer target: arbitrary bytes through tools/common's ASCII PCD reader (parse_pcd, which
// read_pcd calls on a file's bytes). Asserted for every input:
// - a refusal names the input ("in.pcd: <problem>") and leaves the cloud empty;
// - an acceptance gives finite points, at most one per five input bytes (a point holds at least
//   three values and two blanks), and bit for bit the same points again from a plain x y z PCD
//   of them written in full precision.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_point_cloud.hpp"

namespace {

using rovernav::fuzz::same_bits;
using rovernav::tools::PointCloud;

std::string plain_pcd(const PointCloud& cloud) {
  const std::string n = std::to_string(cloud.size());
  std::string out = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + n +
                    "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA ascii\n";
  return out + rovernav::fuzz::xyz_lines(cloud);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  PointCloud cloud;
  cloud.points.assign(3, Eigen::Vector3f(1.0F, 2.0F, 3.0F));
  std::string error;
  const bool accepted = rovernav::tools::parse_pcd(bytes, "in.pcd", &cloud, &error);
  if (!rovernav::fuzz::check_read(accepted, error, "in.pcd", cloud, size, 5)) {
    return 0;
  }

  PointCloud again;
  FUZZ_REQUIRE(rovernav::tools::parse_pcd(plain_pcd(cloud), "again.pcd", &again, &error));
  FUZZ_REQUIRE(same_bits(again, cloud));
  return 0;
}
