// libFuzzer target: arbitrary bytes through tools/common's PLY reader, ASCII and binary little
// endian (parse_ply, which read_ply calls on a file's bytes). Asserted for every input:
// - a refusal names the input ("in.ply: <problem>") and leaves the cloud empty;
// - an acceptance gives finite points, at most one per three input bytes (x, y and z take at
//   least a byte or a character each), and bit for bit the same points again from the project's
//   binary writer (ply_bytes) and from an ASCII file of them written in full precision.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_point_cloud.hpp"

namespace {

using rovernav::fuzz::same_bits;
using rovernav::tools::PointCloud;

std::string ascii_ply(const PointCloud& cloud) {
  std::string out = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(cloud.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  return out + rovernav::fuzz::xyz_lines(cloud);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  PointCloud cloud;
  cloud.points.assign(3, Eigen::Vector3f(1.0F, 2.0F, 3.0F));
  std::string error;
  const bool accepted = rovernav::tools::parse_ply(bytes, "in.ply", &cloud, &error);
  if (!rovernav::fuzz::check_read(accepted, error, "in.ply", cloud, size, 3)) {
    return 0;
  }

  PointCloud again;
  const std::string binary = rovernav::tools::ply_bytes(cloud.points.data(), cloud.size(), "fuzz");
  FUZZ_REQUIRE(rovernav::tools::parse_ply(binary, "again.ply", &again, &error));
  FUZZ_REQUIRE(same_bits(again, cloud));
  FUZZ_REQUIRE(rovernav::tools::parse_ply(ascii_ply(cloud), "again.ply", &again, &error));
  FUZZ_REQUIRE(same_bits(again, cloud));
  return 0;
}
