#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "fsw/stereo/epipolar.hpp"
#include "fsw/stereo/matcher.hpp"
#include "synthetic_texture.hpp"

// CppUTest last: its leak-detection macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::stereo;

namespace {

constexpr int kW = 160;
constexpr int kH = 80;

// A geometry whose back regions are shifted: the back match cannot land on the start.
class InconsistentGeometry final : public EpipolarGeometry {
 public:
  explicit InconsistentGeometry(const RectifiedGeometry& inner) : inner_(inner) {}
  bool right_region(const Eigen::Vector2d& left_px, SearchRegion* region) const override {
    return inner_.right_region(left_px, region);
  }
  bool left_region(const Eigen::Vector2d& right_px, SearchRegion* region) const override {
    return inner_.left_region(right_px + Eigen::Vector2d(30, 0), region);
  }

 private:
  const RectifiedGeometry& inner_;
};

MatchConfig match_config(bool uniqueness, bool left_right) {
  MatchConfig c = default_match_config();
  c.uniqueness_test = uniqueness;
  c.left_right_check = left_right;
  return c;
}

}  // namespace

TEST_GROUP(Matcher) {
  Matcher matcher;
  RectifiedGeometry geometry;
};

TEST(Matcher, RecoversAFractionalColumnShiftWithinFiveHundredthsOfAPixel) {
  // GIVEN a texture with detail at the window's scale (wavelengths 3-8 px) and right images
  // shifted by fractional disparities
  for (double disparity : {12.3, 7.5, 20.85, 15.1}) {
    const test::SyntheticTexture tex(11);
    const auto left = tex.render(kW, kH);
    const auto right = tex.render(kW, kH, disparity, 0.0);
    const imaging::GreyView l{left.data(), kW, kH};
    const imaging::GreyView r{right.data(), kW, kH};
    CHECK(matcher.configure(default_match_config()));
    CHECK(geometry.configure(RectifiedConfig{0.0, 30.0, 0, 0}));
    double sum = 0.0;
    double sum_sq = 0.0;
    int integer_off = 0;
    int matched = 0;
    // WHEN points across the image are matched
    for (int y = 10; y < kH - 10; y += 4) {
      for (int x = 40; x < kW - 10; x += 5) {
        Match m{};
        if (matcher.match(l, r, geometry, x, y, &m) != MatchOutcome::kAccepted) {
          continue;
        }
        ++matched;
        const double error = (x - m.right_px.x()) - disparity;
        sum += error;
        sum_sq += error * error;
        integer_off += std::fabs(m.right_x_px - (x - disparity)) > 0.5 + 1e-9 ? 1 : 0;
        DOUBLES_EQUAL(y, m.right_px.y(), 0.0);  // rows of a rectified pair stay exact
      }
    }
    // THEN the integer match is right everywhere, and with eq. (5) the disparity comes back
    // without bias (mean error) and with an RMS error within 0.05 px. (Per point the parabola's
    // error reaches ~0.15 px where the window's correlation peak is lopsided.)
    CHECK(matched > 300);  // of 330 points
    LONGS_EQUAL(0, integer_off);
    const double mean = sum / matched;
    const double rms = std::sqrt(sum_sq / matched);
    CHECK(std::fabs(mean) < 0.03);
    CHECK(rms < 0.05);
  }
}

TEST(Matcher, SubpixelBeatsTheIntegerMatch) {
  // GIVEN a disparity of 9.4 px (integer matching is off by 0.4 px everywhere)
  const test::SyntheticTexture tex(16);
  const auto left = tex.render(kW, kH);
  const auto right = tex.render(kW, kH, 9.4, 0.0);
  const imaging::GreyView l{left.data(), kW, kH};
  const imaging::GreyView r{right.data(), kW, kH};
  CHECK(matcher.configure(default_match_config()));
  CHECK(geometry.configure(RectifiedConfig{0.0, 20.0, 0, 0}));
  double sub_sq = 0.0;
  double int_sq = 0.0;
  int n = 0;
  for (int y = 10; y < kH - 10; y += 5) {
    for (int x = 30; x < kW - 10; x += 6) {
      Match m{};
      if (matcher.match(l, r, geometry, x, y, &m) == MatchOutcome::kAccepted) {
        sub_sq += std::pow(x - m.right_px.x() - 9.4, 2);
        int_sq += std::pow(x - m.right_x_px - 9.4, 2);
        ++n;
      }
    }
  }
  // THEN eq. (5) cuts the RMS error several times
  CHECK(n > 200);
  CHECK(std::sqrt(sub_sq / n) < 0.25 * std::sqrt(int_sq / n));
}

