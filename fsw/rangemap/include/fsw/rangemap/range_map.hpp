#pragma once
// The range map: a capped static list of stereo points with their provenance and the pipeline's
// counts. Registration and planning read it through the nanoflann-style adaptor size()/point(i).
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "fsw/config/rangemap_config.hpp"
#include "fsw/geometry/fixed_point.hpp"
#include "platform/assert.hpp"

namespace rovernav::rangemap {

//! One range-map point, stored in fixed point (fsw/config/rangemap_config.hpp says why each
//! format's resolution suffices).
struct RangePoint {
  fixed::MetresQ3_12 x;  //!< rover frame (the camera models' frame); NaN when not triangulated
  fixed::MetresQ3_12 y;
  fixed::MetresQ3_12 z;
  fixed::PixelsQ10_6 xr;  //!< right pixel, subpixel (eq. (5))
  fixed::PixelsQ10_6 yr;
  std::int16_t score_q15;      //!< NCC score S * 32767
  std::uint16_t xl_px : 11;    //!< left pixel (an interest point, integer), below 2048
  std::uint16_t level_px : 5;  //!< stepsize of the level that found it: 16, 8, 4, 2 or 1
  std::uint16_t yl_px : 11;
  std::uint16_t spare : 5;
};
static_assert(sizeof(RangePoint) == 16, "range-map points are packed into 16 bytes");
static_assert(config::kToolImageMaxWidthPx <= 2048 && config::kToolImageMaxHeightPx <= 2048,
              "left pixels fit 11 bits");

//! Why an interesting point did not become a range-map point.
enum class RejectReason : std::uint8_t {
  kWindowOutside = 0,        //!< the correlation window does not fit in the image
  kFlatWindow = 1,           //!< too little contrast to correlate
  kNoCandidates = 2,         //!< the epipolar search region misses the right image
  kBelowThreshold = 3,       //!< no score above the threshold
  kNotUnique = 4,            //!< a second distinct peak nearly as good (uniqueness test)
  kLeftRightMismatch = 5,    //!< the back match lands elsewhere (left-right check)
  kPeakOnBorder = 6,         //!< the best score is on the search border and rises outside it
  kHalfWindowMismatch = 7,   //!< a textured half of the window does not match (depth edge)
  kTriangulationFailed = 8,  //!< the rays do not meet in front of the cameras
  kOutOfRange = 9,           //!< the triangulated point lies outside the range bounds
  kCapacityFull = 10,        //!< the range map was full
  kCount = 11,
};
constexpr std::size_t kRejectReasonCount = static_cast<std::size_t>(RejectReason::kCount);

//! Short lower-case name of a reason ("below-threshold").
const char* reject_reason_name(RejectReason reason);

//! Pipeline stages whose time (monotonic ns; instructions under QEMU -icount) is recorded.
enum class Stage : std::uint8_t {
  kWavelet = 0,
  kInterestPoints = 1,  //!< the Level-16 grid
  kCorrelation = 2,
  kTriangulation = 3,
  kRefinement = 4,  //!< interest points around dangerous points at the finer levels
  kCount = 5,
};
constexpr std::size_t kStageCount = static_cast<std::size_t>(Stage::kCount);

//! Short lower-case name of a stage ("correlation").
const char* stage_name(Stage stage);

//! Levels 16, 8, 4, 2, 1 as indices 0..4.
constexpr std::size_t kLevelCount = 5;
//! Index of a level's stepsize (16 -> 0, ..., 1 -> 4); the stepsize is one of the five.
std::size_t level_index(std::uint8_t step_px);

//! What the pipeline did, for the terminal and telemetry.
struct RangeMapStats {
  std::uint32_t examined;    //!< grid positions whose texture signature was computed
  std::uint32_t candidates;  //!< interesting points sent to correlation
  std::uint32_t accepted;    //!< points in the map
  std::uint32_t rejected[kRejectReasonCount];
  std::uint32_t candidates_by_level[kLevelCount];
  std::uint32_t accepted_by_level[kLevelCount];
  std::uint64_t stage_ns[kStageCount];
  //! Sum of rejected[] (candidates == accepted + total_rejected()).
  std::uint32_t total_rejected() const;
};

//! A range map over caller-provided storage; use StaticRangeMap<N> to own the storage.
class RangeMap {
 public:
  RangeMap(const RangeMap&) = delete;
  RangeMap& operator=(const RangeMap&) = delete;

  //! Number of points (nanoflann adaptor).
  std::size_t size() const { return size_; }
  //! Point i in metres, rover frame (nanoflann adaptor); i < size(). Inline: the k-d tree's
  //! searches read it per visited point.
  Eigen::Vector3f point(std::size_t i) const {
    RN_ASSERT(i < size_);
    const RangePoint& p = points_[i];
    return Eigen::Vector3f(p.x.to_float(), p.y.to_float(), p.z.to_float());
  }
  //! Point i with its provenance; i < size().
  const RangePoint& at(std::size_t i) const;
  //! The most points the map holds.
  std::size_t capacity() const { return capacity_; }
  //! False for a rectified (uncalibrated) map: its points have no xyz.
  bool metric() const { return metric_; }
  //! Counts of the run that filled the map.
  const RangeMapStats& stats() const { return stats_; }

  // The generator's writing side.
  //! Empties the map and its counts.
  void reset(bool metric);
  //! Appends a point; false when full.
  bool push(const RangePoint& point);
  //! Point i for in-place completion; i < size().
  RangePoint& mutable_at(std::size_t i);
  //! Keeps the first n points; n <= size().
  void truncate(std::size_t n);
  //! The counts, for the generator.
  RangeMapStats& mutable_stats() { return stats_; }

 protected:
  RangeMap(RangePoint* storage, std::size_t capacity) : points_(storage), capacity_(capacity) {}
  ~RangeMap() = default;

 private:
  RangePoint* points_;
  std::size_t capacity_;
  std::size_t size_ = 0;
  bool metric_ = false;
  RangeMapStats stats_{};
};

//! A range map owning static storage for kCapacityPoints points.
template <std::size_t kCapacityPoints>
class StaticRangeMap final : public RangeMap {
 public:
  StaticRangeMap() : RangeMap(storage_, kCapacityPoints) {}

 private:
  RangePoint storage_[kCapacityPoints];
};

//! The flight range map (config::kRangeMapCapacityPoints).
using FlightRangeMap = StaticRangeMap<config::FlightRangeMapTraits::kCapacityPoints>;
//! The host tools' range map.
using ToolRangeMap = StaticRangeMap<config::ToolRangeMapTraits::kCapacityPoints>;

}  // namespace rovernav::rangemap
