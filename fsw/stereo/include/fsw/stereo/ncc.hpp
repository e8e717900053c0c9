#pragma once
// 7x7 zero-mean normalised cross-correlation from integer sums (paper eqs. (2)-(4)) and the
// subpixel parabola (eq. (5)). With N = 49 pixels, every term is scaled by N^2 so that it stays an
// integer: cov = N sum(ab) - sum(a) sum(b), var = N sum(a^2) - sum(a)^2, S = cov / sqrt(var_a
// var_b). Comparisons against the threshold and between candidates use squares only.
#include <cstddef>
#include <cstdint>

#if defined(__ARM_FEATURE_DSP)
#include <arm_acle.h>
#endif

#include "fsw/imaging/image.hpp"

namespace rovernav::stereo {

constexpr int kWindowRadiusPx = 3;                    //!< 7x7 window: n = m = 3 in eq. (2)
constexpr std::uint32_t kWindowPixels = 49;           //!< (2n + 1)(2m + 1)
constexpr std::uint32_t kThresholdFractionBits = 13;  //!< threshold^2 in units of 2^-13

//! Sum and sum of squares of one window.
struct WindowSums {
  std::uint32_t sum;
  std::uint32_t sum_sq;
};

//! The integer terms of S between a reference window and a candidate window.
struct NccTerms {
  std::int32_t covariance;     //!< N sum(ab) - sum(a) sum(b), |.| < 2^26
  std::uint32_t variance_ref;  //!< N sum(a^2) - sum(a)^2, < 2^26
  std::uint32_t variance_cand;
};

//! True when the 7x7 window centred on (x, y) lies inside the image.
inline bool window_fits(const imaging::GreyView& image, int x, int y) {
  return x >= kWindowRadiusPx && y >= kWindowRadiusPx && x + kWindowRadiusPx < image.width_px &&
         y + kWindowRadiusPx < image.height_px;
}

//! Sums of the window centred on (x, y); the window fits.
WindowSums window_sums(const imaging::GreyView& image, int x, int y);

//! sum(a b) over the windows centred on (xa, ya) in a and (xb, yb) in b; both fit.
std::uint32_t cross_sum(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                        int xb, int yb);

//! A reference window laid out for dual 16-bit multiply-accumulates (the Cortex-M7's SMLAD):
//! per row, the weights of pixels (0, 2), (1, 3), (-, 5) and (4, 6) as halfword pairs, so that a
//! row is two 4-byte loads (pixels 0-3 and 3-6) and four instructions' worth of products.
struct PackedWindow {
  std::uint32_t lanes[2 * kWindowRadiusPx + 1][4];
};

//! The window centred on (x, y) of `image`, packed; the window fits.
PackedWindow pack_window(const imaging::GreyView& image, int x, int y);

#if defined(__ARM_FEATURE_DSP)
//! Bytes 1 and 3 of v as two halfwords: UXTB16 with its built-in rotation, one instruction (GCC
//! does not fold a rotate into the intrinsic).
inline std::uint32_t uxtb16_ror8(std::uint32_t v) {
  std::uint32_t r;
  __asm__("uxtb16 %0, %1, ror #8" : "=r"(r) : "r"(v));
  return r;
}
#endif

//! sum(a b) of the packed window against the window whose top-left pixel is `top_left` in an
//! image of row stride `stride_px`: the same integer as cross_sum(), in fewer instructions.
inline std::uint32_t packed_cross_sum(const PackedWindow& ref, const std::uint8_t* top_left,
                                      int stride_px) {
  std::uint32_t sum = 0;
  for (int j = 0; j < 2 * kWindowRadiusPx + 1; ++j) {
    const std::uint8_t* row = top_left + static_cast<std::ptrdiff_t>(j) * stride_px;
    const std::uint32_t* w = ref.lanes[j];
#if defined(__ARM_FEATURE_DSP)
    std::uint32_t a;
    std::uint32_t b;
    __builtin_memcpy(&a, row, 4);  // one unaligned load (the M7 allows it on normal memory)
    __builtin_memcpy(&b, row + 3, 4);
    std::int32_t acc = static_cast<std::int32_t>(sum);
    acc = __smlad(__uxtb16(a), w[0], acc);
    acc = __smlad(uxtb16_ror8(a), w[1], acc);
    acc = __smlad(__uxtb16(b), w[2], acc);
    acc = __smlad(uxtb16_ror8(b), w[3], acc);
    sum = static_cast<std::uint32_t>(acc);
#else
    // The same lanes, one product at a time (the host has no SMLAD).
    const std::uint32_t a[4] = {row[0], row[1], row[2], row[3]};
    const std::uint32_t b[4] = {row[3], row[4], row[5], row[6]};
    sum += a[0] * (w[0] & 0xFFFFU) + a[2] * (w[0] >> 16U) + a[1] * (w[1] & 0xFFFFU) +
           a[3] * (w[1] >> 16U) + b[0] * (w[2] & 0xFFFFU) + b[2] * (w[2] >> 16U) +
           b[1] * (w[3] & 0xFFFFU) + b[3] * (w[3] >> 16U);
#endif
  }
  return sum;
}

//! N^2 times the variance: N sum(a^2) - sum(a)^2.
inline std::uint32_t scaled_variance(const WindowSums& sums) {
  return kWindowPixels * sums.sum_sq - sums.sum * sums.sum;
}

//! The terms of eq. (2) from the sums.
inline NccTerms ncc_terms(const WindowSums& ref, const WindowSums& cand, std::uint32_t cross) {
  const std::int64_t cov = static_cast<std::int64_t>(kWindowPixels) * cross -
                           static_cast<std::int64_t>(ref.sum) * cand.sum;
  return NccTerms{static_cast<std::int32_t>(cov), scaled_variance(ref), scaled_variance(cand)};
}

//! round(threshold^2 * 2^13) for a threshold in [0, 1].
std::uint32_t threshold_sq_q13(double threshold);

namespace detail {
//! A 64 x 32 -> 96-bit product as (high 64, low 32).
struct Wide {
  std::uint64_t high;
  std::uint32_t low;
};

inline Wide multiply(std::uint64_t a, std::uint32_t b) {
  const std::uint64_t lo = (a & 0xFFFFFFFFULL) * b;
  const std::uint64_t hi = (a >> 32U) * b;
  return Wide{hi + (lo >> 32U), static_cast<std::uint32_t>(lo & 0xFFFFFFFFULL)};
}
}  // namespace detail

//! S > threshold, tested as cov > 0 and cov^2 2^13 > t^2_q13 var_ref var_cand (no division).
//! Inline: it runs once per searched candidate.
inline bool exceeds(const NccTerms& terms, std::uint32_t threshold_sq_q13) {
  if (terms.covariance <= 0) {
    return false;
  }
  const std::uint64_t cov = static_cast<std::uint64_t>(terms.covariance);
  const std::uint64_t lhs = (cov * cov) << kThresholdFractionBits;
  const std::uint64_t vv = std::uint64_t{terms.variance_ref} * terms.variance_cand;
  // vv < 2^52 and t^2_q13 <= 2^13: compare in 96 bits to be exact for any threshold.
  const detail::Wide rhs = detail::multiply(vv, threshold_sq_q13);
  return rhs.high < (lhs >> 32U) ||
         (rhs.high == (lhs >> 32U) && rhs.low < static_cast<std::uint32_t>(lhs & 0xFFFFFFFFULL));
}

//! S(a) > S(b) for two candidates against the same reference, both with cov > 0 and non-zero
//! variances: cov_a^2 var_b > cov_b^2 var_a in exact 96-bit products.
bool scores_higher(const NccTerms& a, const NccTerms& b);

//! S itself in [-1, 1] (0 when a variance is 0); for reporting and subpixel, once per match.
double score(const NccTerms& terms);

//! A sub-window of the 7x7 window: offsets [dx0, dx1] x [dy0, dy1] from the centre, inclusive.
struct SubWindow {
  int dx0;
  int dx1;
  int dy0;
  int dy1;
};

//! S over a sub-window of the windows centred on (xa, ya) in a and (xb, yb) in b (both fit),
//! or 1 when either part has a spread below min_stddev_grey (no evidence either way).
double sub_window_score(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                        int xb, int yb, const SubWindow& part, double min_stddev_grey);

//! S of the window centred on (xa, ya) in a against b sampled half a pixel from (xb, yb) toward
//! (xb + step_x, yb + step_y), a neighbour: the mean of the two windows there (linear
//! interpolation). -2 when either window does not fit.
double half_sample_score(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                         int xb, int yb, int step_x, int step_y);

//! Eq. (5): the parabola vertex offset from the centre sample, in [-0.5, 0.5] (clamped); 0 when
//! the three samples are not concave.
double subpixel_offset(double s_minus, double s_centre, double s_plus);

}  // namespace rovernav::stereo
