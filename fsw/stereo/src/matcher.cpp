#include "fsw/stereo/matcher.hpp"

#include <cmath>

#include "fsw/config/rangemap_config.hpp"
#include "platform/assert.hpp"

namespace rovernav::stereo {

namespace {

constexpr int kSide = 2 * kWindowRadiusPx + 1;

int chebyshev(int ax, int ay, int bx, int by) {
  const int dx = ax > bx ? ax - bx : bx - ax;
  const int dy = ay > by ? ay - by : by - ay;
  return dx > dy ? dx : dy;
}

int clamp_int(int v, int lo, int hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}

// Keeps the peaks best first (insertion sort of at most kMaxPeaks entries).
void sort_peaks(Matcher::SearchResult* r) {
  for (std::size_t i = 1; i < r->count; ++i) {
    for (std::size_t j = i; j > 0 && scores_higher(r->peaks[j].terms, r->peaks[j - 1].terms); --j) {
      const Matcher::Peak t = r->peaks[j];
      r->peaks[j] = r->peaks[j - 1];
      r->peaks[j - 1] = t;
    }
  }
}

void remove_peak(Matcher::SearchResult* r, std::size_t k) {
  for (std::size_t i = k + 1; i < r->count; ++i) {
    r->peaks[i - 1] = r->peaks[i];
  }
  --r->count;
}

// Adds a candidate to the distinct peaks: a candidate near a kept peak replaces it when better
// (and absorbs any other peak that is now near), otherwise it takes a free or the worst slot.
void add_candidate(Matcher::SearchResult* r, const Matcher::Peak& cand, int radius) {
  for (std::size_t k = 0; k < r->count; ++k) {
    Matcher::Peak& p = r->peaks[k];
    if (chebyshev(p.x, p.y, cand.x, cand.y) <= radius) {
      if (scores_higher(cand.terms, p.terms)) {
        p = cand;
        for (std::size_t m = r->count; m-- > 0;) {
          if (m != k && chebyshev(r->peaks[m].x, r->peaks[m].y, cand.x, cand.y) <= radius) {
            remove_peak(r, m);
            if (m < k) {
              --k;
            }
          }
        }
        sort_peaks(r);
      }
      return;
    }
  }
  if (r->count < Matcher::kMaxPeaks) {
    r->peaks[r->count++] = cand;
  } else if (scores_higher(cand.terms, r->peaks[Matcher::kMaxPeaks - 1].terms)) {
    r->peaks[Matcher::kMaxPeaks - 1] = cand;
  } else {
    return;
  }
  sort_peaks(r);
}

// S at (x, y) of `image` against the reference window, or -2 when the window does not fit.
double score_at(const imaging::GreyView& ref, int xr, int yr, const WindowSums& ref_sums,
                const imaging::GreyView& image, int x, int y) {
  if (!window_fits(image, x, y)) {
    return -2.0;
  }
  return score(ncc_terms(ref_sums, window_sums(image, x, y), cross_sum(ref, xr, yr, image, x, y)));
}

// The subpixel offset from the integer best (bx, by) along a unit step (sx, sy), given S there
// and at the two neighbours. Eq. (5)'s parabola fitted to the integer samples errs by a periodic
// function of the true offset, pulling estimates toward whole pixels ("pixel locking"), and that
// error changes sign when the samples move by half a pixel. With `cancel`, a second parabola is
// fitted to the three half-pixel samples around the first estimate, and the two estimates are
// averaged (Shimizu and Okutomi, 2001). The first estimate stands when a half sample does not fit.
double refined_offset(const imaging::GreyView& left, int xl, int yl, const imaging::GreyView& right,
                      int bx, int by, int sx, int sy, double s_minus, double s_centre,
                      double s_plus, bool cancel) {
  if (s_minus < -1.5 || s_plus < -1.5) {
    return 0.0;
  }
  const double first = subpixel_offset(s_minus, s_centre, s_plus);
  if (!cancel) {
    return first;
  }
  // The half sample at k + 0.5 interpolates the windows at k and k + 1; the middle one of the
  // three is the half sample nearest the first estimate.
  const int k = first >= 0.0 ? 0 : -1;
  double h[kHalfSamples];
  if (!half_sample_scores(left, xl, yl, right, bx + (k - 1) * sx, by + (k - 1) * sy, sx, sy, h)) {
    return first;
  }
  const double second = k + 0.5 + subpixel_offset(h[0], h[1], h[2]);
  return 0.5 * (first + second);
}

bool in_region(const SearchRegion& region, int x, int y) {
  int y_first = 0;
  int y_last = 0;
  region_rows(region, &y_first, &y_last);
  if (y < y_first || y > y_last) {
    return false;
  }
  const RowSpan span = region_span(region, y);
  return x >= span.x_first && x <= span.x_last;
}

// The window sums sliding along a row, pass by pass (packed_pass_pair): each pass's last columns
// enter, and leave 7 columns on, as the second column of the pass 4 back or the first of the
// pass 3 back, so the last 4 passes' columns are kept.
class SlidingSums {
 public:
  // Before the first pass, at x: the sums of the window centred on x less its last column, and
  // the columns from x - 4 (counted zero) to x + 2 laid out as the last 4 passes' columns.
  void start(int x, const std::uint8_t* top, int stride) {
    sums_ = WindowSums{0, 0};
    kept_[0][1] = WindowSums{0, 0};
    for (int c = x - kWindowRadiusPx; c < x + kWindowRadiusPx; ++c) {
      std::uint32_t sum = 0;
      std::uint32_t sum_sq = 0;
      for (int j = 0; j < kSide; ++j) {
        const std::uint32_t v = top[static_cast<std::ptrdiff_t>(j) * stride + c];
        sum += v;
        sum_sq += v * v;
      }
      const int k = c - (x - kWindowRadiusPx);  // 0..5: passes 1..3 back, two columns each
      kept_[1 + k / 2][k % 2] = WindowSums{sum, sum_sq};
      sums_.sum += sum;
      sums_.sum_sq += sum_sq;
    }
    oldest_ = 0;
  }
  // The sums of the pass's first window.
  const WindowSums& first(const CandidatePass& pass) {
    step(pass.last_column[0], kept_[oldest_][1]);
    return sums_;
  }
  // The sums of the pass's second window (after first()).
  const WindowSums& second(const CandidatePass& pass) {
    step(pass.last_column[1], kept_[(oldest_ + 1U) % kPasses][0]);
    kept_[oldest_][0] = pass.last_column[0];
    kept_[oldest_][1] = pass.last_column[1];
    oldest_ = (oldest_ + 1U) % kPasses;
    return sums_;
  }

