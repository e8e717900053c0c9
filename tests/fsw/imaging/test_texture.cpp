#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "fsw/imaging/haar.hpp"
#include "fsw/imaging/texture.hpp"

using namespace rovernav::imaging;

namespace {

constexpr int kW = 128;
constexpr int kH = 96;

template <class F>
std::vector<std::uint8_t> make_image(F f) {
  std::vector<std::uint8_t> img(static_cast<std::size_t>(kW) * kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      img[static_cast<std::size_t>(y * kW + x)] = static_cast<std::uint8_t>(f(x, y));
    }
  }
  return img;
}

std::uint32_t hash(int x, int y) {
  std::uint32_t h =
      static_cast<std::uint32_t>(x) * 73856093U ^ static_cast<std::uint32_t>(y) * 19349663U;
  h ^= h >> 13;
  h *= 0x5bd1e995U;
  h ^= h >> 15;
  return h;
}

TextureConfig config_with_ground(PixelRect ground) {
  return TextureConfig{3, 3, ground, 16, 3.0F, 8};  // a 3-sigma band
}

}  // namespace

TEST_GROUP(Texture) {
  std::int16_t coeffs[kW * kH];
  std::int16_t line[kW];
  WaveletPlane plane{};
  TextureAnalyser analyser;

  void analyse(const std::vector<std::uint8_t>& img, const TextureConfig& cfg) {
    CHECK(WaveletStatus::kOk ==
          haar_forward(GreyView{img.data(), kW, kH}, 3, coeffs, kW * kH, line, kW, &plane));
    CHECK(analyser.configure(cfg));
    CHECK(TextureStatus::kOk == analyser.analyse(&plane));
  }
};

TEST(Texture, FlatImageHasZeroSignature) {
  // GIVEN a flat image  WHEN eq. (1) is evaluated  THEN every channel is 0
  const auto img = make_image([](int, int) { return 90; });
  analyse(img, config_with_ground(PixelRect{32, 64, 96, 96}));
  const Signature s = analyser.signature(64, 40);
  LONGS_EQUAL(0, s.q4[0]);
  LONGS_EQUAL(0, s.q4[1]);
  LONGS_EQUAL(0, s.q4[2]);
}

TEST(Texture, VerticalStripesLoadOnlyTheVerticalChannel) {
  // GIVEN columns alternating 0 / 100  WHEN eq. (1) is evaluated
  const auto img = make_image([](int x, int) { return (x & 1) != 0 ? 100 : 0; });
  analyse(img, config_with_ground(PixelRect{32, 64, 96, 96}));
  const Signature s = analyser.signature(64, 40);
  // THEN level 0 has |V| = 100 everywhere, levels 1 and 2 see a flat average: (16 * 100) / 3
  LONGS_EQUAL(1600 / 3, s.q4[static_cast<int>(Channel::kVertical)]);
  LONGS_EQUAL(0, s.q4[static_cast<int>(Channel::kHorizontal)]);
  LONGS_EQUAL(0, s.q4[static_cast<int>(Channel::kDiagonal)]);
}

TEST(Texture, HorizontalStripesOfPeriodFourLoadTheHorizontalChannelAtLevelOne) {
  // GIVEN rows 0,0,100,100,...  THEN level 0 sees pairs of equal rows, level 1 sees |H| = 100
  const auto img = make_image([](int, int y) { return (y & 2) != 0 ? 100 : 0; });
  analyse(img, config_with_ground(PixelRect{32, 64, 96, 96}));
  const Signature s = analyser.signature(64, 40);
  LONGS_EQUAL(1600 / 3, s.q4[static_cast<int>(Channel::kHorizontal)]);
  LONGS_EQUAL(0, s.q4[static_cast<int>(Channel::kVertical)]);
  LONGS_EQUAL(0, s.q4[static_cast<int>(Channel::kDiagonal)]);
}

