// The exposure check: blank and over-exposed frames are told from textured ones by their
// sampled statistics.
#include <cstdint>
#include <vector>

#include "fsw/config/health_config.hpp"
#include "fsw/imaging/exposure.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::imaging;

namespace {
constexpr std::uint16_t kW = 256;
constexpr std::uint16_t kH = 243;

//! Sand-like texture: a hash of the pixel's place, grey 40-200.
std::uint8_t texture(int x, int y) {
  const unsigned h =
      (static_cast<unsigned>(x) * 73856093U) ^ (static_cast<unsigned>(y) * 19349663U);
  return static_cast<std::uint8_t>(40U + h % 161U);
}
}  // namespace

TEST_GROUP(Exposure) {
  std::vector<std::uint8_t> pixels = std::vector<std::uint8_t>(kW * kH);
  GreyView view() const {
    return GreyView{pixels.data(), kW, kH};
  }
  void fill(int clipped_rows) {
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        pixels[static_cast<std::size_t>(y) * kW + x] = y < clipped_rows ? 255 : texture(x, y);
      }
    }
  }
};

TEST(Exposure, ATexturedFrameIsGood) {
  fill(0);
  CHECK(check_exposure(view()) == Exposure::kGood);
  const ExposureStats s = exposure_stats(view(), 4, 254);
  LONGS_EQUAL(64 * 61, s.samples);
  CHECK(s.std_grey > 30.0);
  DOUBLES_EQUAL(0.0, s.saturated_fraction, 0.0);
}

TEST(Exposure, AUniformFrameIsBlankWhateverItsLevel) {
  for (std::uint8_t level : {std::uint8_t{0}, std::uint8_t{17}, std::uint8_t{128}}) {
    std::fill(pixels.begin(), pixels.end(), level);
    CHECK(check_exposure(view()) == Exposure::kBlank);
  }
  // Read noise of one grey level on a uniform scene is still no texture.
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    pixels[i] = static_cast<std::uint8_t>(100 + (i * 7U) % 2U);
  }
  CHECK(check_exposure(view()) == Exposure::kBlank);
}

TEST(Exposure, MoreThanHalfTheViewClippedIsSaturated) {
  fill(kH * 6 / 10);  // 60 % of the rows at 255
  CHECK(check_exposure(view()) == Exposure::kSaturated);
  fill(kH * 4 / 10);  // 40 %: enough ground left to map
  CHECK(check_exposure(view()) == Exposure::kGood);
  std::fill(pixels.begin(), pixels.end(), 255);
  CHECK(check_exposure(view()) == Exposure::kSaturated);
}
