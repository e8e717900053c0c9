#include <cmath>
#include <cstdint>
#include <vector>

#include "fsw/stereo/ncc.hpp"
#include "synthetic_texture.hpp"

// CppUTest last: its leak-detection macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::stereo;

namespace {

constexpr int kW = 64;
constexpr int kH = 48;

std::vector<std::uint8_t> noise_image(std::uint32_t seed) {
  std::vector<std::uint8_t> img(kW * kH);
  for (auto& p : img) {
    seed = seed * 1664525U + 1013904223U;
    p = static_cast<std::uint8_t>(seed >> 24);
  }
  return img;
}

NccTerms terms_between(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                       int xb, int yb) {
  return ncc_terms(window_sums(a, xa, ya), window_sums(b, xb, yb), cross_sum(a, xa, ya, b, xb, yb));
}

// S by the textbook formula (eqs. (2)-(4)) in double, as the reference.
double reference_score(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                       int xb, int yb) {
  double ma = 0.0;
  double mb = 0.0;
  for (int j = -3; j <= 3; ++j) {
    for (int i = -3; i <= 3; ++i) {
      ma += a.at(xa + i, ya + j);
      mb += b.at(xb + i, yb + j);
    }
  }
  ma /= 49.0;
  mb /= 49.0;
  double cov = 0.0;
  double va = 0.0;
  double vb = 0.0;
  for (int j = -3; j <= 3; ++j) {
    for (int i = -3; i <= 3; ++i) {
      const double da = a.at(xa + i, ya + j) - ma;
      const double db = b.at(xb + i, yb + j) - mb;
      cov += da * db;
      va += da * da;
      vb += db * db;
    }
  }
  return cov / std::sqrt(va * vb);
}

// The sums of column `c` over the 7 rows from `top`, by the plain loop.
WindowSums plain_column(const imaging::GreyView& v, int c, int top) {
  WindowSums s{0, 0};
  for (int j = 0; j < 7; ++j) {
    const std::uint32_t p = v.at(c, top + j);
    s.sum += p;
    s.sum_sq += p * p;
  }
  return s;
}

}  // namespace

TEST_GROUP(Ncc){};

TEST(Ncc, IdenticalWindowsScoreOne) {
  // GIVEN one image  WHEN a window is correlated with itself  THEN S = 1 exactly
  const auto img = noise_image(1);
  const imaging::GreyView v{img.data(), kW, kH};
  const NccTerms t = terms_between(v, v.width_px / 2, 20, v, v.width_px / 2, 20);
  DOUBLES_EQUAL(1.0, score(t), 0.0);
  CHECK(exceeds(t, threshold_sq_q13(0.999)));
}

TEST(Ncc, InvariantToGainAndOffset) {
  // GIVEN an image b = 2 a + 10 (exact) and c = round(0.5 a + 60)
  auto a = noise_image(2);
  for (auto& p : a) {
    p = static_cast<std::uint8_t>(p / 3);  // keep 2a + 10 inside 8 bits
  }
  std::vector<std::uint8_t> b(a.size());
  std::vector<std::uint8_t> c(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    b[i] = static_cast<std::uint8_t>(2 * a[i] + 10);
    c[i] = static_cast<std::uint8_t>(std::lround(0.5 * a[i] + 60.0));
  }
  const imaging::GreyView va{a.data(), kW, kH};
  const imaging::GreyView vb{b.data(), kW, kH};
  const imaging::GreyView vc{c.data(), kW, kH};
  // THEN S(a, b) = 1 exactly and S(a, c) differs from 1 only by c's rounding
  DOUBLES_EQUAL(1.0, score(terms_between(va, 30, 20, vb, 30, 20)), 1e-15);
  DOUBLES_EQUAL(1.0, score(terms_between(va, 30, 20, vc, 30, 20)), 2e-3);
  // AND an inverted window scores -1 and never passes a threshold
  std::vector<std::uint8_t> inv(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    inv[i] = static_cast<std::uint8_t>(255 - a[i]);
  }
  const NccTerms t = terms_between(va, 30, 20, imaging::GreyView{inv.data(), kW, kH}, 30, 20);
  DOUBLES_EQUAL(-1.0, score(t), 1e-15);
  CHECK_FALSE(exceeds(t, threshold_sq_q13(0.0)));
}

