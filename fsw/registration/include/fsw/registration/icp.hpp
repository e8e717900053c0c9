#pragma once
// Range-map registration (paper section 2.2): iterative closest points minimising eq. (6) over
// closest-point matches of eq. (7) from a k-d tree, with Zhang's (1994) adaptive maximum match
// distance D_max and a closed-form rigid motion per iteration.
//
// FRAME CONVENTION. source = the CURRENT range map (points in the current rover frame); target =
// the PREVIOUS range map (points in the previous rover frame). The result (R, T) satisfies
//   R * source + T ~ target,
// so (R, T) is the pose of the current rover frame in the previous rover frame: the rover's motion
// since the previous map, expressed in the previous rover frame (x forward, y left, z up; origin
// on the ground under the rover centre). In-plane: dx_m = T.x (forward), dy_m = T.y (left),
// dtheta_rad = the rotation about z nearest to R (CCW positive), which stays right when small
// roll and pitch remain. The initial guess (dead reckoning in flight) uses the same convention.
//
// Clouds are read through adaptors (point_cloud.hpp) and never copied. Memory per instance:
// Capacity * (2 index + 1 axis) bytes for the tree plus Capacity * 1 index for the matches (an
// index is 2 bytes up to 65,534 points).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fsw/config/registration_config.hpp"
#include "fsw/events/events.hpp"
#include "fsw/registration/adaptive_threshold.hpp"
#include "fsw/registration/kd_tree.hpp"
#include "fsw/registration/rigid_motion.hpp"
#include "platform/assert.hpp"

namespace rovernav::registration {

enum EventId : std::uint16_t {
  kEventBadInput = events::kRegistrationBase + 1,       //!< arg0 source points, arg1 target points
  kEventTooFewMatches = events::kRegistrationBase + 2,  //!< arg0 matches, arg1 iteration
  kEventDiverged = events::kRegistrationBase + 3,       //!< arg0 iteration, arg1 |T| in mm
  kEventDegenerate = events::kRegistrationBase + 4,     //!< arg0 matches, arg1 iteration
  kEventNotConverged = events::kRegistrationBase + 5,   //!< arg0 iterations, arg1 mu in um
};

//! Outcome of a registration. Only kOk carries a motion to use.
enum class Status : std::uint8_t {
  kOk,             //!< R, T estimated (check `converged` too)
  kTooFewMatches,  //!< fewer pairs than min_matches or min_matched_fraction of the source
  kDiverged,       //!< the motion left the allowed correction of the initial guess, or not finite
  kBadInput,       //!< empty, oversized or non-finite cloud, no target set, or a non-rigid guess
  kDegenerate,     //!< matched pairs (nearly) collinear: the rotation is not determined
};

//! Registration parameters; configure() validates them.
struct Config {
  std::uint32_t max_iterations;         //!< 1 .. config::kIcpIterationLimit
  double data_resolution_m;             //!< D; 0 = estimate from the target (median NN spacing)
  double initial_max_distance_m;        //!< D_max^0; 0 = 20 D (Zhang)
  double min_max_distance_m;            //!< floor of D_max; 0 = 1 D
  double convergence_translation_m;     //!< converged when |change of T| is below this ...
  double convergence_rotation_rad;      //!< ... and the change of R is below this
  double max_correction_translation_m;  //!< diverged when |T - T_initial| exceeds this
  double max_correction_rotation_rad;   //!< diverged when angle(R R_initial^T) exceeds this
  std::uint32_t min_matches;            //!< too few matches below this (>= 3)
  double min_matched_fraction;          //!< too few matches below this fraction of the source
};

//! The navigation executive's defaults (fsw/config/registration_config.hpp).
Config default_config();

//! True when every field of `config` is in range.
bool is_valid(const Config& config);

//! What a registration found; R and T follow the frame convention above.
struct Result {
  Status status;                //!< kOk or why not
  Eigen::Matrix3d rotation;     //!< R (the last estimate, also on failure)
  Eigen::Vector3d translation;  //!< T in metres
  double dx_m;                  //!< forward motion, previous rover frame
  double dy_m;                  //!< leftward motion, previous rover frame
  double dtheta_rad;            //!< heading change, CCW about z
  std::uint32_t iterations;     //!< iterations run
  bool converged;               //!< the change of motion fell below the convergence bounds
  double matched_fraction;      //!< pairs used in the last iteration / source points
  std::uint32_t matches;        //!< pairs used in the last iteration
  double mu_m;                  //!< mean distance of those pairs
  double sigma_m;               //!< their standard deviation
  double resolution_m;          //!< the data resolution D used
  double max_distance_m;        //!< the last D_max
  std::uint16_t case_iterations[kThresholdCases];  //!< iterations per ThresholdCase
};

namespace detail {
//! Fills dx, dy, dtheta from R, T, sets the status and raises its event.
void finish(Status status, std::size_t source_points, std::size_t target_points, Result* result);
//! The median of values[0..count) (reorders them); count >= 1.
float median(float* values, std::size_t count);
}  // namespace detail

//! Zhang's adaptive ICP over clouds of up to Capacity points each (source and target).
template <std::size_t Capacity>
class Icp {
 public:
  using Tree = KdTree<Capacity>;
  using Index = typename Tree::Index;
  static constexpr Index kNoMatch = static_cast<Index>(~static_cast<Index>(0));