 private:
  static constexpr unsigned kPasses = 4;
  void step(const WindowSums& entering, const WindowSums& leaving) {
    sums_.sum = sums_.sum + entering.sum - leaving.sum;
    sums_.sum_sq = sums_.sum_sq + entering.sum_sq - leaving.sum_sq;
  }
  WindowSums sums_;
  WindowSums kept_[kPasses][2];
  unsigned oldest_;
};

}  // namespace

MatchConfig default_match_config() {
  return MatchConfig{config::kCorrelationThreshold,
                     true,
                     config::kUniquenessRatio,
                     config::kUniquenessRadiusPx,
                     true,
                     config::kLeftRightTolerancePx,
                     2.0,
                     true,
                     config::kHalfWindowThreshold,
                     true};
}

const char* outcome_name(MatchOutcome outcome) {
  switch (outcome) {
    case MatchOutcome::kAccepted:
      return "accepted";
    case MatchOutcome::kWindowOutside:
      return "window-outside";
    case MatchOutcome::kFlatWindow:
      return "flat-window";
    case MatchOutcome::kNoCandidates:
      return "no-candidates";
    case MatchOutcome::kBelowThreshold:
      return "below-threshold";
    case MatchOutcome::kNotUnique:
      return "not-unique";
    case MatchOutcome::kLeftRightMismatch:
      return "left-right-mismatch";
    case MatchOutcome::kPeakOnBorder:
      return "peak-on-border";
    case MatchOutcome::kHalfWindowMismatch:
      return "half-window-mismatch";
    case MatchOutcome::kCount:
    default:
      return "unknown";
  }
}

bool Matcher::configure(const MatchConfig& config) {
  configured_ = config.threshold > 0.0 && config.threshold < 1.0 && config.uniqueness_ratio > 0.0 &&
                config.uniqueness_ratio <= 1.0 && config.min_stddev_grey >= 0.0 &&
                config.min_stddev_grey < 128.0;
  if (configured_) {
    config_ = config;
    threshold_q13_ = threshold_sq_q13(config.threshold);
    // With the uniqueness test, peaks down to ratio * threshold must be seen to be compared.
    track_q13_ = config.uniqueness_test
                     ? threshold_sq_q13(config.threshold * config.uniqueness_ratio)
                     : threshold_q13_;
    const double n = static_cast<double>(kWindowPixels);
    min_variance_ =
        static_cast<std::uint32_t>(n * n * config.min_stddev_grey * config.min_stddev_grey);
  }
  return configured_;
}

void Matcher::search(const imaging::GreyView& ref, int x, int y, const imaging::GreyView& image,
                     const SearchRegion& region, SearchResult* result) const {
  RN_ASSERT(configured_);
  RN_ASSERT(window_fits(ref, x, y));
  result->count = 0;
  result->candidates = 0;
  const WindowSums ref_sums = window_sums(ref, x, y);
  const PackedWindow rw = pack_window(ref, x, y);
  const int x_min = kWindowRadiusPx;
  const int x_max = image.width_px - 1 - kWindowRadiusPx;
  int y_first = 0;
  int y_last = 0;
  region_rows(region, &y_first, &y_last);
  y_first = clamp_int(y_first, kWindowRadiusPx, image.height_px - kWindowRadiusPx);
  y_last = clamp_int(y_last, kWindowRadiusPx - 1, image.height_px - 1 - kWindowRadiusPx);
  const int radius = config_.peak_radius_px;
  const int stride = image.width_px;
  const std::uint32_t ref_variance = scaled_variance(ref_sums);
  const std::uint32_t min_variance = min_variance_;
  const std::uint32_t track_q13 = track_q13_;
  std::uint32_t candidates = 0;
  // Scores one candidate from its window sums and cross sum.
  const auto consider = [&](int xx, int yy, const WindowSums& sums, std::uint32_t cross) {
    const std::uint32_t variance = scaled_variance(sums);
    if (variance <= min_variance) {
      return;
    }
    const NccTerms terms{scaled_covariance(ref_sums, sums, cross), ref_variance, variance};
    if (exceeds(terms, track_q13)) {
      add_candidate(result, Peak{xx, yy, terms}, radius);
    }
  };
  SlidingSums sliding;
  for (int yy = y_first; yy <= y_last; ++yy) {
    const RowSpan span = region_span(region, yy);
    const int x_first = span.x_first < x_min ? x_min : span.x_first;
    const int x_last = span.x_last > x_max ? x_max : span.x_last;
    if (x_first > x_last) {
      continue;
    }
    candidates += static_cast<std::uint32_t>(x_last - x_first + 1);
    const std::uint8_t* top =
        image.pixels + static_cast<std::size_t>(yy - kWindowRadiusPx) * image.width_px;
    sliding.start(x_first, top, stride);
    // Two neighbours per pass share its loads; an odd last one goes alone.
    for (int xx = x_first; xx <= x_last; xx += 2) {
      const std::uint8_t* top_left = top + (xx - kWindowRadiusPx);
      if (xx == x_last) {
        const CandidatePass pass = packed_pass_single(rw, top_left, stride);
        consider(xx, yy, sliding.first(pass), pass.cross[0]);
        break;
      }
      const CandidatePass pass = packed_pass_pair(rw, top_left, stride);
      consider(xx, yy, sliding.first(pass), pass.cross[0]);
      consider(xx + 1, yy, sliding.second(pass), pass.cross[1]);
    }
  }
  result->candidates = candidates;
}

MatchOutcome Matcher::match(const imaging::GreyView& left, const imaging::GreyView& right,
                            const EpipolarGeometry& geometry, int xl, int yl, Match* match) const {
  RN_ASSERT(configured_);
  RN_ASSERT(left.width_px == right.width_px && left.height_px == right.height_px);
  if (!window_fits(left, xl, yl)) {
    return MatchOutcome::kWindowOutside;
  }
  const WindowSums left_sums = window_sums(left, xl, yl);
  if (scaled_variance(left_sums) <= min_variance_) {
    return MatchOutcome::kFlatWindow;
  }
  SearchRegion region;  // filled by the geometry (no zeroing: this runs per match)
  if (!geometry.right_region(Eigen::Vector2d(xl, yl), &region)) {
    return MatchOutcome::kNoCandidates;
  }
  SearchResult forward;  // search() sets count and candidates
  search(left, xl, yl, right, region, &forward);
  if (forward.candidates == 0U) {
    return MatchOutcome::kNoCandidates;
  }
  if (forward.count == 0U || !exceeds(forward.peaks[0].terms, threshold_q13_)) {
    return MatchOutcome::kBelowThreshold;
  }
  const Peak best = forward.peaks[0];
  const double s0 = score(best.terms);
  if (config_.uniqueness_test) {
    for (std::size_t k = 1; k < forward.count; ++k) {
      const Peak& p = forward.peaks[k];
      if (chebyshev(p.x, p.y, best.x, best.y) > config_.peak_radius_px &&
          score(p.terms) >= config_.uniqueness_ratio * s0) {
        return MatchOutcome::kNotUnique;
      }
    }
  }
  const double s_left = score_at(left, xl, yl, left_sums, right, best.x - 1, best.y);
  const double s_right = score_at(left, xl, yl, left_sums, right, best.x + 1, best.y);
  if ((s_left > s0 && !in_region(region, best.x - 1, best.y)) ||
      (s_right > s0 && !in_region(region, best.x + 1, best.y))) {
    return MatchOutcome::kPeakOnBorder;
  }
  if (config_.half_window_test) {
    // A depth edge inside the window lets one side's texture carry the match at its own
    // disparity (foreground fattening); the other side's half then fails to correlate.
    double halves[kHalfWindows];
    half_window_scores(left, xl, yl, right, best.x, best.y, config_.min_stddev_grey, halves);
    for (const double s_half : halves) {
      if (s_half < config_.half_window_threshold) {
        return MatchOutcome::kHalfWindowMismatch;
      }
    }
  }
  if (config_.left_right_check) {
    SearchRegion back_region;
    if (!geometry.left_region(Eigen::Vector2d(best.x, best.y), &back_region)) {
      return MatchOutcome::kLeftRightMismatch;
    }
    SearchResult back;
    search(right, best.x, best.y, left, back_region, &back);
    if (back.count == 0U || !exceeds(back.peaks[0].terms, threshold_q13_) ||
        chebyshev(back.peaks[0].x, back.peaks[0].y, xl, yl) > config_.left_right_tolerance_px) {
      return MatchOutcome::kLeftRightMismatch;
    }
  }
  const bool cancel = config_.subpixel_error_cancel;
  const double dx =
      refined_offset(left, xl, yl, right, best.x, best.y, 1, 0, s_left, s0, s_right, cancel);
  double dy = 0.0;
  if (region.row_band_px > 0U) {  // rows not searched (a rectified pair) are exact: no offset
    const double s_up = score_at(left, xl, yl, left_sums, right, best.x, best.y - 1);
    const double s_down = score_at(left, xl, yl, left_sums, right, best.x, best.y + 1);
    dy = refined_offset(left, xl, yl, right, best.x, best.y, 0, 1, s_up, s0, s_down, cancel);
  }
  match->right_px = Eigen::Vector2d(best.x + dx, best.y + dy);
  match->right_x_px = best.x;
  match->right_y_px = best.y;
  match->score = s0;
  match->candidates = forward.candidates;
  return MatchOutcome::kAccepted;
}

}  // namespace rovernav::stereo
