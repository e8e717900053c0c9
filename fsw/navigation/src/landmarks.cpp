#include "fsw/navigation/landmarks.hpp"

#include <cmath>

#include "platform/assert.hpp"

namespace rovernav::navigation {
namespace {

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}

bool non_negative(double v) {
  return std::isfinite(v) && v >= 0.0;
}

}  // namespace

double sighting_sigma_m(const LandmarkConfig& config, double range_m) {
  const double ratio = range_m / config.sigma_range_m;
  return ratio > 1.0 ? config.sigma_m * ratio * ratio : config.sigma_m;
}

LandmarkConfig default_landmark_config() {
  return LandmarkConfig{config::kLandmarkSigmaM,
                        config::kLandmarkSigmaRangeM,
                        config::kLandmarkGateChi2,
                        config::kLandmarkMatchM,
                        config::kLandmarkAmbiguityM,
                        config::kLandmarkPairToleranceM,
                        config::kLandmarkCentroidShift,
                        config::kLandmarkMaxRangeM,
                        config::kLandmarkMaxBearingRad,
                        config::kLandmarkMinSizeRadii,
                        config::kLandmarkMaxSizeRadii,
                        config::kLandmarkSizeMarginM,
                        config::kLandmarkRefixDistanceM,
                        config::kLandmarkRefixTurnRad,
                        1U,
                        config::kLandmarkMinFixRadiusM,
                        config::kLandmarkLoneMatchM,
                        config::kLandmarkLoneMatchRad,
                        config::kLandmarkLoneViewRad};
}

bool landmark_config_valid(const LandmarkConfig& c) {
  return positive(c.sigma_m) && positive(c.sigma_range_m) && positive(c.gate_chi2) &&
         positive(c.match_m) && non_negative(c.ambiguity_m) && positive(c.pair_tolerance_m) &&
         non_negative(c.centroid_shift) && positive(c.max_range_m) && positive(c.max_bearing_rad) &&
         c.max_bearing_rad <= geometry::kPi && positive(c.min_size_radii) &&
         positive(c.max_size_radii) && c.min_size_radii <= c.max_size_radii &&
         non_negative(c.size_margin_m) && non_negative(c.refix_distance_m) &&
         non_negative(c.refix_turn_rad) && c.min_sightings >= 1U &&
         c.min_sightings <= config::kMaxClustersPerMap && non_negative(c.min_fix_radius_m) &&
         positive(c.lone_match_m) && non_negative(c.lone_match_rad) && positive(c.lone_view_rad) &&
         c.lone_view_rad <= geometry::kPi;
}

