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

using detail::multiply;
using detail::Wide;

// Sums of at most a window of paired samples, a in 0..255 and b in 0..510 (an interpolated
// sample counts twice), and of their squares and products: 49 * 510^2 < 2^24, so 32 bits are
// exact; the variances and covariance are formed in 64 bits.
struct PairSums {
  std::uint32_t sa = 0;
  std::uint32_t sb = 0;
  std::uint32_t saa = 0;
  std::uint32_t sbb = 0;
  std::uint32_t sab = 0;
  void add(std::uint32_t va, std::uint32_t vb) {
    sa += va;
    sb += vb;
    saa += va * va;
    sbb += vb * vb;
    sab += va * vb;
  }
  // n^2 times each sample's variance, over n pairs.
  double var_a(std::int64_t n) const {
    return static_cast<double>(n * saa - std::int64_t{sa} * sa);
  }
  double var_b(std::int64_t n) const {
    return static_cast<double>(n * sbb - std::int64_t{sb} * sb);
  }
  // The correlation coefficient, or `flat` when either side has no variance.
  double correlation(std::int64_t n, double flat) const {
    const double va = var_a(n);
    const double vb = var_b(n);
    if (!(va > 0.0) || !(vb > 0.0)) {
      return flat;
    }
    return static_cast<double>(n * sab - std::int64_t{sa} * sb) / std::sqrt(va * vb);
  }
};
static_assert(std::uint64_t{kWindowPixels} * 510U * 510U < (std::uint64_t{1} << 32U),
              "a window's pair sums fit 32 bits");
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

std::uint32_t threshold_sq_q13(double threshold) {
  RN_ASSERT(threshold >= 0.0 && threshold <= 1.0);
  return static_cast<std::uint32_t>(threshold * threshold * (1U << kThresholdFractionBits) + 0.5);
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
    const std::uint8_t* ra = &a.pixels[static_cast<std::size_t>(ya + j) * a.width_px + xa];
    const std::uint8_t* rb = &b.pixels[static_cast<std::size_t>(yb + j) * b.width_px + xb];
    for (int i = part.dx0; i <= part.dx1; ++i) {
      sums.add(ra[i], rb[i]);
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
    const std::uint8_t* ra = &a.pixels[static_cast<std::size_t>(ya + j) * a.width_px + xa];
    const std::uint8_t* rb = &b.pixels[static_cast<std::size_t>(yb + j) * b.width_px + xb];
    const std::uint8_t* rs =
        &b.pixels[static_cast<std::size_t>(yb + step_y + j) * b.width_px + xb + step_x];
    for (int i = -kWindowRadiusPx; i <= kWindowRadiusPx; ++i) {
      sums.add(ra[i], std::uint32_t{rb[i]} + rs[i]);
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
