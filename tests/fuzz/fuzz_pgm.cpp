// libFuzzer target: arbitrary bytes through tools/common's PGM reader (parse_pgm, which read_pgm
// calls on a file's bytes). Asserted for every input:
// - a refusal names the input ("in.pgm: <problem>") and leaves the output image as it was;
// - an acceptance gives 1..kMaxImageSidePx on each side, width x height pixels, no more pixel
//   bytes than the input holds after the shortest header, and the same image again when its
//   pixels are written under a canonical header ("P5\nW H\n255\n"): values as stored.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_require.hpp"
#include "tools/common/image_io.hpp"

namespace {

using rovernav::tools::GreyImage;

bool same(const GreyImage& a, const GreyImage& b) {
  return a.width_px == b.width_px && a.height_px == b.height_px && a.pixels == b.pixels;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  GreyImage image;
  image.width_px = 3;
  image.height_px = 2;
  image.pixels.assign(6, 0x5A);
  const GreyImage before = image;
  std::string error;
  if (!rovernav::tools::parse_pgm(bytes, "in.pgm", &image, &error)) {
    FUZZ_REQUIRE(error.size() > 8 && error.compare(0, 8, "in.pgm: ") == 0);
    FUZZ_REQUIRE(same(image, before));
    return 0;
  }
  FUZZ_REQUIRE(error.empty());
  FUZZ_REQUIRE(image.width_px >= 1 && image.width_px <= rovernav::tools::kMaxImageSidePx);
  FUZZ_REQUIRE(image.height_px >= 1 && image.height_px <= rovernav::tools::kMaxImageSidePx);
  const std::size_t count =
      static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px);
  FUZZ_REQUIRE(image.pixels.size() == count);
  FUZZ_REQUIRE(count + sizeof("P5 1 1 1") <= size);  // the shortest header, its end included

  const std::string canonical = "P5\n" + std::to_string(image.width_px) + " " +
                                std::to_string(image.height_px) + "\n255\n" +
                                std::string(image.pixels.begin(), image.pixels.end());
  GreyImage again;
  FUZZ_REQUIRE(rovernav::tools::parse_pgm(canonical, "again.pgm", &again, &error));
  FUZZ_REQUIRE(same(again, image));
  return 0;
}
