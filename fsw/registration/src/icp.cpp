#include "fsw/registration/icp.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace rovernav::registration {

Config default_config() {
  Config config{};
  config.surface = Surface::kTangentPlanes;
  config.max_iterations = config::kIcpDefaultMaxIterations;
  config.max_source_points = config::kIcpDefaultSourcePoints;
  config.data_resolution_m = 0.0;
  config.initial_max_distance_m = 0.0;
  config.min_max_distance_m = 0.0;
  config.convergence_translation_m = config::kIcpConvergenceTranslationM;
  config.convergence_rotation_rad = config::kIcpConvergenceRotationRad;
  config.max_correction_translation_m = config::kIcpMaxCorrectionTranslationM;
  config.max_correction_rotation_rad = config::kIcpMaxCorrectionRotationRad;
  config.min_matches = config::kIcpMinMatches;
  config.min_matched_fraction = config::kIcpMinMatchedFraction;
  config.accelerate = true;
  return config;
}

const char* status_name(Status status) {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kTooFewMatches:
      return "too few matches";
    case Status::kDiverged:
      return "diverged";
    case Status::kBadInput:
      return "bad input";
    case Status::kDegenerate:
      return "degenerate (matches collinear)";
  }
  return "unknown";
}

bool is_valid(const Config& config) {
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const bool surface_ok =
      config.surface == Surface::kPoints || config.surface == Surface::kTangentPlanes;
  const bool source_points_ok =
      config.max_source_points == 0U || config.max_source_points >= config.min_matches;
  return surface_ok && source_points_ok && config.max_iterations >= 1U &&
         config.max_iterations <= config::kIcpIterationLimit &&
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

void StepExtrapolator::reset(double length_m) {
  RN_ASSERT(length_m > 0.0);
  length_m_ = length_m;
  have_last_ = false;
  extendable_ = false;
  to_come_ = 1.0;
}

double StepExtrapolator::observe(const Eigen::Matrix3d& r0, const Eigen::Vector3d& t0,
                                 const Eigen::Matrix3d& r1, const Eigen::Vector3d& t1) {
  // The step as a left increment (dr, dt): r1 = dr r0, t1 = dr t0 + dt.
  const Eigen::Matrix3d dr = r1 * r0.transpose();
  shift_m_ = t1 - dr * t0;
  const Eigen::AngleAxisd turn(dr);
  turn_angle_rad_ = turn.angle();
  turn_axis_ = turn.axis();
  const Eigen::Vector3d omega = length_m_ * turn_angle_rad_ * turn_axis_;
  const double step[6] = {omega.x(),    omega.y(),    omega.z(),
                          shift_m_.x(), shift_m_.y(), shift_m_.z()};
  double dot = 0.0;
  double norm2 = 0.0;
  double last2 = 0.0;
  for (int i = 0; i < 6; ++i) {
    dot += step[i] * last_[i];
    norm2 += step[i] * step[i];
    last2 += last_[i] * last_[i];
    last_[i] = step[i];
  }
  const bool had_last = have_last_;
  have_last_ = true;
  extendable_ = false;
  if (!had_last) {
    // Right after an extrapolation there is no ratio yet: keep the last estimate, so that the
    // first small step of a slow series is not taken for convergence.
    return to_come_;
  }
  to_come_ = 1.0;
  if (!(norm2 > 0.0) || !(last2 > 0.0)) {
    return to_come_;
  }
  const double cosine = dot / std::sqrt(norm2 * last2);
  const double ratio = std::sqrt(norm2 / last2);
  if (!(cosine > config::kIcpAlignedStepsCosine) || !(ratio < 1.0)) {
    return to_come_;
  }
  const double series = ratio / (1.0 - ratio);  // steps still to come
  steps_ = series < config::kIcpMaxExtrapolationSteps ? series : config::kIcpMaxExtrapolationSteps;
  extendable_ = true;
  to_come_ = 1.0 + series;
  return to_come_;
}

bool StepExtrapolator::extend(Eigen::Matrix3d* r1, Eigen::Vector3d* t1) {
  if (!extendable_) {
    return false;
  }
  const Eigen::Matrix3d extra(Eigen::AngleAxisd(steps_ * turn_angle_rad_, turn_axis_));
  *r1 = extra * *r1;
  *t1 = extra * *t1 + steps_ * shift_m_;
  have_last_ = false;  // two fresh steps before the next extrapolation
  extendable_ = false;
  return true;
}

void plane_normal(const Eigen::Vector3f* points, std::size_t count, std::int8_t normal[3]) {
  normal[0] = 0;
  normal[1] = 0;
  normal[2] = 0;
  if (count < 3U) {
    return;
  }
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  for (std::size_t k = 0; k < count; ++k) {
    mean += points[k];
  }
  mean /= static_cast<float>(count);
  Eigen::Matrix3f scatter = Eigen::Matrix3f::Zero();
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3f d = points[k] - mean;
    scatter.noalias() += d * d.transpose();
  }
  // Closed-form 3x3 eigen decomposition, eigenvalues ascending: the normal is the first vector.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eigen;
  eigen.computeDirect(scatter);
  const Eigen::Vector3f spread = eigen.eigenvalues();
  if (eigen.info() != Eigen::Success || !(spread(2) > 0.0F) ||
      spread(1) < config::kIcpMinPlanarity * spread(2)) {
    return;
  }
  const Eigen::Vector3f n = eigen.eigenvectors().col(0).normalized();
  if (!n.allFinite()) {
    return;
  }
  for (int axis = 0; axis < 3; ++axis) {
    normal[axis] = static_cast<std::int8_t>(std::lround(127.0F * n[axis]));
  }
}

}  // namespace detail
}  // namespace rovernav::registration
