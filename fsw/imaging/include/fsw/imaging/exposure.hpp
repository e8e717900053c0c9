#pragma once
// Exposure check of an acquired frame, before correlation: a blank frame (no texture anywhere:
// a lens cap, a dead sensor, a zeroed buffer) and an over-exposed one (most of the view clipped)
// cannot be mapped, and correlating them wastes the iteration's budget or maps noise.
#include <cstdint>

#include "fsw/imaging/image.hpp"

namespace rovernav::imaging {

//! Statistics of a frame sampled on a regular grid.
struct ExposureStats {
  std::uint32_t samples;
  double mean_grey;
  double std_grey;
  double saturated_fraction;  //!< samples at or above the saturation level
};

//! Samples every `step_px`-th pixel of every `step_px`-th row (step_px >= 1).
ExposureStats exposure_stats(const GreyView& image, std::uint32_t step_px,
                             std::uint8_t saturated_grey);

//! What the exposure check found.
enum class Exposure : std::uint8_t { kGood = 0, kBlank = 1, kSaturated = 2 };

//! Saturated above config::kSaturatedFrameMaxFraction, else blank below
//! config::kBlankFrameMaxStdGrey (sampled every config::kExposureSampleStepPx), else good.
Exposure check_exposure(const GreyView& image);

}  // namespace rovernav::imaging
