#include "fsw/rangemap/range_map.hpp"

#include "platform/assert.hpp"

namespace rovernav::rangemap {

const char* reject_reason_name(RejectReason reason) {
  switch (reason) {
    case RejectReason::kWindowOutside:
      return "window-outside";
    case RejectReason::kFlatWindow:
      return "flat-window";
    case RejectReason::kNoCandidates:
      return "no-candidates";
    case RejectReason::kBelowThreshold:
      return "below-threshold";
    case RejectReason::kNotUnique:
      return "not-unique";
    case RejectReason::kLeftRightMismatch:
      return "left-right-mismatch";
    case RejectReason::kPeakOnBorder:
      return "peak-on-border";
    case RejectReason::kHalfWindowMismatch:
      return "half-window-mismatch";
    case RejectReason::kTriangulationFailed:
      return "triangulation-failed";
    case RejectReason::kOutOfRange:
      return "out-of-range";
    case RejectReason::kCapacityFull:
      return "capacity-full";
    case RejectReason::kCount:
    default:
      return "unknown";
  }
}

const char* stage_name(Stage stage) {
  switch (stage) {
    case Stage::kWavelet:
      return "wavelet";
    case Stage::kInterestPoints:
      return "interest-points";
    case Stage::kCorrelation:
      return "correlation";
    case Stage::kTriangulation:
      return "triangulation";
    case Stage::kRefinement:
      return "refinement";
    case Stage::kCount:
    default:
      return "unknown";
  }
}

std::size_t level_index(std::uint8_t step_px) {
  switch (step_px) {
    case 16:
      return 0;
    case 8:
      return 1;
    case 4:
      return 2;
    case 2:
      return 3;
    case 1:
      return 4;
    default:
      RN_ASSERT(false);
      return 0;
  }
}

std::uint32_t RangeMapStats::total_rejected() const {
  std::uint32_t total = 0;
  for (std::size_t i = 0; i < kRejectReasonCount; ++i) {
    total += rejected[i];
  }
  return total;
}

const RangePoint& RangeMap::at(std::size_t i) const {
  RN_ASSERT(i < size_);
  return points_[i];
}

RangePoint& RangeMap::mutable_at(std::size_t i) {
  RN_ASSERT(i < size_);
  return points_[i];
}

void RangeMap::reset(bool metric) {
  size_ = 0;
  metric_ = metric;
  stats_ = RangeMapStats{};
}

bool RangeMap::push(const RangePoint& point) {
  if (size_ >= capacity_) {
    return false;
  }
  points_[size_++] = point;
  return true;
}

void RangeMap::truncate(std::size_t n) {
  RN_ASSERT(n <= size_);
  size_ = n;
}

}  // namespace rovernav::rangemap
