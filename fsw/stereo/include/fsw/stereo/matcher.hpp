#pragma once
// Correlation of one left pixel along its epipolar region in the right image (section 2.1.2):
// best 7x7 NCC above the threshold, optional uniqueness test and left-right consistency check,
// then subpixel refinement (section 2.1.3, eq. (5)) in columns, and in rows when the region
// spans rows (a rectified pair searched on its row alone keeps that exact row).
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "fsw/imaging/image.hpp"
#include "fsw/stereo/epipolar.hpp"
#include "fsw/stereo/ncc.hpp"

namespace rovernav::stereo {

//! Matching parameters.
struct MatchConfig {
  double threshold;              //!< accept when S > threshold, in (0, 1)
  bool uniqueness_test;          //!< reject when a distinct second peak is nearly as good
  double uniqueness_ratio;       //!< second / best at or above this is ambiguous, in (0, 1]
  std::uint16_t peak_radius_px;  //!< candidates within this (Chebyshev) belong to one peak
  bool left_right_check;         //!< match back from the right pixel into the left image
  std::uint16_t left_right_tolerance_px;  //!< the back match must land this near the start
  double min_stddev_grey;                 //!< windows flatter than this are not correlated, >= 0
  bool half_window_test;  //!< reject when a half of the window disagrees (a depth edge inside)
  double half_window_threshold;  //!< each textured half must score at least this, in [-1, 1)
  //! Cancel eq. (5)'s pull toward whole pixels (see match()): fit again to scores sampled half a
  //! pixel off the integer ones and average the two estimates (Shimizu and Okutomi, 2001).
  bool subpixel_error_cancel;
};

//! The flight defaults: threshold 0.8, every check on, subpixel error cancelled.
MatchConfig default_match_config();

//! What became of one left pixel.
enum class MatchOutcome : std::uint8_t {
  kAccepted = 0,
  kWindowOutside = 1,       //!< the left window does not fit in the image
  kFlatWindow = 2,          //!< the left window has too little contrast to correlate
  kNoCandidates = 3,        //!< the search region misses the right image
  kBelowThreshold = 4,      //!< no candidate scored above the threshold
  kNotUnique = 5,           //!< a second, distinct peak scored nearly as well
  kLeftRightMismatch = 6,   //!< the match back from the right image lands elsewhere
  kPeakOnBorder = 7,        //!< the best score lies on the column border and rises outside it
  kHalfWindowMismatch = 8,  //!< a textured half of the window does not match (a depth edge)
  kCount = 9,
};

//! Short lower-case name of an outcome ("below-threshold").
const char* outcome_name(MatchOutcome outcome);

//! A match: the right pixel to subpixel precision and its score.
struct Match {
  Eigen::Vector2d right_px;  //!< integer best plus the subpixel offsets
  int right_x_px;            //!< integer best
  int right_y_px;
  double score;              //!< S at the integer best
  std::uint32_t candidates;  //!< windows scored in the forward search
};

//! Correlator; holds no image state, so one instance serves any pair.
class Matcher {
 public:
  Matcher() = default;
  //! False (and unconfigured) on an invalid configuration.
  bool configure(const MatchConfig& config);
  //! Matches left pixel (xl, yl) into `right` inside geometry.right_region(); fills `match` on
  //! kAccepted. The two views have the same size.
  MatchOutcome match(const imaging::GreyView& left, const imaging::GreyView& right,
                     const EpipolarGeometry& geometry, int xl, int yl, Match* match) const;
  //! The configuration in use.
  const MatchConfig& config() const { return config_; }

  //! Best peaks kept per search.
  static constexpr std::size_t kMaxPeaks = 4;

  //! One peak of a search: position and terms.
  struct Peak {
    int x;
    int y;
    NccTerms terms;
  };
  //! What a search found: distinct peaks above the tracking threshold, best first.
  struct SearchResult {
    Peak peaks[kMaxPeaks];
    std::size_t count;
    std::uint32_t candidates;
  };
  //! Scores every window of `image` inside `region` against the window at (x, y) of `ref`.
  void search(const imaging::GreyView& ref, int x, int y, const imaging::GreyView& image,
              const SearchRegion& region, SearchResult* result) const;

 private:
  MatchConfig config_{};
  std::uint32_t threshold_q13_ = 0;
  std::uint32_t track_q13_ = 0;
  std::uint32_t min_variance_ = 0;
  bool configured_ = false;
};

}  // namespace rovernav::stereo