  Icp() = default;

  //! Validates and stores `config`; false (and unconfigured) when it is out of range.
  bool configure(const Config& config);

  //! Indexes the target (previous range map) and fixes its data resolution D; kBadInput when it
  //! is empty, above Capacity, non-finite, or D cannot be estimated. Can run while the rover
  //! moves, before the next map exists.
  template <class Target>
  Status set_target(const Target& target);

  //! Registers `source` onto the target given to set_target (pass the same cloud again), from
  //! the initial guess (R0, T0).
  template <class Source, class Target>
  Result register_source(const Source& source, const Target& target,
                         const Eigen::Matrix3d& initial_rotation,
                         const Eigen::Vector3d& initial_translation);

  //! As above, with the initial guess as an isometry.
  template <class Source, class Target>
  Result register_source(const Source& source, const Target& target,
                         const Eigen::Isometry3d& initial) {
    return register_source(source, target, Eigen::Matrix3d(initial.linear()),
                           Eigen::Vector3d(initial.translation()));
  }

  //! set_target(target) then register_source(source, target, initial).
  template <class Source, class Target>
  Result register_maps(const Source& source, const Target& target,
                       const Eigen::Isometry3d& initial);

  //! The stored configuration.
  const Config& config() const { return config_; }
  //! The data resolution D of the current target (0 before set_target).
  double resolution_m() const { return resolution_m_; }
  //! The tree over the current target.
  const Tree& tree() const { return tree_; }

 private:
  Config config_{};
  bool configured_ = false;
  double resolution_m_ = 0.0;
  std::size_t target_points_ = 0;
  Eigen::Vector3d target_centroid_ = Eigen::Vector3d::Zero();
  Tree tree_;
  Index match_[Capacity];  // closest target point per source point, or kNoMatch
};

template <std::size_t Capacity>
bool Icp<Capacity>::configure(const Config& config) {
  configured_ = is_valid(config);
  if (configured_) {
    config_ = config;
  }
  return configured_;
}

template <std::size_t Capacity>
template <class Target>
Status Icp<Capacity>::set_target(const Target& target) {
  RN_ASSERT(configured_);
  target_points_ = 0;
  resolution_m_ = 0.0;
  if (!tree_.build(target)) {
    detail::finish(Status::kBadInput, 0U, target.size(), nullptr);
    return Status::kBadInput;
  }
  const std::size_t n = target.size();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    sum += target.point(i).template cast<double>();
  }
  target_centroid_ = sum / static_cast<double>(n);
  double resolution_m = config_.data_resolution_m;
  if (resolution_m == 0.0) {
    // D: the median spacing to the nearest other point, over evenly spread samples.
    float spacing_m[config::kIcpResolutionSamples];
    std::size_t found = 0;
    const std::size_t samples =
        n < config::kIcpResolutionSamples ? n : config::kIcpResolutionSamples;
    for (std::size_t s = 0; s < samples; ++s) {
      Neighbour neighbour{};
      if (tree_.nearest_other(target, target.point(s * n / samples),
                              std::numeric_limits<float>::infinity(), &neighbour)) {
        spacing_m[found++] = std::sqrt(neighbour.squared_distance_m2);
      }
    }
    resolution_m = found == 0U ? 0.0 : static_cast<double>(detail::median(spacing_m, found));
  }
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m)) {
    detail::finish(Status::kBadInput, 0U, n, nullptr);
    return Status::kBadInput;
  }
  resolution_m_ = resolution_m;
  target_points_ = n;
  return Status::kOk;
}

