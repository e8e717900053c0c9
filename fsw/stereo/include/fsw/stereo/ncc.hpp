#pragma once
// 7x7 zero-mean normalised cross-correlation from integer sums (paper eqs. (2)-(4)) and the
// subpixel parabola (eq. (5)). With N = 49 pixels, every term is scaled by N^2 so that it stays an
// integer: cov = N sum(ab) - sum(a) sum(b), var = N sum(a^2) - sum(a)^2, S = cov / sqrt(var_a
// var_b). Comparisons against the threshold and between candidates use squares only.
#include <cstddef>
#include <cstdint>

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

//! A reference window laid out for dual 16-bit multiply-accumulates (the Cortex-M7's SMLAD). A
//! row of candidate pixels p0..p7, read as two 4-byte words, splits into the halfword pairs
//! (p0, p2), (p1, p3), (p4, p6), (p5, p7). Per row the lanes hold the weight pairs (w0, w2),
//! (w1, w3), (w4, w6), (w5, 0), (0, w1), (w3, w5): lanes 0-3 against those pairs give the window
//! on p0..p6, lanes 0, 4, 5, 2 against (p1, p3), (p0, p2), (p4, p6), (p5, p7) the one on p1..p7,
//! so that two neighbouring candidates share the loads and the weights.
struct PackedWindow {
  std::uint32_t lanes[2 * kWindowRadiusPx + 1][6];
};

//! The window centred on (x, y) of `image`, packed; the window fits.
PackedWindow pack_window(const imaging::GreyView& image, int x, int y);

//! What one pass over the rows of a candidate window, or of two neighbouring ones, gives: the
//! cross sums against the packed reference, and the sums of the last column of each window (the
//! one that enters the window sums as they slide along the row).
struct CandidatePass {
  std::uint32_t cross[2];  //!< the windows whose top-left pixel is top_left and top_left + 1
  WindowSums last_column[2];
};

//! The window whose top-left pixel is `top_left` in an image of row stride `stride_px`: cross[0]
//! is the same integer as cross_sum() and last_column[0] the sums of its column 6; it reads no
//! pixel outside the window.
CandidatePass packed_pass_single(const PackedWindow& ref, const std::uint8_t* top_left,
                                 int stride_px);

//! packed_pass_single() at top_left and top_left + 1 at once: both windows read the same two
//! words per row (pixels 0-7) and the same weights. Not inline: within the search loop GCC would
//! keep a pointer per row, and the weights, in stack slots.
CandidatePass packed_pass_pair(const PackedWindow& ref, const std::uint8_t* top_left,
                               int stride_px);

//! N^2 times the variance: N sum(a^2) - sum(a)^2.
inline std::uint32_t scaled_variance(const WindowSums& sums) {
  return kWindowPixels * sums.sum_sq - sums.sum * sums.sum;
}

//! N^2 times the covariance: N sum(ab) - sum(a) sum(b). Both products stay below 49^2 255^2 <
//! 2^31 (ncc.cpp asserts it), so 32 bits are exact.
inline std::int32_t scaled_covariance(const WindowSums& ref, const WindowSums& cand,
                                      std::uint32_t cross) {
  return static_cast<std::int32_t>(kWindowPixels * cross) -
         static_cast<std::int32_t>(ref.sum * cand.sum);
}

//! The terms of eq. (2) from the sums.
inline NccTerms ncc_terms(const WindowSums& ref, const WindowSums& cand, std::uint32_t cross) {
  return NccTerms{scaled_covariance(ref, cand, cross), scaled_variance(ref), scaled_variance(cand)};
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
//! or 1 when either part has a spread below min_stddev_grey (no evidence either way). The
//! definition, pixel by pixel; the matcher uses half_window_scores(), which must equal it.
double sub_window_score(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                        int xb, int yb, const SubWindow& part, double min_stddev_grey);

//! The halves half_window_scores() gives.
constexpr int kHalfWindows = 4;

//! sub_window_score() of the four halves of the 7x7 windows (both fit) in one pass, in the order
//! left (dx <= 0), right (dx >= 0), top (dy <= 0), bottom (dy >= 0); the same sums, so the same
//! scores.
void half_window_scores(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                        int xb, int yb, double min_stddev_grey, double (&scores)[kHalfWindows]);

//! S of the window centred on (xa, ya) in a against b sampled half a pixel from (xb, yb) toward
//! (xb + step_x, yb + step_y), a neighbour: the mean of the two windows there (linear
//! interpolation). -2 when either window does not fit. The definition, window by window; the
//! matcher uses half_sample_scores(), which must equal it.
double half_sample_score(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                         int xb, int yb, int step_x, int step_y);

//! Number of half samples half_sample_scores() gives: those between four neighbouring windows.
constexpr int kHalfSamples = 3;

//! half_sample_score(a, xa, ya, b, xb + i step_x, yb + i step_y, step_x, step_y) for i = 0, 1, 2
//! in one pass over the four windows they interpolate (the same integers, so the same scores);
//! false, and `scores` untouched, when one of the windows does not fit.
bool half_sample_scores(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                        int xb, int yb, int step_x, int step_y, double (&scores)[kHalfSamples]);

//! Eq. (5): the parabola vertex offset from the centre sample, in [-0.5, 0.5] (clamped); 0 when
//! the three samples are not concave.
double subpixel_offset(double s_minus, double s_centre, double s_plus);

}  // namespace rovernav::stereo
