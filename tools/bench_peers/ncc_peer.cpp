// The flight correlator (fsw/stereo) against OpenCV's matchTemplate (TM_CCOEFF_NORMED) on the
// Middlebury Cones pair: for each textured left pixel of a grid, every 7x7 window of the right
// image's row within the disparity range scored against the left window, and the best kept.
// Ours: stereo::Matcher::search() over the RectifiedGeometry region (exact integer terms, score()
// for the best); theirs: cv::matchTemplate() on the strip of right rows holding the same windows,
// then cv::minMaxLoc(). Both on one core.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "fsw/imaging/image.hpp"
#include "fsw/stereo/epipolar.hpp"
#include "fsw/stereo/matcher.hpp"
#include "fsw/stereo/ncc.hpp"
#include "peers.hpp"
#include "tools/common/image_io.hpp"

namespace rovernav::bench_peers {

namespace {

// px: disparities searched, as the project's Cones range-map test does (its truth: 5.5 .. 55 px).
constexpr double kMaxDisparityPx = 64.0;
// px: the grid of left pixels correlated; a few thousand textured ones on the 450 x 375 pair.
constexpr int kGridStepPx = 5;
// S: ours tracks every candidate with a positive covariance, since below 2^-7 the threshold's
// Q13 square (ncc.hpp) rounds to 0, so search() keeps the best of all such candidates.
constexpr double kTrackAllThreshold = 0.005;
// Score units (S in [-1, 1]): the least allowed difference between OpenCV's score and ours.
constexpr double kScoreTolerance = 1e-4;
// Score units per unit of mean_a mean_b / (sd_a sd_b) of the two windows: OpenCV correlates in
// float and subtracts the means afterwards, so its rounding, some float epsilons (1.2e-7) of the
// means' product, grows with that ratio; ours is exact.
constexpr double kFloatRoundingPerRatio = 1e-6;
// Score units: ours from exact integers against the definition evaluated in double.
constexpr double kExactTolerance = 1e-12;
// Fraction of points whose best two candidates may score within the allowance of each other (a
// tie either may win); more than this is not rounding.
constexpr double kMaxTieFraction = 0.01;

struct Point {
  int x;
  int y;
  stereo::SearchRegion region;
  int x_first;  // the region's columns on row y
  int x_last;
};

imaging::GreyView view_of(const tools::GreyImage& image) {
  return imaging::GreyView{image.pixels.data(), static_cast<std::uint16_t>(image.width_px),
                           static_cast<std::uint16_t>(image.height_px)};
}

// S by its definition (eq. (2)), in double, between the 7x7 windows centred on (xa, y) of a and
// (xb, y) of b: the means subtracted first.
double exact_score(const imaging::GreyView& a, int xa, const imaging::GreyView& b, int xb, int y) {
  constexpr int kR = stereo::kWindowRadiusPx;
  double mean_a = 0.0;
  double mean_b = 0.0;
  for (int dy = -kR; dy <= kR; ++dy) {
    for (int dx = -kR; dx <= kR; ++dx) {
      mean_a += a.at(xa + dx, y + dy);
      mean_b += b.at(xb + dx, y + dy);
    }
  }
  mean_a /= stereo::kWindowPixels;
  mean_b /= stereo::kWindowPixels;
  double ab = 0.0;
  double aa = 0.0;
  double bb = 0.0;
  for (int dy = -kR; dy <= kR; ++dy) {
    for (int dx = -kR; dx <= kR; ++dx) {
      const double da = a.at(xa + dx, y + dy) - mean_a;
      const double db = b.at(xb + dx, y + dy) - mean_b;
      ab += da * db;
      aa += da * da;
      bb += db * db;
    }
  }
  return ab / std::sqrt(aa * bb);
}

// How far OpenCV's float score may lie from the exact one for these two windows (both textured):
// kScoreTolerance plus kFloatRoundingPerRatio times mean_a mean_b / (sd_a sd_b), which is
// sum_a sum_b / sqrt(var_a var_b) in ncc.hpp's scaled terms.
double score_allowance(const imaging::GreyView& a, int xa, const imaging::GreyView& b, int xb,
                       int y) {
  const stereo::WindowSums sa = stereo::window_sums(a, xa, y);
  const stereo::WindowSums sb = stereo::window_sums(b, xb, y);
  const double ratio = static_cast<double>(sa.sum) * static_cast<double>(sb.sum) /
                       std::sqrt(static_cast<double>(stereo::scaled_variance(sa)) *
                                 static_cast<double>(stereo::scaled_variance(sb)));
  return kScoreTolerance + kFloatRoundingPerRatio * ratio;
}

}  // namespace

Outcome run_ncc(const Options& options) {
  const std::string dir = options.data_dir + "/stereo/cones/";
  tools::GreyImage left_image;
  tools::GreyImage right_image;
  std::string error;
  if (!tools::read_pgm(dir + "left.pgm", &left_image, &error) ||
      !tools::read_pgm(dir + "right.pgm", &right_image, &error)) {
    std::fprintf(stderr, "bench-peers: %s\n", error.c_str());
    return Outcome::kFailed;
  }
  if (left_image.width_px != right_image.width_px ||
      left_image.height_px != right_image.height_px) {
    std::fprintf(stderr, "bench-peers: %sleft.pgm and right.pgm differ in size\n", dir.c_str());
    return Outcome::kFailed;
  }
  const imaging::GreyView left = view_of(left_image);
  const imaging::GreyView right = view_of(right_image);
  const int width = left_image.width_px;
  const int height = left_image.height_px;
  constexpr int kR = stereo::kWindowRadiusPx;
  constexpr int kSide = 2 * kR + 1;

  stereo::RectifiedGeometry geometry;
  stereo::MatchConfig match_config = stereo::default_match_config();
  const double flat_stddev_grey = match_config.min_stddev_grey;  // the flight's flat-window test
  match_config.threshold = kTrackAllThreshold;
  match_config.uniqueness_test = false;
  match_config.left_right_check = false;
  match_config.half_window_test = false;
  match_config.min_stddev_grey = 0.0;  // every candidate window, as OpenCV scores them all
  stereo::Matcher matcher;
  if (!geometry.configure(stereo::RectifiedConfig{0.0, kMaxDisparityPx, 0, 0}) ||
      !matcher.configure(match_config)) {
    std::fprintf(stderr, "bench-peers: the correlator's configuration was refused\n");
    return Outcome::kFailed;
  }

  // Textured left pixels whose every candidate window fits in the right image.
  const double n = static_cast<double>(stereo::kWindowPixels);
  const double flat_variance = n * n * flat_stddev_grey * flat_stddev_grey;
  std::vector<Point> points;
  const int x_start = kR + static_cast<int>(kMaxDisparityPx);
  for (int y = kR; y + kR < height; y += kGridStepPx) {
    for (int x = x_start; x + kR < width; x += kGridStepPx) {
      if (stereo::scaled_variance(stereo::window_sums(left, x, y)) <= flat_variance) {
        continue;
      }
      Point p{x, y, {}, 0, 0};
      if (!geometry.right_region(Eigen::Vector2d(x, y), &p.region)) {
        continue;
      }
      const stereo::RowSpan span = stereo::region_span(p.region, y);
      p.x_first = span.x_first;
      p.x_last = span.x_last;
      if (p.x_first < kR || p.x_last + kR >= width || p.x_first > p.x_last) {
        continue;
      }
      points.push_back(p);
    }
  }
  if (points.empty()) {
    std::fprintf(stderr, "bench-peers: no textured left pixel in %s\n", dir.c_str());
    return Outcome::kFailed;
  }
  const std::size_t count = points.size();

  std::vector<int> ours_x(count, -1);
  std::vector<double> ours_s(count, 0.0);
  std::vector<std::uint32_t> ours_candidates(count, 0);
  const double ours_s_time = best_seconds(options.repeats, [&] {
    for (std::size_t i = 0; i < count; ++i) {
      const Point& p = points[i];
      stereo::Matcher::SearchResult result;
      matcher.search(left, p.x, p.y, right, p.region, &result);
      ours_candidates[i] = result.candidates;
      if (result.count > 0U) {
        ours_x[i] = result.peaks[0].x;
        ours_s[i] = stereo::score(result.peaks[0].terms);
      } else {
        ours_x[i] = -1;
        ours_s[i] = 0.0;
      }
    }
  });

  cv::setNumThreads(1);  // one core, as ours
  const cv::Mat left_mat(height, width, CV_8UC1, left_image.pixels.data());
  const cv::Mat right_mat(height, width, CV_8UC1, right_image.pixels.data());
  std::vector<int> cv_x(count, -1);
  std::vector<double> cv_s(count, 0.0);
  cv::Mat result;
  const auto strip_of = [&](const Point& p) {
    return right_mat(cv::Rect(p.x_first - kR, p.y - kR, p.x_last - p.x_first + kSide, kSide));
  };
  const auto template_of = [&](const Point& p) {
    return left_mat(cv::Rect(p.x - kR, p.y - kR, kSide, kSide));
  };
  const double cv_s_time = best_seconds(options.repeats, [&] {
    for (std::size_t i = 0; i < count; ++i) {
      const Point& p = points[i];
      cv::matchTemplate(strip_of(p), template_of(p), result, cv::TM_CCOEFF_NORMED);
      double best = 0.0;
      cv::Point at;
      cv::minMaxLoc(result, nullptr, &best, nullptr, &at);
      cv_x[i] = p.x_first + at.x;
      cv_s[i] = best;
    }
  });

  // The answers: the same best column and score, or a tie within the allowance.
  std::size_t agree = 0;
  std::size_t ties = 0;
  std::size_t differ = 0;
  std::size_t miscounted = 0;
  std::size_t inexact = 0;
  double largest_difference = 0.0;
  double largest_allowed = 0.0;
  std::size_t candidates = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const Point& p = points[i];
    const int windows = p.x_last - p.x_first + 1;
    candidates += static_cast<std::size_t>(windows);
    miscounted += ours_candidates[i] == static_cast<std::uint32_t>(windows) ? 0U : 1U;
    if (ours_x[i] < 0) {  // no positive covariance: OpenCV's best must not be positive either
      agree += cv_s[i] <= kScoreTolerance ? 1U : 0U;
      differ += cv_s[i] <= kScoreTolerance ? 0U : 1U;
      continue;
    }
    inexact +=
        std::fabs(ours_s[i] - exact_score(left, p.x, right, ours_x[i], p.y)) <= kExactTolerance
            ? 0U
            : 1U;
    const double allowed = score_allowance(left, p.x, right, ours_x[i], p.y);
    const double difference = std::fabs(ours_s[i] - cv_s[i]);
    if (ours_x[i] == cv_x[i]) {
      if (difference > largest_difference) {
        largest_difference = difference;
        largest_allowed = allowed;
      }
      agree += difference <= allowed ? 1U : 0U;
      differ += difference <= allowed ? 0U : 1U;
      continue;
    }
    cv::matchTemplate(strip_of(p), template_of(p), result, cv::TM_CCOEFF_NORMED);
    const double cv_at_ours = result.at<float>(0, ours_x[i] - p.x_first);
    const bool tie = difference <= allowed && std::fabs(cv_at_ours - ours_s[i]) <= allowed;
    ties += tie ? 1U : 0U;
    differ += tie ? 0U : 1U;
  }
  const bool agreed = differ == 0U && miscounted == 0U && inexact == 0U &&
                      static_cast<double>(ties) <= kMaxTieFraction * static_cast<double>(count);

