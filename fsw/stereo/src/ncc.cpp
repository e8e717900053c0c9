#include "fsw/stereo/ncc.hpp"

#include <cmath>

#include "platform/assert.hpp"

namespace rovernav::stereo {

namespace {
constexpr int kSide = 2 * kWindowRadiusPx + 1;
static_assert(kSide * kSide == static_cast<int>(kWindowPixels), "7x7 window");
// 49 * 255^2 * 49 < 2^31: the scaled terms fit 32 bits; their squares times 2^13 fit 64 bits.
static_assert(std::uint64_t{kWindowPixels} * kWindowPixels * 255U * 255U < (std::uint64_t{1} << 31),
              "scaled NCC terms must fit 32 bits");

// 64 x 32 -> 96-bit product as (high 64, low 32).
struct Wide {
  std::uint64_t high;
  std::uint32_t low;
};

Wide multiply(std::uint64_t a, std::uint32_t b) {
  const std::uint64_t lo = (a & 0xFFFFFFFFULL) * b;
  const std::uint64_t hi = (a >> 32U) * b;
  return Wide{hi + (lo >> 32U), static_cast<std::uint32_t>(lo & 0xFFFFFFFFULL)};
}
// Sums of two paired samples and of their squares and products (64 bits: exact for any window).
struct PairSums {
  std::int64_t sa = 0;
  std::int64_t sb = 0;
  std::int64_t saa = 0;
  std::int64_t sbb = 0;
  std::int64_t sab = 0;
  void add(std::int64_t va, std::int64_t vb) {
    sa += va;
    sb += vb;
    saa += va * va;
    sbb += vb * vb;
    sab += va * vb;
  }
  // n^2 times each sample's variance, over n pairs.
  double var_a(std::int64_t n) const { return static_cast<double>(n * saa - sa * sa); }
  double var_b(std::int64_t n) const { return static_cast<double>(n * sbb - sb * sb); }
  // The correlation coefficient, or `flat` when either side has no variance.
  double correlation(std::int64_t n, double flat) const {
    const double va = var_a(n);
    const double vb = var_b(n);
    if (!(va > 0.0) || !(vb > 0.0)) {
      return flat;
    }
    return static_cast<double>(n * sab - sa * sb) / std::sqrt(va * vb);
  }
};
}  // namespace

WindowSums window_sums(const imaging::GreyView& image, int x, int y) {
  std::uint32_t sum = 0;
  std::uint32_t sum_sq = 0;
  for (int j = -kWindowRadiusPx; j <= kWindowRadiusPx; ++j) {
    const std::uint8_t* row = &image.pixels[static_cast<std::size_t>(y + j) * image.width_px +
                                            static_cast<std::size_t>(x - kWindowRadiusPx)];
    for (int i = 0; i < kSide; ++i) {
      const std::uint32_t v = row[i];
      sum += v;
      sum_sq += v * v;
    }
  }
  return WindowSums{sum, sum_sq};
}

std::uint32_t cross_sum(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                        int xb, int yb) {
  std::uint32_t sum = 0;
  for (int j = -kWindowRadiusPx; j <= kWindowRadiusPx; ++j) {
    const std::uint8_t* ra = &a.pixels[static_cast<std::size_t>(ya + j) * a.width_px +
                                       static_cast<std::size_t>(xa - kWindowRadiusPx)];
    const std::uint8_t* rb = &b.pixels[static_cast<std::size_t>(yb + j) * b.width_px +
                                       static_cast<std::size_t>(xb - kWindowRadiusPx)];
    for (int i = 0; i < kSide; ++i) {
      sum += static_cast<std::uint32_t>(ra[i]) * rb[i];
    }
  }
  return sum;
}

PackedWindow pack_window(const imaging::GreyView& image, int x, int y) {
  PackedWindow packed{};
  for (int j = 0; j < kSide; ++j) {
    const std::uint8_t* r =
        &image.pixels[static_cast<std::size_t>(y - kWindowRadiusPx + j) * image.width_px +
                      static_cast<std::size_t>(x - kWindowRadiusPx)];
    const auto pair = [](std::uint32_t lo, std::uint32_t hi) { return lo | (hi << 16U); };
    packed.lanes[j][0] = pair(r[0], r[2]);
    packed.lanes[j][1] = pair(r[1], r[3]);
    packed.lanes[j][2] = pair(0U, r[5]);  // pixel 3 is counted in the first load
    packed.lanes[j][3] = pair(r[4], r[6]);
  }
  return packed;
}

std::uint32_t scaled_variance(const WindowSums& sums) {
  return kWindowPixels * sums.sum_sq - sums.sum * sums.sum;
}

NccTerms ncc_terms(const WindowSums& ref, const WindowSums& cand, std::uint32_t cross) {
  const std::int64_t cov = static_cast<std::int64_t>(kWindowPixels) * cross -
                           static_cast<std::int64_t>(ref.sum) * cand.sum;
  return NccTerms{static_cast<std::int32_t>(cov), scaled_variance(ref), scaled_variance(cand)};
}

std::uint32_t threshold_sq_q13(double threshold) {
  RN_ASSERT(threshold >= 0.0 && threshold <= 1.0);
  return static_cast<std::uint32_t>(threshold * threshold * (1U << kThresholdFractionBits) + 0.5);
}

bool exceeds(const NccTerms& terms, std::uint32_t threshold_sq_q13) {
  if (terms.covariance <= 0) {
    return false;
  }
  const std::uint64_t cov = static_cast<std::uint64_t>(terms.covariance);
  const std::uint64_t lhs = (cov * cov) << kThresholdFractionBits;
  const std::uint64_t vv = std::uint64_t{terms.variance_ref} * terms.variance_cand;
  // vv < 2^52 and t^2_q13 <= 2^13: compare in 96 bits to be exact for any threshold.
  const Wide rhs = multiply(vv, threshold_sq_q13);
  return rhs.high < (lhs >> 32U) ||
         (rhs.high == (lhs >> 32U) && rhs.low < static_cast<std::uint32_t>(lhs & 0xFFFFFFFFULL));
}

bool scores_higher(const NccTerms& a, const NccTerms& b) {
  RN_ASSERT(a.covariance > 0 && b.covariance > 0);
  const std::uint64_t ca = static_cast<std::uint64_t>(a.covariance);
  const std::uint64_t cb = static_cast<std::uint64_t>(b.covariance);
  const Wide lhs = multiply(ca * ca, b.variance_cand);
  const Wide rhs = multiply(cb * cb, a.variance_cand);
  return lhs.high > rhs.high || (lhs.high == rhs.high && lhs.low > rhs.low);
}

double score(const NccTerms& terms) {
  if (terms.variance_ref == 0U || terms.variance_cand == 0U) {
    return 0.0;
  }
  return static_cast<double>(terms.covariance) /
         std::sqrt(static_cast<double>(terms.variance_ref) *
                   static_cast<double>(terms.variance_cand));
}

double sub_window_score(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                        int xb, int yb, const SubWindow& part, double min_stddev_grey) {
  RN_ASSERT(part.dx0 >= -kWindowRadiusPx && part.dx1 <= kWindowRadiusPx && part.dx0 <= part.dx1);
  RN_ASSERT(part.dy0 >= -kWindowRadiusPx && part.dy1 <= kWindowRadiusPx && part.dy0 <= part.dy1);
  PairSums sums;
  for (int j = part.dy0; j <= part.dy1; ++j) {
    for (int i = part.dx0; i <= part.dx1; ++i) {
      sums.add(a.at(xa + i, ya + j), b.at(xb + i, yb + j));
    }
  }
  const std::int64_t n = (part.dx1 - part.dx0 + 1) * (part.dy1 - part.dy0 + 1);
  const double floor = static_cast<double>(n * n) * min_stddev_grey * min_stddev_grey;
  if (sums.var_a(n) <= floor || sums.var_b(n) <= floor) {
    return 1.0;
  }
  return sums.correlation(n, 1.0);
}

double half_sample_score(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                         int xb, int yb, int step_x, int step_y) {
  RN_ASSERT(step_x >= -1 && step_x <= 1 && step_y >= -1 && step_y <= 1);
  if (!window_fits(a, xa, ya) || !window_fits(b, xb, yb) ||
      !window_fits(b, xb + step_x, yb + step_y)) {
    return -2.0;
  }
  // Twice the interpolated grey value, 0..510: NCC does not see the factor.
  PairSums sums;
  for (int j = -kWindowRadiusPx; j <= kWindowRadiusPx; ++j) {
    for (int i = -kWindowRadiusPx; i <= kWindowRadiusPx; ++i) {
      sums.add(a.at(xa + i, ya + j),
               std::int64_t{b.at(xb + i, yb + j)} + b.at(xb + step_x + i, yb + step_y + j));
    }
  }
  return sums.correlation(kWindowPixels, 0.0);
}

double subpixel_offset(double s_minus, double s_centre, double s_plus) {
  const double curvature = s_minus + s_plus - 2.0 * s_centre;
  if (!(curvature < 0.0)) {
    return 0.0;
  }
  const double delta = (s_minus - s_plus) / (2.0 * curvature);  // eq. (5)
  return delta > 0.5 ? 0.5 : (delta < -0.5 ? -0.5 : delta);
}

}  // namespace rovernav::stereo