AssociationResult associate_landmarks(const planning::ClusterShape* clusters,
                                      std::size_t cluster_count, const Landmark* landmarks,
                                      std::size_t landmark_count, const geometry::Pose2& pose,
                                      const estimation::Matrix3& covariance,
                                      const LandmarkConfig& config, LandmarkAssociation* out) {
  RN_ASSERT(out != nullptr);
  AssociationResult result{};
  const std::size_t n =
      cluster_count < config::kMaxClustersPerMap ? cluster_count : config::kMaxClustersPerMap;
  const std::size_t m =
      landmark_count < config::kMaxLandmarks ? landmark_count : std::size_t{config::kMaxLandmarks};
  LandmarkAssociation found[config::kMaxClustersPerMap] = {};
  bool keep[config::kMaxClustersPerMap] = {};
  std::size_t count = 0;
  // 1. Each cluster against every rock.
  for (std::size_t i = 0; i < n; ++i) {
    const planning::ClusterShape& k = clusters[i];
    const double range_m = std::hypot(k.x_m, k.y_m);
    if (!(range_m > 0.0) || range_m > config.max_range_m ||
        std::fabs(std::atan2(k.y_m, k.x_m)) > config.max_bearing_rad) {
      continue;
    }
    const double sigma_m = sighting_sigma_m(config, range_m);
    // The cluster as a sighting of each rock: where it puts the rock, how far that is from where
    // the filter expects it (metres, and squared Mahalanobis), and whether that is in the gate.
    bool in_gate[config::kMaxLandmarks] = {};
    double offset_m[config::kMaxLandmarks] = {};
    double bearing_rad[config::kMaxLandmarks] = {};
    std::size_t best = m;
    double best_d2 = HUGE_VAL;
    double best_x_m = 0.0;
    double best_y_m = 0.0;
    for (std::size_t l = 0; l < m; ++l) {
      const Landmark& rock = landmarks[l];
      const double grow = 1.0 + config.centroid_shift * rock.radius_m / range_m;
      const geometry::Pose2 expected =
          geometry::relative_pose(pose, geometry::Pose2{rock.x_m, rock.y_m, 0.0});
      const double x_m = grow * k.x_m;
      const double y_m = grow * k.y_m;
      offset_m[l] = std::hypot(x_m - expected.x_m, y_m - expected.y_m);
      bearing_rad[l] = std::atan2(expected.y_m, expected.x_m);
      const double d2 =
          estimation::landmark_innovation(
              estimation::Vector3(pose.x_m, pose.y_m, pose.theta_rad), covariance,
              estimation::LandmarkSighting{rock.x_m, rock.y_m, x_m, y_m, sigma_m, 1.0})
              .mahalanobis_sq;
      in_gate[l] = d2 <= config.gate_chi2 && offset_m[l] <= config.match_m;
      // A cluster much smaller or larger than the rock is some other thing, or part of one.
      const bool fits = k.a_m >= config.min_size_radii * rock.radius_m &&
                        k.a_m <= config.max_size_radii * rock.radius_m + config.size_margin_m;
      if (fits && in_gate[l] && d2 < best_d2) {
        best = l;
        best_d2 = d2;
        best_x_m = x_m;
        best_y_m = y_m;
      }
    }
    if (best == m) {
      continue;
    }
    // Ambiguous when any other rock is in the gate too, or nearly as near.
    bool ambiguous = false;
    for (std::size_t l = 0; l < m; ++l) {
      ambiguous = ambiguous ||
                  (l != best && (in_gate[l] || offset_m[l] < offset_m[best] + config.ambiguity_m));
    }
    if (ambiguous) {
      continue;
    }
    found[count] =
        LandmarkAssociation{best, best_x_m, best_y_m, sigma_m, offset_m[best], bearing_rad[best]};
    keep[count] = true;
    ++count;
  }
  result.candidates = static_cast<std::uint32_t>(count);
  // 2. One rock claimed by two clusters: neither is trusted.
  for (std::size_t a = 0; a < count; ++a) {
    for (std::size_t b = a + 1U; b < count; ++b) {
      if (found[a].landmark == found[b].landmark) {
        keep[a] = false;
        keep[b] = false;
      }
    }
  }
  for (std::size_t a = 0; a < count; ++a) {
    result.duplicated += keep[a] ? 0U : 1U;
  }
  // 3. Pairwise agreement: the sightings that disagree with the most others go (all of them when
  // they tie: of two that disagree, neither can be trusted), until all that are left agree.
  for (std::size_t round = 0; round < count; ++round) {
    std::uint32_t disagreements[config::kMaxClustersPerMap] = {};
    std::uint32_t most = 0;
    for (std::size_t a = 0; a < count; ++a) {
      for (std::size_t b = a + 1U; b < count; ++b) {
        if (!keep[a] || !keep[b]) {
          continue;
        }
        const Landmark& la = landmarks[found[a].landmark];
        const Landmark& lb = landmarks[found[b].landmark];
        const double seen_m = std::hypot(found[a].seen_x_m - found[b].seen_x_m,
                                         found[a].seen_y_m - found[b].seen_y_m);
        const double designated_m = std::hypot(la.x_m - lb.x_m, la.y_m - lb.y_m);
        if (std::fabs(seen_m - designated_m) > config.pair_tolerance_m) {
          ++disagreements[a];
          ++disagreements[b];
        }
      }
    }
    for (std::size_t a = 0; a < count; ++a) {
      most = disagreements[a] > most ? disagreements[a] : most;
    }
    if (most == 0U) {
      break;
    }
    for (std::size_t a = 0; a < count; ++a) {
      if (disagreements[a] == most) {
        keep[a] = false;
        ++result.inconsistent;
      }
    }
  }
  std::size_t kept = 0;
  for (std::size_t a = 0; a < count; ++a) {
    kept += keep[a] ? 1U : 0U;
  }
  for (std::size_t a = 0; a < count; ++a) {
    if (!keep[a]) {
      continue;
    }
    // 4. A lone sighting only near where the filter expects it, and of a rock it expects in view.
    const double range_m = std::hypot(found[a].seen_x_m, found[a].seen_y_m);
    if (kept == 1U && found[a].offset_m > config.lone_match_m + config.lone_match_rad * range_m) {
      ++result.lone_far;
      continue;
    }
    if (kept == 1U && std::fabs(found[a].expected_bearing_rad) > config.lone_view_rad) {
      ++result.lone_unseen;
      continue;
    }
    out[result.sightings++] = found[a];
  }
  return result;
}

}  // namespace rovernav::navigation
