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

LandmarkConfig default_landmark_config() {
  return LandmarkConfig{config::kLandmarkSigmaM,         config::kLandmarkGateChi2,
                        config::kLandmarkMatchM,         config::kLandmarkAmbiguityM,
                        config::kLandmarkPairToleranceM, config::kLandmarkCentroidShift,
                        config::kLandmarkMaxRangeM,      config::kLandmarkRefixDistanceM,
                        config::kLandmarkRefixTurnRad,   1U};
}

bool landmark_config_valid(const LandmarkConfig& c) {
  return positive(c.sigma_m) && positive(c.gate_chi2) && positive(c.match_m) &&
         non_negative(c.ambiguity_m) && positive(c.pair_tolerance_m) &&
         non_negative(c.centroid_shift) && positive(c.max_range_m) &&
         non_negative(c.refix_distance_m) && non_negative(c.refix_turn_rad) &&
         c.min_sightings >= 1U && c.min_sightings <= config::kMaxClustersPerMap;
}

AssociationResult associate_landmarks(const planning::ClusterShape* clusters,
                                      std::size_t cluster_count, const Landmark* landmarks,
                                      std::size_t landmark_count, const geometry::Pose2& pose,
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
    if (!(range_m > 0.0) || range_m > config.max_range_m) {
      continue;
    }
    std::size_t best = m;
    double best_m = HUGE_VAL;
    double second_m = HUGE_VAL;
    double best_x_m = 0.0;
    double best_y_m = 0.0;
    for (std::size_t l = 0; l < m; ++l) {
      const Landmark& rock = landmarks[l];
      const double grow = 1.0 + config.centroid_shift * rock.radius_m / range_m;
      const geometry::Pose2 expected =
          geometry::relative_pose(pose, geometry::Pose2{rock.x_m, rock.y_m, 0.0});
      const double d_m = std::hypot(grow * k.x_m - expected.x_m, grow * k.y_m - expected.y_m);
      // A cluster much smaller or larger than the rock is some other thing, or part of one.
      const bool fits = k.a_m >= 0.5 * rock.radius_m && k.a_m <= 2.0 * rock.radius_m + 0.1;
      if (fits && d_m < best_m) {
        second_m = best_m < second_m ? best_m : second_m;
        best = l;
        best_m = d_m;
        best_x_m = grow * k.x_m;
        best_y_m = grow * k.y_m;
      } else if (d_m < second_m) {
        second_m = d_m;
      }
    }
    if (best == m || best_m > config.match_m || second_m < best_m + config.ambiguity_m) {
      continue;
    }
    found[count] = LandmarkAssociation{best, best_x_m, best_y_m};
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
  for (std::size_t a = 0; a < count; ++a) {
    if (keep[a]) {
      out[result.sightings++] = found[a];
    }
  }
  return result;
}

}  // namespace rovernav::navigation