TEST(Texture, CheckerboardLoadsTheDiagonalChannel) {
  // GIVEN a 0/100 checkerboard  THEN |D| = 200 at level 0, nothing else
  const auto img = make_image([](int x, int y) { return ((x + y) & 1) != 0 ? 100 : 0; });
  analyse(img, config_with_ground(PixelRect{32, 64, 96, 96}));
  const Signature s = analyser.signature(64, 40);
  LONGS_EQUAL(3200 / 3, s.q4[static_cast<int>(Channel::kDiagonal)]);
  LONGS_EQUAL(0, s.q4[static_cast<int>(Channel::kVertical)]);
  LONGS_EQUAL(0, s.q4[static_cast<int>(Channel::kHorizontal)]);
}

TEST(Texture, CoefficientsBelowTheNoiseThresholdCountAsZero) {
  // GIVEN stripes of amplitude 2 (|V| = 2)  WHEN the threshold is 3, then 2
  const auto img = make_image([](int x, int) { return (x & 1) != 0 ? 52 : 50; });
  TextureConfig cfg = config_with_ground(PixelRect{32, 64, 96, 96});
  analyse(img, cfg);
  LONGS_EQUAL(0, analyser.signature(64, 40).q4[static_cast<int>(Channel::kVertical)]);
  cfg.noise_threshold = 2;
  analyse(img, cfg);
  LONGS_EQUAL(32 / 3, analyser.signature(64, 40).q4[static_cast<int>(Channel::kVertical)]);
}

TEST(Texture, WindowAveragesOverTheNeighbourhood) {
  // GIVEN stripes only in the right half (x >= 64)  THEN a point at the boundary sees half the
  // level-0 window (8 coefficients wide: 4 of them striped) and a point well inside sees all
  const auto img = make_image([](int x, int) { return x >= 64 && (x & 1) != 0 ? 100 : 0; });
  analyse(img, config_with_ground(PixelRect{0, 64, 32, 96}));
  const int v = static_cast<int>(Channel::kVertical);
  const std::int32_t inside = analyser.signature(100, 40).q4[v];
  const std::int32_t edge = analyser.signature(64, 40).q4[v];
  LONGS_EQUAL(0, analyser.signature(16, 40).q4[v]);
  CHECK(inside > edge);
  CHECK(edge > 0);
}

TEST(Texture, GroundBandAndInterestingPoints) {
  // GIVEN mild random ground texture everywhere and a strongly textured block (an obstacle)
  const auto img = make_image([](int x, int y) {
    const int noise = static_cast<int>(hash(x, y) % 17U);
    const bool rock = x >= 40 && x < 88 && y >= 8 && y < 48;
    return rock ? 40 + static_cast<int>(hash(x, y) % 160U) : 100 + noise;
  });
  // WHEN the ground is the bottom third
  analyse(img, config_with_ground(PixelRect{16, 64, 112, 96}));
  const GroundBand& g = analyser.ground();
  LONGS_EQUAL(12, g.windows);  // 6 x 2 windows of 16 px
  for (int c = 0; c < 3; ++c) {
    CHECK(g.low.q4[c] <= g.mean.q4[c] && g.mean.q4[c] <= g.high.q4[c]);
    CHECK(g.mean.q4[c] > 0);
  }
  // THEN the block is interesting and the rest of the ground texture is not
  CHECK(analyser.is_interesting(analyser.signature(64, 28)));
  CHECK_FALSE(analyser.is_interesting(analyser.signature(24, 40)));
  CHECK_FALSE(analyser.is_interesting(analyser.signature(104, 30)));
  // AND a flat patch (much less texture than the ground) leaves the band too
  const auto flat = make_image([](int x, int y) {
    return x < 32 && y < 32 ? 100 : 100 + static_cast<int>(hash(x, y) % 17U);
  });
  analyse(flat, config_with_ground(PixelRect{16, 64, 112, 96}));
  CHECK(analyser.is_interesting(analyser.signature(12, 12)));
  CHECK_FALSE(analyser.is_interesting(analyser.signature(80, 30)));
}

