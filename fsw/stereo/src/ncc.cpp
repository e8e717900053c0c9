#include "fsw/stereo/ncc.hpp"

#include <cmath>

#include "dsp.hpp"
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
  PairSums& operator+=(const PairSums& o) {
    sa += o.sa;
    sb += o.sb;
    saa += o.saa;
    sbb += o.sbb;
    sab += o.sab;
    return *this;
  }
  void add(std::uint32_t va, std::uint32_t vb) {
    sa += va;
    sb += vb;
    saa += va * va;
    sbb += vb * vb;
    sab += va * vb;
  }
  // n^2 times each sample's variance, over n <= 49 pairs: exact in 32 bits (asserted below), so
  // that the conversion to double is one instruction.
  double var_a(std::uint32_t n) const { return static_cast<double>(n * saa - sa * sa); }
  double var_b(std::uint32_t n) const { return static_cast<double>(n * sbb - sb * sb); }
  // The correlation coefficient, or `flat` when either side has no variance.
  double correlation(std::uint32_t n, double flat) const {
    const double va = var_a(n);
    const double vb = var_b(n);
    if (!(va > 0.0) || !(vb > 0.0)) {
      return flat;
    }
    const std::int32_t cov =
        static_cast<std::int32_t>(n * sab) - static_cast<std::int32_t>(sa * sb);
    return static_cast<double>(cov) / std::sqrt(va * vb);
  }
};
PairSums operator+(PairSums p, const PairSums& q) {
  p += q;
  return p;
}

// S over a part of n pixels, or 1 when either side's spread is below min_stddev_grey.
double part_score(const PairSums& sums, std::uint32_t n, double min_stddev_grey) {
  const double floor = static_cast<double>(n * n) * min_stddev_grey * min_stddev_grey;
  if (sums.var_a(n) <= floor || sums.var_b(n) <= floor) {
    return 1.0;
  }
  return sums.correlation(n, 1.0);
}

static_assert(std::uint64_t{kWindowPixels} * 510U * 510U < (std::uint64_t{1} << 32U),
              "a window's pair sums fit 32 bits");
static_assert(std::uint64_t{kWindowPixels} * kWindowPixels * 510U * 510U <
                  (std::uint64_t{1} << 31U),
              "n times a window's pair sums fits 31 bits");

// The 7 pixels centre[-3..3] of a window row as halfword pairs (-3, -1), (-2, 0), (1, 3) and
// (2, -): two 4-byte loads that stay inside the window.
struct RowPairs {
  std::uint32_t left;   // pixels -3..0
  std::uint32_t right;  // pixels 1..3, the top byte zero
  std::uint32_t pairs[4];
};

RowPairs row_pairs(const std::uint8_t* centre) {
  RowPairs r{};
  r.left = dsp::load_word(centre - kWindowRadiusPx);
  r.right = dsp::load_word(centre) >> 8U;
  r.pairs[0] = dsp::even_bytes(r.left);
  r.pairs[1] = dsp::odd_bytes(r.left);
  r.pairs[2] = dsp::even_bytes(r.right);
  r.pairs[3] = dsp::odd_bytes(r.right);
  return r;
}

// acc + the sum over the four pairs of the products of a's and b's halfwords.
std::uint32_t row_products(const std::uint32_t (&a)[4], const std::uint32_t (&b)[4],
                           std::uint32_t acc) {
  acc = dsp::dual_mac(a[0], b[0], acc);
  acc = dsp::dual_mac(a[1], b[1], acc);
  acc = dsp::dual_mac(a[2], b[2], acc);
  return dsp::dual_mac(a[3], b[3], acc);
}

// Pixel (x, y) of the image.
const std::uint8_t* centre_of(const imaging::GreyView& image, int x, int y) {
  return image.pixels + static_cast<std::size_t>(y) * image.width_px + static_cast<std::size_t>(x);
}

}  // namespace

WindowSums window_sums(const imaging::GreyView& image, int x, int y) {
  std::uint32_t sum = 0;
  std::uint32_t sum_sq = 0;
  const std::uint8_t* centre = centre_of(image, x, y - kWindowRadiusPx);
  for (int j = 0; j < kSide; ++j) {
    const RowPairs r = row_pairs(centre);
    sum = dsp::byte_sum(r.right, dsp::byte_sum(r.left, sum));
    sum_sq = row_products(r.pairs, r.pairs, sum_sq);
    centre += image.width_px;
  }
  return WindowSums{sum, sum_sq};
}