TEST(Matcher, ErrorCancellingTakesOutThePullTowardWholePixels) {
  // GIVEN disparities 10.0, 10.1 ... 10.9 px of a fine texture (wavelengths 3-6 px, where the
  // parabola of eq. (5) fits the correlation peak worst)
  const test::SyntheticTexture tex(23, 24, 3.0, 6.0);
  const auto left = tex.render(kW, kH);
  CHECK(geometry.configure(RectifiedConfig{0.0, 20.0, 0, 0}));
  double worst_bias_px[2] = {0.0, 0.0};  // eq. (5) alone, then with error cancelling
  double sum_sq_px[2] = {0.0, 0.0};
  int count[2] = {0, 0};
  for (int cancel = 0; cancel < 2; ++cancel) {
    MatchConfig c = default_match_config();
    c.subpixel_error_cancel = cancel == 1;
    CHECK(matcher.configure(c));
    for (int tenth = 0; tenth < 10; ++tenth) {
      const double disparity = 10.0 + 0.1 * tenth;
      const auto right = tex.render(kW, kH, disparity, 0.0);
      const imaging::GreyView l{left.data(), kW, kH};
      const imaging::GreyView r{right.data(), kW, kH};
      // WHEN points across the image are matched
      double sum = 0.0;
      int n = 0;
      for (int y = 10; y < kH - 10; y += 3) {
        for (int x = 30; x < kW - 10; x += 3) {
          Match m{};
          if (matcher.match(l, r, geometry, x, y, &m) == MatchOutcome::kAccepted) {
            const double error = (x - m.right_px.x()) - disparity;
            sum += error;
            sum_sq_px[cancel] += error * error;
            ++n;
          }
        }
      }
      CHECK(n > 600);  // of 800 points
      count[cancel] += n;
      worst_bias_px[cancel] = std::fmax(worst_bias_px[cancel], std::fabs(sum / n));
    }
  }
  const double rms_px[2] = {std::sqrt(sum_sq_px[0] / count[0]), std::sqrt(sum_sq_px[1] / count[1])};
  std::printf("\n  pixel locking: worst mean error %.4f px -> %.4f px, rms %.4f px -> %.4f px\n",
              worst_bias_px[0], worst_bias_px[1], rms_px[0], rms_px[1]);
  // THEN eq. (5) alone pulls the mean disparity toward whole pixels by a few hundredths of a
  // pixel at some fraction, and cancelling takes out most of that pull and of the RMS error
  CHECK(worst_bias_px[0] > 0.02);
  CHECK(worst_bias_px[1] < 0.5 * worst_bias_px[0]);
  CHECK(rms_px[1] < 0.8 * rms_px[0]);
}

TEST(Matcher, RecoversAFractionalRowShiftWithARowBand) {
  // GIVEN a right image shifted by 9 columns and 0.3 rows, a search band of 2 rows
  const test::SyntheticTexture tex(12);
  const auto left = tex.render(kW, kH);
  const auto right = tex.render(kW, kH, 9.0, 0.3);
  const imaging::GreyView l{left.data(), kW, kH};
  const imaging::GreyView r{right.data(), kW, kH};
  CHECK(matcher.configure(default_match_config()));
  CHECK(geometry.configure(RectifiedConfig{0.0, 20.0, 2, 0}));
  double ex = 0.0;
  double ey = 0.0;
  double ey_sq = 0.0;
  int matched = 0;
  for (int y = 10; y < kH - 10; y += 4) {
    for (int x = 30; x < kW - 10; x += 5) {
      Match m{};
      if (matcher.match(l, r, geometry, x, y, &m) == MatchOutcome::kAccepted) {
        ++matched;
        LONGS_EQUAL(y, m.right_y_px);
        ex += m.right_px.x() - (x - 9.0);
        ey += m.right_px.y() - (y - 0.3);
        ey_sq += std::pow(m.right_px.y() - (y - 0.3), 2);
      }
    }
  }
  // THEN the rows are refined too: the mean row and column errors stay within 0.05 px, the
  // row RMS within 0.1 px (the separable fit of eq. (5) samples each axis off the other's peak)
  CHECK(matched > 300);
  CHECK(std::fabs(ex / matched) < 0.05);
  CHECK(std::fabs(ey / matched) < 0.05);
  CHECK(std::sqrt(ey_sq / matched) < 0.1);
}