TEST(Texture, RejectsBadConfigurationAndGround) {
  TextureConfig cfg = config_with_ground(PixelRect{16, 64, 112, 96});
  cfg.levels = 0;
  CHECK_FALSE(analyser.configure(cfg));
  cfg = config_with_ground(PixelRect{16, 64, 16, 96});
  CHECK_FALSE(analyser.configure(cfg));  // empty ground
  cfg = config_with_ground(PixelRect{16, 64, 112, 96});
  cfg.band_k = 0.0F;
  CHECK_FALSE(analyser.configure(cfg));
  // GIVEN a ground region outside the image, or narrower than one window
  const auto img = make_image([](int, int) { return 0; });
  CHECK(WaveletStatus::kOk ==
        haar_forward(GreyView{img.data(), kW, kH}, 3, coeffs, kW * kH, line, kW, &plane));
  CHECK(analyser.configure(config_with_ground(PixelRect{16, 64, 112, 97})));
  CHECK(TextureStatus::kGroundOutside == analyser.analyse(&plane));
  CHECK(analyser.configure(config_with_ground(PixelRect{16, 64, 31, 96})));
  CHECK(TextureStatus::kNoGroundWindow == analyser.analyse(&plane));
  TextureConfig four = config_with_ground(PixelRect{16, 64, 112, 96});
  four.levels = 4;
  CHECK(analyser.configure(four));
  CHECK(TextureStatus::kLevelsMismatch == analyser.analyse(&plane));
}

TEST(Texture, SignaturesAreEqOneOnTheDecompositionAndASecondAnalysisIsRefused) {
  // GIVEN a random image, its decomposition kept aside
  const auto img = make_image([](int x, int y) { return static_cast<int>(hash(x, y) % 256U); });
  CHECK(WaveletStatus::kOk ==
        haar_forward(GreyView{img.data(), kW, kH}, 3, coeffs, kW * kH, line, kW, &plane));
  const std::vector<std::int16_t> original(coeffs, coeffs + kW * kH);
  const WaveletPlane decomposition = plane;
  const TextureConfig cfg = config_with_ground(PixelRect{16, 64, 112, 96});
  CHECK(analyser.configure(cfg));
  CHECK(TextureStatus::kOk == analyser.analyse(&plane));
  // THEN every signature is eq. (1) summed on the coefficients themselves: per level the mean
  // thresholded |W| of the window (8 >> l wide, clipped to the band), averaged over the levels
  for (int y = 0; y < kH; y += 3) {
    for (int x = 0; x < kW; x += 5) {
      const Signature s =
          analyser.signature(static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(y));
      for (int c = 0; c < static_cast<int>(kChannelCount); ++c) {
        std::int32_t total_q4 = 0;
        std::int32_t used = 0;
        for (int l = 0; l < 3; ++l) {
          const BandRect band =
              decomposition.band(static_cast<std::uint8_t>(l), static_cast<Channel>(c));
          const int n = 8 >> l;
          const int i0 = std::max(0, (x >> (l + 1)) - n / 2);
          const int j0 = std::max(0, (y >> (l + 1)) - n / 2);
          const int i1 = std::min<int>(band.width, (x >> (l + 1)) - n / 2 + n);
          const int j1 = std::min<int>(band.height, (y >> (l + 1)) - n / 2 + n);
          if (i1 <= i0 || j1 <= j0) {
            continue;
          }
          std::int32_t sum = 0;
          for (int j = j0; j < j1; ++j) {
            for (int i = i0; i < i1; ++i) {
              const int w = original[static_cast<std::size_t>((band.y0 + j) * kW + band.x0 + i)];
              sum += std::abs(w) >= cfg.noise_threshold ? std::abs(w) : 0;
            }
          }
          total_q4 += sum * 16 / ((i1 - i0) * (j1 - j0));
          ++used;
        }
        LONGS_EQUAL(used > 0 ? total_q4 / used : 0, s.q4[c]);
      }
    }
  }
  // AND the plane now holds running sums, so it is no decomposition to analyse again
  LONGS_EQUAL(0, plane.levels);
  CHECK(TextureStatus::kLevelsMismatch == analyser.analyse(&plane));
}