std::uint32_t cross_sum(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                        int xb, int yb) {
  std::uint32_t sum = 0;
  const std::uint8_t* ca = centre_of(a, xa, ya - kWindowRadiusPx);
  const std::uint8_t* cb = centre_of(b, xb, yb - kWindowRadiusPx);
  for (int j = 0; j < kSide; ++j) {
    sum = row_products(row_pairs(ca).pairs, row_pairs(cb).pairs, sum);
    ca += a.width_px;
    cb += b.width_px;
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
  const auto n = static_cast<std::uint32_t>((part.dx1 - part.dx0 + 1) * (part.dy1 - part.dy0 + 1));
  return part_score(sums, n, min_stddev_grey);
}

void half_window_scores(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                        int xb, int yb, double min_stddev_grey, double (&scores)[kHalfWindows]) {
  // Per row, the sums of the columns left of the centre, the centre and right of it; each half
  // is a sum of these (the integers sub_window_score() forms pixel by pixel).
  PairSums left;
  PairSums right;
  PairSums top;
  PairSums bottom;
  for (int j = -kWindowRadiusPx; j <= kWindowRadiusPx; ++j) {
    const std::uint8_t* ra = &a.pixels[static_cast<std::size_t>(ya + j) * a.width_px + xa];
    const std::uint8_t* rb = &b.pixels[static_cast<std::size_t>(yb + j) * b.width_px + xb];
    PairSums west;
    PairSums east;
    PairSums centre;
    for (int i = 1; i <= kWindowRadiusPx; ++i) {
      west.add(ra[-i], rb[-i]);
      east.add(ra[i], rb[i]);
    }
    centre.add(ra[0], rb[0]);
    const PairSums west_half = west + centre;
    const PairSums east_half = east + centre;
    left += west_half;
    right += east_half;
    const PairSums row = west_half + east;
    if (j <= 0) {
      top += row;
    }
    if (j >= 0) {
      bottom += row;
    }
  }
  constexpr auto kHalfPixels = static_cast<std::uint32_t>((kWindowRadiusPx + 1) * kSide);
  scores[0] = part_score(left, kHalfPixels, min_stddev_grey);
  scores[1] = part_score(right, kHalfPixels, min_stddev_grey);
  scores[2] = part_score(top, kHalfPixels, min_stddev_grey);
  scores[3] = part_score(bottom, kHalfPixels, min_stddev_grey);
}

double half_sample_score(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                         int xb, int yb, int step_x, int step_y) {
  RN_ASSERT(step_x >= -1 && step_x <= 1 && step_y >= -1 && step_y <= 1);
  if (!window_fits(a, xa, ya) || !window_fits(b, xb, yb) ||
      !window_fits(b, xb + step_x, yb + step_y)) {
    return -2.0;
  }
  // Twice the interpolated grey value, 0..510 (a halfword lane): NCC does not see the factor.
  PairSums sums;
  const std::uint8_t* ca = centre_of(a, xa, ya - kWindowRadiusPx);
  const std::uint8_t* cb = centre_of(b, xb, yb - kWindowRadiusPx);
  const std::uint8_t* cs = centre_of(b, xb + step_x, yb + step_y - kWindowRadiusPx);
  for (int j = 0; j < kSide; ++j) {
    const RowPairs ra = row_pairs(ca);
    const RowPairs rb = row_pairs(cb);
    const RowPairs rs = row_pairs(cs);
    const std::uint32_t twice[4] = {rb.pairs[0] + rs.pairs[0], rb.pairs[1] + rs.pairs[1],
                                    rb.pairs[2] + rs.pairs[2], rb.pairs[3] + rs.pairs[3]};
    sums.sa = dsp::byte_sum(ra.right, dsp::byte_sum(ra.left, sums.sa));
    sums.sb = dsp::byte_sum(rb.right, dsp::byte_sum(rb.left, sums.sb));
    sums.sb = dsp::byte_sum(rs.right, dsp::byte_sum(rs.left, sums.sb));
    sums.saa = row_products(ra.pairs, ra.pairs, sums.saa);
    sums.sbb = row_products(twice, twice, sums.sbb);
    sums.sab = row_products(ra.pairs, twice, sums.sab);
    ca += a.width_px;
    cb += b.width_px;
    cs += b.width_px;
  }
  return sums.correlation(kWindowPixels, 0.0);
}

bool half_sample_scores(const imaging::GreyView& a, int xa, int ya, const imaging::GreyView& b,
                        int xb, int yb, int step_x, int step_y, double (&scores)[kHalfSamples]) {
  RN_ASSERT(step_x >= -1 && step_x <= 1 && step_y >= -1 && step_y <= 1);
  constexpr int kWindows = kHalfSamples + 1;
  if (!window_fits(a, xa, ya)) {
    return false;
  }
  const std::uint8_t* cb[kWindows];
  for (int i = 0; i < kWindows; ++i) {
    if (!window_fits(b, xb + i * step_x, yb + i * step_y)) {
      return false;
    }
    cb[i] = centre_of(b, xb + i * step_x, yb + i * step_y - kWindowRadiusPx);
  }
  // Each window's sums, its products with a and with its neighbour: a half sample's sums are
  // those of its two windows, its squares theirs plus twice the neighbours' product.
  std::uint32_t sa = 0;
  std::uint32_t saa = 0;
  std::uint32_t sb[kWindows] = {};
  std::uint32_t sbb[kWindows] = {};
  std::uint32_t sab[kWindows] = {};
  std::uint32_t snext[kHalfSamples] = {};
  const std::uint8_t* ca = centre_of(a, xa, ya - kWindowRadiusPx);
  for (int j = 0; j < kSide; ++j) {
    const RowPairs ra = row_pairs(ca);
    sa = dsp::byte_sum(ra.right, dsp::byte_sum(ra.left, sa));
    saa = row_products(ra.pairs, ra.pairs, saa);
    RowPairs previous = row_pairs(cb[0]);
    for (int i = 0; i < kWindows; ++i) {
      const RowPairs rb = i == 0 ? previous : row_pairs(cb[i]);
      sb[i] = dsp::byte_sum(rb.right, dsp::byte_sum(rb.left, sb[i]));
      sbb[i] = row_products(rb.pairs, rb.pairs, sbb[i]);
      sab[i] = row_products(ra.pairs, rb.pairs, sab[i]);
      if (i > 0) {
        snext[i - 1] = row_products(previous.pairs, rb.pairs, snext[i - 1]);
      }
      previous = rb;
      cb[i] += b.width_px;
    }
    ca += a.width_px;
  }
  for (int i = 0; i < kHalfSamples; ++i) {
    PairSums sums;
    sums.sa = sa;
    sums.saa = saa;
    sums.sb = sb[i] + sb[i + 1];
    sums.sbb = sbb[i] + sbb[i + 1] + 2U * snext[i];
    sums.sab = sab[i] + sab[i + 1];
    scores[i] = sums.correlation(kWindowPixels, 0.0);
  }
  return true;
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