TEST(Ncc, IntegerTermsMatchTheTextbookFormula) {
  // GIVEN two unrelated noise images  WHEN S is computed both ways at many positions
  const auto a = noise_image(3);
  const auto b = noise_image(4);
  const imaging::GreyView va{a.data(), kW, kH};
  const imaging::GreyView vb{b.data(), kW, kH};
  for (int y = 3; y < kH - 3; y += 5) {
    for (int x = 3; x < kW - 3; x += 3) {
      // THEN they agree to rounding
      DOUBLES_EQUAL(reference_score(va, x, y, vb, kW - 1 - x, y),
                    score(terms_between(va, x, y, vb, kW - 1 - x, y)), 1e-12);
    }
  }
}

TEST(Ncc, SquaredComparisonsAgreeWithTheScores) {
  // GIVEN correlated windows (a texture and a noisy copy)  WHEN compared as squares
  const test::SyntheticTexture tex(5);
  const auto a = tex.render(kW, kH);
  auto b = tex.render(kW, kH, 0.4, 0.0);
  const auto n = noise_image(6);
  for (std::size_t i = 0; i < b.size(); ++i) {
    b[i] = static_cast<std::uint8_t>((b[i] * 7 + n[i]) / 8);
  }
  const imaging::GreyView va{a.data(), kW, kH};
  const imaging::GreyView vb{b.data(), kW, kH};
  const double thresholds[] = {0.3, 0.5, 0.8, 0.9, 0.95};
  std::vector<NccTerms> passing;
  int above = 0;
  for (int k = 0; k < 10 * (kW - 6); ++k) {
    const int x = 3 + k % (kW - 6);
    const int row = 4 + 4 * (k / (kW - 6));
    const NccTerms t = terms_between(va, 20 + 2 * (k / (kW - 6)), row, vb, x, row);
    const double s = score(t);
    // THEN S > t exactly when exceeds() says so (away from the threshold's quantisation)
    for (double th : thresholds) {
      if (std::fabs(s - th) > 1e-4) {
        CHECK_EQUAL(s > th, exceeds(t, threshold_sq_q13(th)));
      }
    }
    if (t.covariance > 0 && k < kW - 6) {  // one reference window: the first row
      passing.push_back(t);
    }
    above += s > 0.8 ? 1 : 0;
  }
  CHECK(above >= 10);
  // AND scores_higher orders candidates as S does
  for (std::size_t i = 0; i < passing.size(); ++i) {
    for (std::size_t j = 0; j < passing.size(); ++j) {
      if (std::fabs(score(passing[i]) - score(passing[j])) > 1e-12) {
        CHECK_EQUAL(score(passing[i]) > score(passing[j]), scores_higher(passing[i], passing[j]));
      }
    }
  }
}

TEST(Ncc, ExtremeWindowsDoNotOverflow) {
  // GIVEN the largest variance a window can have (half 0, half 255) against itself
  std::vector<std::uint8_t> img(kW * kH, 0);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      img[y * kW + x] = ((x + y) & 1) != 0 ? 255 : 0;
    }
  }
  const imaging::GreyView v{img.data(), kW, kH};
  const NccTerms t = terms_between(v, 10, 10, v, 10, 10);
  // THEN the terms stay exact and S = 1 passes any threshold below 1
  CHECK(t.variance_ref > 38'000'000U);
  DOUBLES_EQUAL(1.0, score(t), 0.0);
  CHECK(exceeds(t, threshold_sq_q13(0.9999)));
  CHECK_FALSE(exceeds(t, threshold_sq_q13(1.0)));  // S > 1 never holds
  const NccTerms shifted = terms_between(v, 10, 10, v, 11, 10);
  DOUBLES_EQUAL(-1.0, score(shifted), 1e-12);
}

