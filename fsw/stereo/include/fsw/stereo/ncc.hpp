#pragma once
// 7x7 zero-mean normalised cross-correlation from integer sums (paper eqs. (2)-(4)) and the
// subpixel parabola (eq. (5)). With N = 49 pixels, every term is scaled by N^2 so that it stays an
// integer: cov = N sum(ab) - sum(a) sum(b), var = N sum(a^2) - sum(a)^2, S = cov / sqrt(var_a
// var_b). Comparisons against the threshold and between candidates use squares only.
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

//! The terms of eq. (2) from the sums.
NccTerms ncc_terms(const WindowSums& ref, const WindowSums& cand, std::uint32_t cross);

//! N^2 times the variance: N sum(a^2) - sum(a)^2.
std::uint32_t scaled_variance(const WindowSums& sums);

//! round(threshold^2 * 2^13) for a threshold in [0, 1].
std::uint32_t threshold_sq_q13(double threshold);

//! S > threshold, tested as cov > 0 and cov^2 2^13 > t^2_q13 var_ref var_cand (no division).
bool exceeds(const NccTerms& terms, std::uint32_t threshold_sq_q13);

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
