#include "fsw/imaging/exposure.hpp"

#include <cmath>

#include "fsw/config/health_config.hpp"
#include "platform/assert.hpp"

namespace rovernav::imaging {

ExposureStats exposure_stats(const GreyView& image, std::uint32_t step_px,
                             std::uint8_t saturated_grey) {
  RN_ASSERT(step_px >= 1U && image.pixels != nullptr);
  // Integer sums: 256 x 243 samples of 255^2 fit 32 bits many times over; 64 bits for any size.
  std::uint64_t sum = 0;
  std::uint64_t sum_sq = 0;
  std::uint32_t saturated = 0;
  std::uint32_t samples = 0;
  for (std::uint32_t y = 0; y < image.height_px; y += step_px) {
    const std::uint8_t* row = image.pixels + static_cast<std::size_t>(y) * image.width_px;
    for (std::uint32_t x = 0; x < image.width_px; x += step_px) {
      const std::uint32_t g = row[x];
      sum += g;
      sum_sq += g * g;
      saturated += (g >= saturated_grey) ? 1U : 0U;
      ++samples;
    }
  }
  ExposureStats stats{samples, 0.0, 0.0, 0.0};
  if (samples == 0U) {
    return stats;
  }
  const double n = static_cast<double>(samples);
  stats.mean_grey = static_cast<double>(sum) / n;
  const double variance = static_cast<double>(sum_sq) / n - stats.mean_grey * stats.mean_grey;
  stats.std_grey = variance > 0.0 ? std::sqrt(variance) : 0.0;
  stats.saturated_fraction = static_cast<double>(saturated) / n;
  return stats;
}

Exposure check_exposure(const GreyView& image) {
  const ExposureStats s =
      exposure_stats(image, config::kExposureSampleStepPx, config::kSaturatedGrey);
  // Saturation first: an all-white frame is blank too, but over-exposure is what went wrong.
  if (s.samples > 0U && s.saturated_fraction > config::kSaturatedFrameMaxFraction) {
    return Exposure::kSaturated;
  }
  if (s.samples == 0U || s.std_grey < config::kBlankFrameMaxStdGrey) {
    return Exposure::kBlank;
  }
  return Exposure::kGood;
}

}  // namespace rovernav::imaging