template <std::size_t Capacity>
template <class Source, class Target>
Result Icp<Capacity>::register_maps(const Source& source, const Target& target,
                                    const Eigen::Isometry3d& initial) {
  if (set_target(target) != Status::kOk) {
    Result result{};
    result.rotation = initial.linear();
    result.translation = initial.translation();
    detail::finish(Status::kBadInput, source.size(), target.size(), &result);
    return result;
  }
  return register_source(source, target, initial);
}

template <std::size_t Capacity>
template <class Source, class Target>
Result Icp<Capacity>::register_source(const Source& source, const Target& target,
                                      const Eigen::Matrix3d& initial_rotation,
                                      const Eigen::Vector3d& initial_translation) {
  RN_ASSERT(configured_);
  Result result{};
  result.rotation = initial_rotation;
  result.translation = initial_translation;
  result.resolution_m = resolution_m_;
  const std::size_t m = source.size();
  const bool target_ok = target_points_ > 0U && target.size() == target_points_;
  if (!target_ok || m == 0U || m > Capacity || !is_rotation(initial_rotation, 1.0e-6) ||
      !initial_translation.allFinite()) {
    detail::finish(Status::kBadInput, m, target.size(), &result);
    return result;
  }
  Eigen::Vector3d source_sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector3f x = source.point(i);
    if (!x.allFinite()) {
      detail::finish(Status::kBadInput, m, target.size(), &result);
      return result;
    }
    source_sum += x.cast<double>();
  }
  const Eigen::Vector3d source_centroid = source_sum / static_cast<double>(m);

  const double d_m = resolution_m_;
  const double floor_m = config_.min_max_distance_m > 0.0
                             ? config_.min_max_distance_m
                             : config::kIcpMinMaxDistanceResolutions * d_m;
  double max_distance_m = config_.initial_max_distance_m > 0.0
                              ? config_.initial_max_distance_m
                              : config::kIcpInitialMaxDistanceResolutions * d_m;
  if (max_distance_m < floor_m) {
    max_distance_m = floor_m;
  }
  const double fraction_needed = config_.min_matched_fraction * static_cast<double>(m);
  const std::uint32_t needed = config_.min_matches > fraction_needed
                                   ? config_.min_matches
                                   : static_cast<std::uint32_t>(std::ceil(fraction_needed));
  Eigen::Matrix3d rotation = initial_rotation;
  Eigen::Vector3d translation = initial_translation;
  RigidMotionAccumulator pairs;

  for (std::uint32_t iteration = 1; iteration <= config_.max_iterations; ++iteration) {
    result.iterations = iteration;
    const Eigen::Matrix3f r_f = rotation.cast<float>();
    const Eigen::Vector3f t_f = translation.cast<float>();
    const float max_f = static_cast<float>(max_distance_m);
    // Closest points, eq. (7), closer than D_max of the previous iteration.
    std::uint32_t matched = 0;
    double sum_m = 0.0;
    double sum_m2 = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      const Eigen::Vector3f x = r_f * source.point(i) + t_f;
      Neighbour neighbour{};
      if (tree_.nearest(target, x, max_f, &neighbour)) {
        match_[i] = static_cast<Index>(neighbour.index);
        const double d = std::sqrt(static_cast<double>(neighbour.squared_distance_m2));
        sum_m += d;
        sum_m2 += d * d;
        ++matched;
      } else {
        match_[i] = kNoMatch;
      }
    }
    if (matched < needed) {
      result.matches = matched;
      result.matched_fraction = static_cast<double>(matched) / static_cast<double>(m);
      detail::finish(Status::kTooFewMatches, m, target.size(), &result);
      return result;
    }
    const double mu_m = sum_m / matched;
    const double variance_m2 = sum_m2 / matched - mu_m * mu_m;
    const double sigma_m = variance_m2 > 0.0 ? std::sqrt(variance_m2) : 0.0;

    // Zhang's update of D_max from mu, sigma and D.
    const ThresholdCase which = threshold_case(mu_m, d_m);
    double xi_m = max_distance_m;
    if (which == ThresholdCase::kReallyBad) {
      std::uint32_t histogram[config::kIcpHistogramBins] = {};
      const double bin_width_m = max_distance_m / static_cast<double>(config::kIcpHistogramBins);
      for (std::size_t i = 0; i < m; ++i) {
        if (match_[i] != kNoMatch) {
          const Eigen::Vector3f x = r_f * source.point(i) + t_f;
          const double d = static_cast<double>((x - target.point(match_[i])).norm());
          std::size_t bin = static_cast<std::size_t>(d / bin_width_m);
          bin = bin < config::kIcpHistogramBins ? bin : config::kIcpHistogramBins - 1U;
          ++histogram[bin];
        }
      }
      xi_m = histogram_valley_m(histogram, config::kIcpHistogramBins, bin_width_m);
    }
    ++result.case_iterations[static_cast<std::size_t>(which)];
    double next_m = next_max_distance_m(which, mu_m, sigma_m, xi_m);
    next_m = next_m < floor_m ? floor_m : next_m;

    // Keep the pairs within the new D_max and solve eq. (6) in closed form.
    pairs.reset(source_centroid, target_centroid_);
    const double next_m2 = next_m * next_m;
    double kept_sum_m = 0.0;
    double kept_sum_m2 = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      if (match_[i] != kNoMatch) {
        const Eigen::Vector3f x = source.point(i);
        const Eigen::Vector3f y = target.point(match_[i]);
        const double d2 = static_cast<double>((r_f * x + t_f - y).squaredNorm());
        if (d2 < next_m2) {
          pairs.add(x.cast<double>(), y.cast<double>());
          kept_sum_m += std::sqrt(d2);
          kept_sum_m2 += d2;
        }
      }
    }
    const std::uint32_t kept = pairs.count();
    result.matches = kept;
    result.matched_fraction = static_cast<double>(kept) / static_cast<double>(m);
    result.max_distance_m = next_m;
    if (kept < needed) {
      detail::finish(Status::kTooFewMatches, m, target.size(), &result);
      return result;
    }
    result.mu_m = kept_sum_m / kept;
    const double kept_variance_m2 = kept_sum_m2 / kept - result.mu_m * result.mu_m;
    result.sigma_m = kept_variance_m2 > 0.0 ? std::sqrt(kept_variance_m2) : 0.0;

    Eigen::Matrix3d next_rotation;
    Eigen::Vector3d next_translation;
    if (pairs.solve(&next_rotation, &next_translation) != SolveStatus::kOk) {
      detail::finish(Status::kDegenerate, m, target.size(), &result);
      return result;
    }
    const double step_rad = rotation_angle_rad(next_rotation * rotation.transpose());
    const double step_m = (next_translation - translation).norm();
    rotation = next_rotation;
    translation = next_translation;
    max_distance_m = next_m;
    result.rotation = rotation;
    result.translation = translation;
    const double correction_rad = rotation_angle_rad(rotation * initial_rotation.transpose());
    const double correction_m = (translation - initial_translation).norm();
    if (!rotation.allFinite() || !translation.allFinite() ||
        correction_rad > config_.max_correction_rotation_rad ||
        correction_m > config_.max_correction_translation_m) {
      detail::finish(Status::kDiverged, m, target.size(), &result);
      return result;
    }
    if (step_m < config_.convergence_translation_m && step_rad < config_.convergence_rotation_rad) {
      result.converged = true;
      break;
    }
  }
  detail::finish(Status::kOk, m, target.size(), &result);
  return result;
}

}  // namespace rovernav::registration