TEST(Matcher, UniquenessTestRejectsRepetitiveTexture) {
  // GIVEN vertical stripes of period 10 px and a disparity range of 40 px (4 equal peaks)
  std::vector<std::uint8_t> img(kW * kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      img[y * kW + x] = static_cast<std::uint8_t>(128 + 90 * std::sin(2 * 3.14159265 * x / 10.0));
    }
  }
  const imaging::GreyView v{img.data(), kW, kH};
  CHECK(geometry.configure(RectifiedConfig{0.0, 40.0, 0, 0}));
  Match m{};
  // WHEN matched with the uniqueness test  THEN not unique; without it, accepted
  CHECK(matcher.configure(match_config(true, false)));
  CHECK(MatchOutcome::kNotUnique == matcher.match(v, v, geometry, 100, 40, &m));
  CHECK(matcher.configure(match_config(false, false)));
  CHECK(MatchOutcome::kAccepted == matcher.match(v, v, geometry, 100, 40, &m));
}

TEST(Matcher, LeftRightCheckRejectsAnInconsistentBackMatch) {
  // GIVEN a geometry whose back search looks 30 px away from the start
  const test::SyntheticTexture tex(13);
  const auto left = tex.render(kW, kH);
  const auto right = tex.render(kW, kH, 10.0, 0.0);
  const imaging::GreyView l{left.data(), kW, kH};
  const imaging::GreyView r{right.data(), kW, kH};
  CHECK(geometry.configure(RectifiedConfig{0.0, 20.0, 0, 0}));
  const InconsistentGeometry bad(geometry);
  Match m{};
  // THEN the check rejects the match; without the check it is accepted at the right place
  CHECK(matcher.configure(match_config(true, true)));
  CHECK(MatchOutcome::kLeftRightMismatch == matcher.match(l, r, bad, 80, 40, &m));
  CHECK(MatchOutcome::kAccepted == matcher.match(l, r, geometry, 80, 40, &m));
  CHECK(matcher.configure(match_config(true, false)));
  CHECK(MatchOutcome::kAccepted == matcher.match(l, r, bad, 80, 40, &m));
  LONGS_EQUAL(70, m.right_x_px);
  DOUBLES_EQUAL(70.0, m.right_px.x(), 0.15);  // eq. (5) on one lopsided peak: see above
}

TEST(Matcher, DisparityOutsideTheRangeIsNotMatched) {
  // GIVEN a true disparity of 25 px
  const test::SyntheticTexture tex(14);
  const auto left = tex.render(kW, kH);
  const auto right = tex.render(kW, kH, 25.0, 0.0);
  const imaging::GreyView l{left.data(), kW, kH};
  const imaging::GreyView r{right.data(), kW, kH};
  CHECK(matcher.configure(match_config(true, true)));
  int outcomes[2][static_cast<int>(MatchOutcome::kCount)] = {};
  int tried = 0;
  // WHEN searched with a range that stops at 20 px, and with one that holds 25 px
  for (int pass = 0; pass < 2; ++pass) {
    CHECK(geometry.configure(RectifiedConfig{0.0, pass == 0 ? 20.0 : 30.0, 0, 0}));
    for (int y = 10; y < kH - 10; y += 6) {
      for (int x = 40; x < kW - 10; x += 7) {
        Match m{};
        ++outcomes[pass][static_cast<int>(matcher.match(l, r, geometry, x, y, &m))];
        tried += pass == 0 ? 1 : 0;
      }
    }
  }
  // THEN with the short range almost nothing is accepted (a random texture has rare chance
  // matches: at most 3 %); with the full range nearly everything is accepted
  const int accepted = static_cast<int>(MatchOutcome::kAccepted);
  CHECK(tried == 160);
  CHECK(outcomes[0][accepted] * 100 <= 3 * tried);
  CHECK(outcomes[1][accepted] * 100 >= 95 * tried);
}

TEST(Matcher, PeakJustOutsideTheRangeIsOnTheBorder) {
  // GIVEN a true disparity of 20.7 px and a range that stops at 20 px
  const test::SyntheticTexture tex(17);
  const auto left = tex.render(kW, kH);
  const auto right = tex.render(kW, kH, 20.7, 0.0);
  const imaging::GreyView l{left.data(), kW, kH};
  const imaging::GreyView r{right.data(), kW, kH};
  CHECK(matcher.configure(match_config(true, true)));
  CHECK(geometry.configure(RectifiedConfig{0.0, 20.0, 0, 0}));
  int on_border = 0;
  int accepted = 0;
  for (int y = 10; y < kH - 10; y += 6) {
    for (int x = 40; x < kW - 10; x += 7) {
      Match m{};
      const MatchOutcome o = matcher.match(l, r, geometry, x, y, &m);
      on_border += o == MatchOutcome::kPeakOnBorder ? 1 : 0;
      accepted += o == MatchOutcome::kAccepted ? 1 : 0;
    }
  }
  // THEN nothing is accepted: where the score 0.7 px off the peak still passes the threshold,
  // it sits on the last column, rises beyond it, and is rejected as a peak on the border
  CHECK(on_border >= 10);  // 26 of 160 here; the rest score below the threshold 0.7 px off
  LONGS_EQUAL(0, accepted);
}

