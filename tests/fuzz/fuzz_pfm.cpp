// libFuzzer target: arbitrary bytes through tools/common's PFM reader (parse_pfm, which read_pfm
// calls on a file's bytes). Asserted for every input:
// - a refusal names the input ("in.pfm: <problem>") and leaves the output image as it was;
// - an acceptance gives 1..kMaxImageSidePx on each side, width x height values, no more data
//   bytes than the input holds after the shortest header, and bit for bit the same image again
//   when its values are written under canonical headers in either byte order (scale -1: little
//   endian, +1: big endian; rows bottom to top).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_require.hpp"
#include "tools/common/image_io.hpp"

namespace {

using rovernav::tools::FloatImage;

bool same_bits(const FloatImage& a, const FloatImage& b) {
  return a.width_px == b.width_px && a.height_px == b.height_px &&
         a.values.size() == b.values.size() &&
         (a.values.empty() ||
          std::memcmp(a.values.data(), b.values.data(), a.values.size() * sizeof(float)) == 0);
}

std::string canonical(const FloatImage& image, bool little_endian) {
  std::string out = "Pf\n" + std::to_string(image.width_px) + " " +
                    std::to_string(image.height_px) + (little_endian ? "\n-1\n" : "\n1\n");
  const std::size_t width = static_cast<std::size_t>(image.width_px);
  for (int row = image.height_px - 1; row >= 0; --row) {
    for (std::size_t x = 0; x < width; ++x) {
      std::uint32_t word = 0;
      std::memcpy(&word, &image.values[static_cast<std::size_t>(row) * width + x], 4);
      for (int i = 0; i < 4; ++i) {
        const int shift = little_endian ? 8 * i : 8 * (3 - i);
        out.push_back(static_cast<char>((word >> shift) & 0xFFU));
      }
    }
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  FloatImage image;
  image.width_px = 2;
  image.height_px = 2;
  image.values.assign(4, 0.25F);
  const FloatImage before = image;
  std::string error;
  if (!rovernav::tools::parse_pfm(bytes, "in.pfm", &image, &error)) {
    FUZZ_REQUIRE(error.size() > 8 && error.compare(0, 8, "in.pfm: ") == 0);
    FUZZ_REQUIRE(same_bits(image, before));
    return 0;
  }
  FUZZ_REQUIRE(error.empty());
  FUZZ_REQUIRE(image.width_px >= 1 && image.width_px <= rovernav::tools::kMaxImageSidePx);
  FUZZ_REQUIRE(image.height_px >= 1 && image.height_px <= rovernav::tools::kMaxImageSidePx);
  const std::size_t count =
      static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px);
  FUZZ_REQUIRE(image.values.size() == count);
  FUZZ_REQUIRE(4 * count + sizeof("Pf 1 1 1") <= size);  // the shortest header, its end included

  for (bool little_endian : {true, false}) {
    FloatImage again;
    FUZZ_REQUIRE(
        rovernav::tools::parse_pfm(canonical(image, little_endian), "again.pfm", &again, &error));
    FUZZ_REQUIRE(same_bits(again, image));
  }
  return 0;
}
