#include "fsw/registration/adaptive_threshold.hpp"

#include "fsw/config/registration_config.hpp"
#include "platform/assert.hpp"

namespace rovernav::registration {

ThresholdCase threshold_case(double mu_m, double resolution_m) {
  RN_ASSERT(resolution_m > 0.0);
  if (mu_m < resolution_m) {
    return ThresholdCase::kQuiteGood;
  }
  if (mu_m < 3.0 * resolution_m) {
    return ThresholdCase::kStillGood;
  }
  if (mu_m < 6.0 * resolution_m) {
    return ThresholdCase::kNotTooBad;
  }
  return ThresholdCase::kReallyBad;
}

double next_max_distance_m(ThresholdCase which, double mu_m, double sigma_m, double xi_m) {
  switch (which) {
    case ThresholdCase::kQuiteGood:
      return mu_m + 3.0 * sigma_m;
    case ThresholdCase::kStillGood:
      return mu_m + 2.0 * sigma_m;
    case ThresholdCase::kNotTooBad:
      return mu_m + sigma_m;
    case ThresholdCase::kReallyBad:
      return xi_m;
  }
  return xi_m;
}

double histogram_valley_m(const std::uint32_t* counts, std::size_t bins, double bin_width_m) {
  RN_ASSERT(counts != nullptr && bins >= 1U && bins <= config::kIcpHistogramBins);
  const double upper_edge_m = static_cast<double>(bins) * bin_width_m;
  // 1-2-1 smoothing with the edge bins repeated, so that one noisy bin makes no peak or valley.
  std::uint32_t smooth[config::kIcpHistogramBins];
  std::uint32_t highest = 0;
  for (std::size_t i = 0; i < bins; ++i) {
    const std::uint32_t before = counts[i == 0U ? 0U : i - 1U];
    const std::uint32_t after = counts[i + 1U == bins ? i : i + 1U];
    smooth[i] = before + 2U * counts[i] + after;
    if (smooth[i] > highest) {
      highest = smooth[i];
    }
  }
  if (highest == 0U) {
    return upper_edge_m;
  }
  // The first peak: the first bin at least a fifth of the highest that the next does not exceed.
  std::size_t peak = bins;
  for (std::size_t i = 0; i < bins; ++i) {
    const bool high_enough = 5U * static_cast<std::uint64_t>(smooth[i]) >= highest;
    const bool not_rising = i + 1U == bins || smooth[i + 1U] <= smooth[i];
    if (high_enough && not_rising) {
      peak = i;
      break;
    }
  }
  // The valley: walking down from the peak, the first bin after which the counts rise again.
  for (std::size_t j = peak + 1U; j + 1U < bins; ++j) {
    if (smooth[j + 1U] > smooth[j]) {
      return static_cast<double>(j + 1U) * bin_width_m;
    }
  }
  return upper_edge_m;
}

}  // namespace rovernav::registration