TEST(Ncc, SubpixelParabolaIsExactOnAParabola) {
  // GIVEN samples of S(x) = 0.9 - 0.1 (x - p)^2 at -1, 0, 1  THEN eq. (5) returns p
  for (double p : {-0.45, -0.2, 0.0, 0.13, 0.37}) {
    const auto s = [p](double x) { return 0.9 - 0.1 * (x - p) * (x - p); };
    DOUBLES_EQUAL(p, subpixel_offset(s(-1.0), s(0.0), s(1.0)), 1e-12);
  }
  // AND a flat or convex triple gives 0, a far vertex is clamped to half a pixel
  DOUBLES_EQUAL(0.0, subpixel_offset(0.5, 0.5, 0.5), 0.0);
  DOUBLES_EQUAL(0.0, subpixel_offset(0.9, 0.5, 0.9), 0.0);
  DOUBLES_EQUAL(0.5, subpixel_offset(0.1, 0.5, 0.8), 0.0);
}

TEST(Ncc, SubWindowScores) {
  // GIVEN a window identical to itself on the left half and unrelated on the right half
  auto a = noise_image(7);
  auto b = a;
  const auto other = noise_image(8);
  for (int y = 17; y <= 23; ++y) {
    for (int x = 31; x <= 33; ++x) {
      b[y * kW + x] = other[y * kW + x];
    }
  }
  const imaging::GreyView va{a.data(), kW, kH};
  const imaging::GreyView vb{b.data(), kW, kH};
  // THEN the left half (dx -3..0) scores 1 and the right half (dx 1..3) does not
  DOUBLES_EQUAL(1.0, sub_window_score(va, 30, 20, vb, 30, 20, SubWindow{-3, 0, -3, 3}, 2.0), 1e-12);
  CHECK(sub_window_score(va, 30, 20, vb, 30, 20, SubWindow{1, 3, -3, 3}, 2.0) < 0.6);
  // AND a flat part gives no evidence: it scores 1
  std::vector<std::uint8_t> flat(kW * kH, 50);
  const imaging::GreyView vf{flat.data(), kW, kH};
  DOUBLES_EQUAL(1.0, sub_window_score(va, 30, 20, vf, 30, 20, SubWindow{-3, 3, -3, 0}, 2.0), 0.0);
}

TEST(Ncc, PackedPassesGiveThePlainSums) {
  // GIVEN two noise images and one all-255 image (the largest products)
  const std::vector<std::uint8_t> a = noise_image(11);
  const std::vector<std::uint8_t> b = noise_image(12);
  const std::vector<std::uint8_t> bright(kW * kH, 255U);
  const imaging::GreyView va{a.data(), kW, kH};
  const imaging::GreyView vb{b.data(), kW, kH};
  const imaging::GreyView vw{bright.data(), kW, kH};
  // WHEN every reference window is packed and passed over windows across the other image, one
  // at a time and two neighbours at once
  for (int y = kWindowRadiusPx; y + kWindowRadiusPx < kH; y += 5) {
    for (int x = kWindowRadiusPx; x + kWindowRadiusPx < kW; x += 3) {
      const PackedWindow packed = pack_window(va, x, y);
      for (int xb = kWindowRadiusPx; xb + kWindowRadiusPx < kW; xb += 7) {
        const int top = y - kWindowRadiusPx;
        const std::uint8_t* top_left = vb.pixels + top * kW + (xb - kWindowRadiusPx);
        // THEN the cross sums are the plain ones, to the integer, and so are the last columns'
        const CandidatePass one = packed_pass_single(packed, top_left, kW);
        LONGS_EQUAL(cross_sum(va, x, y, vb, xb, y), one.cross[0]);
        LONGS_EQUAL(plain_column(vb, xb + 3, top).sum, one.last_column[0].sum);
        LONGS_EQUAL(plain_column(vb, xb + 3, top).sum_sq, one.last_column[0].sum_sq);
        if (xb + 1 + kWindowRadiusPx < kW) {
          const CandidatePass two = packed_pass_pair(packed, top_left, kW);
          for (int k = 0; k < 2; ++k) {
            LONGS_EQUAL(cross_sum(va, x, y, vb, xb + k, y), two.cross[k]);
            LONGS_EQUAL(plain_column(vb, xb + 3 + k, top).sum, two.last_column[k].sum);
            LONGS_EQUAL(plain_column(vb, xb + 3 + k, top).sum_sq, two.last_column[k].sum_sq);
          }
        }
      }
    }
  }
  const PackedWindow white = pack_window(vw, kWindowRadiusPx, kWindowRadiusPx);
  LONGS_EQUAL(49 * 255 * 255, packed_pass_single(white, bright.data(), kW).cross[0]);
  const CandidatePass two = packed_pass_pair(white, bright.data(), kW);
  LONGS_EQUAL(49 * 255 * 255, two.cross[0]);
  LONGS_EQUAL(49 * 255 * 255, two.cross[1]);
  LONGS_EQUAL(7 * 255, two.last_column[1].sum);
  LONGS_EQUAL(7 * 255 * 255, two.last_column[1].sum_sq);
}

