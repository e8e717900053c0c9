#include "fsw/registration/icp.hpp"

#include <cmath>

namespace rovernav::registration {

Config default_config() {
  Config config{};
  config.max_iterations = config::kIcpDefaultMaxIterations;
  config.data_resolution_m = 0.0;
  config.initial_max_distance_m = 0.0;
  config.min_max_distance_m = 0.0;
  config.convergence_translation_m = config::kIcpConvergenceTranslationM;
  config.convergence_rotation_rad = config::kIcpConvergenceRotationRad;
  config.max_correction_translation_m = config::kIcpMaxCorrectionTranslationM;
  config.max_correction_rotation_rad = config::kIcpMaxCorrectionRotationRad;
  config.min_matches = config::kIcpMinMatches;
  config.min_matched_fraction = config::kIcpMinMatchedFraction;
  return config;
}

bool is_valid(const Config& config) {
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  return config.max_iterations >= 1U && config.max_iterations <= config::kIcpIterationLimit &&
         non_negative(config.data_resolution_m) && non_negative(config.initial_max_distance_m) &&
         non_negative(config.min_max_distance_m) && positive(config.convergence_translation_m) &&
         positive(config.convergence_rotation_rad) &&
         positive(config.max_correction_translation_m) &&
         positive(config.max_correction_rotation_rad) && config.min_matches >= 3U &&
         std::isfinite(config.min_matched_fraction) && config.min_matched_fraction >= 0.0 &&
         config.min_matched_fraction <= 1.0;
}

namespace detail {

namespace {
std::int32_t clamp_to_int32(double value) {
  if (!(value < 2.0e9)) {
    return 2'000'000'000;
  }
  if (!(value > -2.0e9)) {
    return -2'000'000'000;
  }
  return static_cast<std::int32_t>(value);
}
}  // namespace

void finish(Status status, std::size_t source_points, std::size_t target_points, Result* result) {
  if (result != nullptr) {
    result->status = status;
    result->dx_m = result->translation.x();
    result->dy_m = result->translation.y();
    result->dtheta_rad = yaw_rad(result->rotation);
  }
  const std::int32_t iterations =
      result == nullptr ? 0 : static_cast<std::int32_t>(result->iterations);
  const std::int32_t matches = result == nullptr ? 0 : static_cast<std::int32_t>(result->matches);
  switch (status) {
    case Status::kOk:
      if (result != nullptr && !result->converged) {
        events::raise(kEventNotConverged, platform::Severity::kWarning, iterations,
                      clamp_to_int32(result->mu_m * 1.0e6));
      }
      break;
    case Status::kBadInput:
      events::raise(kEventBadInput, platform::Severity::kWarning,
                    clamp_to_int32(static_cast<double>(source_points)),
                    clamp_to_int32(static_cast<double>(target_points)));
      break;
    case Status::kTooFewMatches:
      events::raise(kEventTooFewMatches, platform::Severity::kWarning, matches, iterations);
      break;
    case Status::kDiverged:
      events::raise(kEventDiverged, platform::Severity::kWarning, iterations,
                    result == nullptr ? 0 : clamp_to_int32(result->translation.norm() * 1.0e3));
      break;
    case Status::kDegenerate:
      events::raise(kEventDegenerate, platform::Severity::kWarning, matches, iterations);
      break;
  }
}

float median(float* values, std::size_t count) {
  RN_ASSERT(values != nullptr && count >= 1U);
  // Insertion sort: count is at most config::kIcpResolutionSamples.
  for (std::size_t i = 1; i < count; ++i) {
    const float v = values[i];
    std::size_t j = i;
    while (j > 0U && values[j - 1U] > v) {
      values[j] = values[j - 1U];
      --j;
    }
    values[j] = v;
  }
  return values[count / 2U];
}

}  // namespace detail
}  // namespace rovernav::registration