  const double per_pixel = static_cast<double>(candidates) / static_cast<double>(count);
  std::printf(
      "NCC per correlated pixel, Cones %d x %d: %zu textured left pixels (a %d px grid), each "
      "against\n  the %.0f 7x7 windows of disparity 0..%.0f px on its row, best of %d "
      "(seconds, ours / theirs):\n",
      width, height, count, kGridStepPx, per_pixel, kMaxDisparityPx, options.repeats);
  std::printf(
      "  theirs: OpenCV %s cv::matchTemplate TM_CCOEFF_NORMED and cv::minMaxLoc per pixel, "
      "%d thread (cv::setNumThreads(1)), IPP %s\n",
      CV_VERSION, cv::getNumThreads(), cv::ipp::useIPP() ? "on" : "off");
  std::printf(
      "  search   ours %.6f  opencv %.6f  ratio %.2f  (us per pixel: ours %.2f, opencv %.2f)\n",
      ours_s_time, cv_s_time, ours_s_time / cv_s_time,
      1e6 * ours_s_time / static_cast<double>(count), 1e6 * cv_s_time / static_cast<double>(count));
  std::printf(
      "  best window: the same column and score at %zu of %zu pixels, ties %zu (another column "
      "as good\n    within the allowance; at most %.0f), differ %zu\n",
      agree, count, ties, kMaxTieFraction * static_cast<double>(count), differ);
  std::printf(
      "  scores: ours exact (within %.0e of the definition in double) at %zu of %zu; opencv's "
      "float ones\n    within %.0e + %.0e mean_a mean_b / (sd_a sd_b) of ours, largest "
      "difference %.1e (allowed there %.1e)\n",
      kExactTolerance, count - inexact, count, kScoreTolerance, kFloatRoundingPerRatio,
      largest_difference, largest_allowed);
  if (miscounted != 0U) {
    std::printf("  ours scored another number of windows than OpenCV at %zu pixels\n", miscounted);
  }
  return agreed ? Outcome::kAgreed : Outcome::kFailed;
}

}  // namespace rovernav::bench_peers
