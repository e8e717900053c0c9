#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "fsw/imaging/haar.hpp"

using namespace rovernav::imaging;

namespace {

std::vector<std::uint8_t> random_image(int w, int h, std::uint32_t seed) {
  std::vector<std::uint8_t> img(static_cast<std::size_t>(w) * h);
  std::uint32_t s = seed;
  for (auto& p : img) {
    s = s * 1664525U + 1013904223U;
    p = static_cast<std::uint8_t>(s >> 24);
  }
  return img;
}

void check_band(const BandRect& b, int x0, int y0, int w, int h) {
  LONGS_EQUAL(x0, b.x0);
  LONGS_EQUAL(y0, b.y0);
  LONGS_EQUAL(w, b.width);
  LONGS_EQUAL(h, b.height);
}

}  // namespace

TEST_GROUP(Haar) {
  std::int16_t coeffs[256 * 243];
  std::int16_t line[256];
};

TEST(Haar, MatchesHandComputedOneLevel4x4) {
  // GIVEN a 4x4 image with a horizontal ramp on top and a flat bottom
  const std::uint8_t px[16] = {10, 20, 30, 40, 50, 60, 70, 80, 1, 3, 5, 7, 2, 2, 2, 2};
  WaveletPlane plane{};
  // WHEN one level is computed
  CHECK(WaveletStatus::kOk == haar_forward(GreyView{px, 4, 4}, 1, coeffs, 16, line, 4, &plane));
  // THEN rows then columns give averages floor((a+b)/2) and differences a-b (worked by hand)
  const std::int16_t expected[16] = {35, 55, -10, -10, 2, 4, -1, -1, -40, -40, 0, 0, 0, 4, -2, -2};
  for (int i = 0; i < 16; ++i) {
    LONGS_EQUAL(expected[i], coeffs[i]);
  }
  check_band(plane.band(0, Channel::kVertical), 2, 0, 2, 2);
  check_band(plane.band(0, Channel::kHorizontal), 0, 2, 2, 2);
  check_band(plane.band(0, Channel::kDiagonal), 2, 2, 2, 2);
  check_band(plane.approximation(), 0, 0, 2, 2);
  LONGS_EQUAL(-10, plane.at(2, 0));  // V: the +10 per column ramp
}

TEST(Haar, SecondLevelSplitsTheAverageBand) {
  // GIVEN the same 4x4 image  WHEN two levels are computed
  const std::uint8_t px[16] = {10, 20, 30, 40, 50, 60, 70, 80, 1, 3, 5, 7, 2, 2, 2, 2};
  WaveletPlane plane{};
  CHECK(WaveletStatus::kOk == haar_forward(GreyView{px, 4, 4}, 2, coeffs, 16, line, 4, &plane));
  // THEN the 2x2 average band [35 55; 2 4] becomes: rows (35,55) -> 45,-20; (2,4) -> 3,-2;
  // columns (45,3) -> 24,42; (-20,-2) -> -11,-18
  LONGS_EQUAL(24, coeffs[0]);
  LONGS_EQUAL(-11, coeffs[1]);
  LONGS_EQUAL(42, coeffs[4]);
  LONGS_EQUAL(-18, coeffs[5]);
  LONGS_EQUAL(-10, coeffs[2]);  // level 0 detail untouched
  check_band(plane.band(1, Channel::kDiagonal), 1, 1, 1, 1);
}

TEST(Haar, BandsOfAFlightImageWithOddHeight) {
  // GIVEN a 256 x 243 image  WHEN three levels are computed  THEN odd lengths keep their last
  // sample in the low band: 243 -> 122 + 121, 122 -> 61 + 61, 61 -> 31 + 30
  const auto img = random_image(256, 243, 7);
  WaveletPlane plane{};
  CHECK(WaveletStatus::kOk ==
        haar_forward(GreyView{img.data(), 256, 243}, 3, coeffs, 256 * 243, line, 256, &plane));
  check_band(plane.band(0, Channel::kVertical), 128, 0, 128, 122);
  check_band(plane.band(0, Channel::kHorizontal), 0, 122, 128, 121);
  check_band(plane.band(1, Channel::kDiagonal), 64, 61, 64, 61);
  check_band(plane.band(2, Channel::kHorizontal), 0, 31, 32, 30);
  check_band(plane.approximation(), 0, 0, 32, 31);
}

TEST(Haar, InverseIsExactForEveryLevelAndOddSizes) {
  // GIVEN random images of even and odd sizes
  const int sizes[][2] = {{256, 243}, {37, 23}, {5, 9}, {64, 64}};
  for (const auto& size : sizes) {
    const auto img = random_image(size[0], size[1], static_cast<std::uint32_t>(size[0] * 31));
    const std::uint8_t max_levels = size[0] < 8 ? 2 : 5;
    for (std::uint8_t levels = 1; levels <= max_levels; ++levels) {
      WaveletPlane plane{};
      // WHEN decomposed and inverted
      CHECK(WaveletStatus::kOk ==
            haar_forward(GreyView{img.data(), static_cast<std::uint16_t>(size[0]),
                                  static_cast<std::uint16_t>(size[1])},
                         levels, coeffs, 256 * 243, line, 256, &plane));
      std::vector<std::uint8_t> back(img.size(), 0);
      haar_inverse(plane, line, 256, back.data());
      // THEN every pixel comes back
      CHECK(std::memcmp(img.data(), back.data(), img.size()) == 0);
    }
  }
}

TEST(Haar, CoefficientsStayInsideNineBits) {
  // GIVEN the worst case, a 0/255 checkerboard  WHEN decomposed  THEN |W| <= 510 (fits int16)
  std::vector<std::uint8_t> img(64 * 64);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      img[static_cast<std::size_t>(y * 64 + x)] = ((x + y) & 1) != 0 ? 255 : 0;
    }
  }
  WaveletPlane plane{};
  CHECK(WaveletStatus::kOk ==
        haar_forward(GreyView{img.data(), 64, 64}, 4, coeffs, 256 * 243, line, 256, &plane));
  int largest = 0;
  for (int i = 0; i < 64 * 64; ++i) {
    largest = coeffs[i] > largest ? coeffs[i] : (-coeffs[i] > largest ? -coeffs[i] : largest);
  }
  LONGS_EQUAL(510, largest);
}

TEST(Haar, RefusesBadLevelsAndSmallBuffers) {
  const auto img = random_image(16, 16, 3);
  WaveletPlane plane{};
  const GreyView view{img.data(), 16, 16};
  // GIVEN zero levels, too many levels for the size, or too many for the configuration
  CHECK(WaveletStatus::kBadLevels == haar_forward(view, 0, coeffs, 256, line, 16, &plane));
  CHECK(WaveletStatus::kBadLevels == haar_forward(view, 5, coeffs, 256, line, 16, &plane));
  CHECK(WaveletStatus::kBadLevels == haar_forward(view, 7, coeffs, 256, line, 16, &plane));
  // GIVEN buffers smaller than the image  THEN kTooLarge
  CHECK(WaveletStatus::kTooLarge == haar_forward(view, 2, coeffs, 255, line, 16, &plane));
  CHECK(WaveletStatus::kTooLarge == haar_forward(view, 2, coeffs, 256, line, 15, &plane));
  CHECK(WaveletStatus::kOk == haar_forward(view, 4, coeffs, 256, line, 16, &plane));
}