TEST(Matcher, HalfWindowTestRejectsWindowsAcrossADepthEdge) {
  // GIVEN a strongly textured foreground (x < 80, disparity 12) beside a weaker background
  // (disparity 4): windows of background pixels just right of the edge carry the foreground's
  // texture (foreground fattening)
  const test::SyntheticTexture fg(18);
  const test::SyntheticTexture bg(19);
  std::vector<std::uint8_t> left(kW * kH);
  std::vector<std::uint8_t> right(kW * kH);
  const auto bg_at = [&](double u, double y) { return 128.0 + 0.3 * (bg.at(u, y) - 128.0); };
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      left[y * kW + x] = test::SyntheticTexture::to_grey(x < 80 ? fg.at(x, y) : bg_at(x, y));
      right[y * kW + x] =
          test::SyntheticTexture::to_grey(x + 12 < 80 ? fg.at(x + 12, y) : bg_at(x + 4, y));
    }
  }
  const imaging::GreyView l{left.data(), kW, kH};
  const imaging::GreyView r{right.data(), kW, kH};
  CHECK(geometry.configure(RectifiedConfig{0.0, 20.0, 0, 0}));
  int fattened[2] = {0, 0};
  int half_rejected = 0;
  int far_right[2] = {0, 0};
  // WHEN the pixels 1-2 px right of the edge, and pixels far from it, are matched without and
  // with the half-window test
  for (int pass = 0; pass < 2; ++pass) {
    MatchConfig c = default_match_config();
    c.half_window_test = pass == 1;
    CHECK(matcher.configure(c));
    for (int y = 8; y < kH - 8; ++y) {
      for (int x : {81, 82}) {
        Match m{};
        const MatchOutcome o = matcher.match(l, r, geometry, x, y, &m);
        fattened[pass] +=
            o == MatchOutcome::kAccepted && std::fabs(x - m.right_px.x() - 12.0) < 1.0;
        half_rejected += o == MatchOutcome::kHalfWindowMismatch ? 1 : 0;
      }
      Match m{};
      if (matcher.match(l, r, geometry, 110, y, &m) == MatchOutcome::kAccepted &&
          std::fabs(110 - m.right_px.x() - 4.0) < 0.5) {
        ++far_right[pass];
      }
    }
  }
  // THEN without the test some take the foreground's disparity; with it none do, and pixels
  // away from the edge keep their matches
  CHECK(fattened[0] >= 10);
  LONGS_EQUAL(0, fattened[1]);
  CHECK(half_rejected >= fattened[0]);
  CHECK(far_right[0] >= 60);
  LONGS_EQUAL(far_right[0], far_right[1]);
}

TEST(Matcher, FlatWindowsAndBordersAreRejectedBeforeSearching) {
  std::vector<std::uint8_t> flat(kW * kH, 77);
  const imaging::GreyView v{flat.data(), kW, kH};
  CHECK(matcher.configure(default_match_config()));
  CHECK(geometry.configure(RectifiedConfig{0.0, 20.0, 0, 0}));
  Match m{};
  CHECK(MatchOutcome::kFlatWindow == matcher.match(v, v, geometry, 50, 40, &m));
  CHECK(MatchOutcome::kWindowOutside == matcher.match(v, v, geometry, 2, 40, &m));
  CHECK(MatchOutcome::kWindowOutside == matcher.match(v, v, geometry, 50, kH - 3, &m));
  // GIVEN a textured left point whose whole region lies left of the right image
  const test::SyntheticTexture tex(15);
  const auto img = tex.render(kW, kH);
  const imaging::GreyView t{img.data(), kW, kH};
  CHECK(geometry.configure(RectifiedConfig{60.0, 80.0, 0, 0}));
  CHECK(MatchOutcome::kNoCandidates == matcher.match(t, t, geometry, 40, 40, &m));
}

TEST(Matcher, RejectsInvalidConfigurations) {
  MatchConfig c = default_match_config();
  c.threshold = 1.0;
  CHECK_FALSE(matcher.configure(c));
  c = default_match_config();
  c.uniqueness_ratio = 0.0;
  CHECK_FALSE(matcher.configure(c));
  c = default_match_config();
  c.min_stddev_grey = -1.0;
  CHECK_FALSE(matcher.configure(c));
  CHECK(matcher.configure(default_match_config()));
}