TEST(Ncc, HalfWindowScoresInOnePassAreTheSubWindowScores) {
  // GIVEN two noise images, one of them flat in places (parts below the spread floor)
  const std::vector<std::uint8_t> a = noise_image(21);
  std::vector<std::uint8_t> b = noise_image(22);
  for (int y = 10; y < 20; ++y) {
    for (int x = 10; x < 40; ++x) {
      b[y * kW + x] = 90U;
    }
  }
  const imaging::GreyView va{a.data(), kW, kH};
  const imaging::GreyView vb{b.data(), kW, kH};
  constexpr SubWindow kHalves[kHalfWindows] = {
      {-3, 0, -3, 3}, {0, 3, -3, 3}, {-3, 3, -3, 0}, {-3, 3, 0, 3}};
  // WHEN the four halves are scored in one pass and one by one, at many positions
  for (int y = 5; y < kH - 5; y += 3) {
    for (int x = 5; x < kW - 6; x += 4) {
      double halves[kHalfWindows];
      half_window_scores(va, x, y, vb, x + 1, y, 2.0, halves);
      // THEN the scores are the same doubles
      for (int k = 0; k < kHalfWindows; ++k) {
        DOUBLES_EQUAL(sub_window_score(va, x, y, vb, x + 1, y, kHalves[k], 2.0), halves[k], 0.0);
      }
    }
  }
}

TEST(Ncc, HalfSampleScoresInOnePassAreTheHalfSampleScores) {
  // GIVEN two noise images
  const std::vector<std::uint8_t> a = noise_image(23);
  const std::vector<std::uint8_t> b = noise_image(24);
  const imaging::GreyView va{a.data(), kW, kH};
  const imaging::GreyView vb{b.data(), kW, kH};
  // WHEN the three half samples between four windows are scored in one pass and one by one
  for (int y = 5; y < kH - 8; y += 3) {
    for (int x = 5; x < kW - 8; x += 4) {
      for (const int step : {0, 1}) {
        double h[kHalfSamples];
        CHECK(half_sample_scores(va, x, y, vb, x, y, step, 1 - step, h));
        // THEN the scores are the same doubles
        for (int i = 0; i < kHalfSamples; ++i) {
          DOUBLES_EQUAL(
              half_sample_score(va, x, y, vb, x + i * step, y + i * (1 - step), step, 1 - step),
              h[i], 0.0);
        }
      }
    }
  }
  // AND backward steps too
  for (int x = 12; x < kW - 8; x += 5) {
    double h[kHalfSamples];
    CHECK(half_sample_scores(va, x, 9, vb, x, 9, -1, 0, h));
    for (int i = 0; i < kHalfSamples; ++i) {
      DOUBLES_EQUAL(half_sample_score(va, x, 9, vb, x - i, 9, -1, 0), h[i], 0.0);
    }
  }
  // AND when a window does not fit (the first, the last, a backward one's last, the reference)
  // there are none, and `scores` is left as it was
  const int cases[4][4] = {{10, 2, 1, 0}, {10, kW - 6, 1, 0}, {10, 5, -1, 0}, {2, 20, 1, 0}};
  for (const auto& c : cases) {
    double h[kHalfSamples] = {7.0, 7.0, 7.0};
    CHECK_FALSE(half_sample_scores(va, c[0], 10, vb, c[1], 10, c[2], c[3], h));
    for (const double v : h) {
      DOUBLES_EQUAL(7.0, v, 0.0);
    }
  }
}
