#include "fsw/localisation/landmarks.hpp"

#include <cmath>

#include "platform/assert.hpp"

namespace rovernav::localisation {
namespace {

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}

bool non_negative(double v) {
  return std::isfinite(v) && v >= 0.0;
}

// A cluster near enough, and not so far off the heading that the view's edge may cut it.
bool in_view(const planning::ClusterShape& k, const LandmarkConfig& config) {
  const double range_m = std::hypot(k.x_m, k.y_m);
  return range_m > 0.0 && range_m <= config.max_range_m &&
         std::fabs(std::atan2(k.y_m, k.x_m)) <= config.max_bearing_rad;
}

// A line's length and unit direction, from (x0, y0) to (x1, y1).
struct LineAxis {
  double length_m;
  double ux;
  double uy;
};

LineAxis line_axis(const LineLandmark& l) {
  const double length_m = std::hypot(l.x1_m - l.x0_m, l.y1_m - l.y0_m);
  return LineAxis{length_m, (l.x1_m - l.x0_m) / length_m, (l.y1_m - l.y0_m) / length_m};
}

// The line's unit normal on the rover's side of it, pointing from `pose` to the line.
void normal_toward_line(const LineLandmark& l, const LineAxis& axis, const geometry::Pose2& pose,
                        double* nx, double* ny) {
  *nx = -axis.uy;
  *ny = axis.ux;
  if (*nx * (l.x0_m - pose.x_m) + *ny * (l.y0_m - pose.y_m) < 0.0) {
    *nx = -*nx;
    *ny = -*ny;
  }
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
                        config::kLandmarkLoneViewRad,
                        config::kLineMinSemiAxisM,
                        config::kLineMinAspect,
                        config::kLineEndMarginM,
                        config::kLineMaxSkewRad,
                        config::kLineGateChi2,
                        config::kLostWallMinSemiAxisM,
                        config::kLostWallMinAspect,
                        config::kLostWallMaxSemiMinorM,
                        config::kLostWallMaxSkewRad,
                        config::kLostWallMaxOffsetM,
                        config::kLostWallAmbiguityM,
                        config::kLostSigmaM,
                        config::kLostSigmaRad,
                        config::kWallHeadingSigmaRad,
                        config::kLostWallAgreementRad};
}

bool line_landmark_valid(const LineLandmark& l) {
  return std::isfinite(l.x0_m) && std::isfinite(l.y0_m) && std::isfinite(l.x1_m) &&
         std::isfinite(l.y1_m) && non_negative(l.radius_m) &&
         std::hypot(l.x1_m - l.x0_m, l.y1_m - l.y0_m) > 0.0;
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
         c.lone_view_rad <= geometry::kPi && positive(c.line_min_semi_axis_m) &&
         std::isfinite(c.line_min_aspect) && c.line_min_aspect >= 1.0 &&
         non_negative(c.line_end_margin_m) && positive(c.line_max_skew_rad) &&
         positive(c.line_gate_chi2) && positive(c.lost_min_semi_axis_m) &&
         std::isfinite(c.lost_min_aspect) && c.lost_min_aspect >= 1.0 &&
         positive(c.lost_max_semi_minor_m) && positive(c.lost_max_skew_rad) &&
         c.lost_max_skew_rad < 0.25 * geometry::kPi && positive(c.lost_max_offset_m) &&
         non_negative(c.lost_ambiguity_m) && positive(c.lost_sigma_m) &&
         c.lost_sigma_m <= config::kLostSigmaMaxM && positive(c.lost_sigma_rad) &&
         c.lost_sigma_rad <= geometry::kPi && positive(c.wall_heading_sigma_rad) &&
         positive(c.lost_agreement_rad);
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
    if (!in_view(k, config)) {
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

LineAssociationResult associate_lines(const planning::ClusterShape* clusters,
                                      std::size_t cluster_count, const LineLandmark* lines,
                                      std::size_t line_count, const geometry::Pose2& pose,
                                      const estimation::Matrix3& covariance,
                                      const LandmarkConfig& config, LineAssociation* out) {
  RN_ASSERT(out != nullptr);
  LineAssociationResult result{};
  const std::size_t n =
      cluster_count < config::kMaxClustersPerMap ? cluster_count : config::kMaxClustersPerMap;
  const std::size_t m =
      line_count < config::kMaxLineLandmarks ? line_count : std::size_t{config::kMaxLineLandmarks};
  const estimation::Vector3 state(pose.x_m, pose.y_m, pose.theta_rad);
  const double c_th = std::cos(pose.theta_rad);
  const double s_th = std::sin(pose.theta_rad);
  LineAssociation best_of_line[config::kMaxLineLandmarks] = {};
  double best_length_m[config::kMaxLineLandmarks] = {};
  for (std::size_t i = 0; i < n; ++i) {
    const planning::ClusterShape& k = clusters[i];
    const double range_m = std::hypot(k.x_m, k.y_m);
    if (!in_view(k, config) || k.a_m < config.line_min_semi_axis_m ||
        k.a_m < config.line_min_aspect * k.b_m) {
      continue;
    }
    // The centroid in the world, as the filter places it.
    const double wx_m = pose.x_m + c_th * k.x_m - s_th * k.y_m;
    const double wy_m = pose.y_m + s_th * k.x_m + c_th * k.y_m;
    std::size_t matched = m;
    std::uint32_t in_gate = 0;
    LineAssociation found{};
    double best_d2 = HUGE_VAL;
    for (std::size_t l = 0; l < m; ++l) {
      const LineLandmark& row = lines[l];
      const LineAxis axis = line_axis(row);
      const double length_m = axis.length_m;
      const double ux = axis.ux;
      const double uy = axis.uy;
      // A cluster longer than the row is something else (a wall, a ridge), and so is one across it.
      const double skew_rad = std::fabs(std::sin(k.tilt_rad + pose.theta_rad - std::atan2(uy, ux)));
      if (k.a_m > 0.5 * length_m + row.radius_m + config.size_margin_m ||
          skew_rad > std::sin(config.line_max_skew_rad)) {
        continue;
      }
      const double along_m = (wx_m - row.x0_m) * ux + (wy_m - row.y0_m) * uy;
      if (along_m < -config.line_end_margin_m || along_m > length_m + config.line_end_margin_m) {
        continue;
      }
      // The normal on the filter's side, pointing from the rover to the row; the near face is
      // centroid_shift radii nearer than the row's centre line.
      double nx = 0.0;
      double ny = 0.0;
      normal_toward_line(row, axis, pose, &nx, &ny);
      const double shift_m = config.centroid_shift * row.radius_m;
      const estimation::LineSighting sighting{std::atan2(ny, nx),
                                              nx * row.x0_m + ny * row.y0_m,
                                              k.x_m + shift_m * (c_th * nx + s_th * ny),
                                              k.y_m + shift_m * (-s_th * nx + c_th * ny),
                                              sighting_sigma_m(config, range_m),
                                              config.line_gate_chi2};
      const estimation::LineInnovation in =
          estimation::line_innovation(state, covariance, sighting);
      const double offset_m = std::fabs(in.innovation_m);
      if (!(in.mahalanobis_sq <= config.line_gate_chi2) || offset_m > config.match_m ||
          offset_m > config.lone_match_m + config.lone_match_rad * range_m) {
        continue;
      }
      ++in_gate;
      if (in.mahalanobis_sq < best_d2) {
        best_d2 = in.mahalanobis_sq;
        matched = l;
        found = LineAssociation{l, sighting, offset_m};
      }
    }
    if (matched == m) {
      continue;
    }
    ++result.candidates;
    if (in_gate > 1U) {
      ++result.ambiguous;
      continue;
    }
    if (k.a_m > best_length_m[matched]) {
      best_length_m[matched] = k.a_m;
      best_of_line[matched] = found;
    }
  }
  for (std::size_t l = 0; l < m; ++l) {
    if (best_length_m[l] > 0.0) {
      out[result.sightings++] = best_of_line[l];
    }
  }
  return result;
}

LostWall find_lost_wall(const planning::ClusterShape* clusters, std::size_t cluster_count,
                        const LineLandmark* lines, std::size_t line_count,
                        const geometry::Pose2& pose, const estimation::Matrix3& covariance,
                        const LandmarkConfig& config) {
  LostWall result{};
  const std::size_t n =
      cluster_count < config::kMaxClustersPerMap ? cluster_count : config::kMaxClustersPerMap;
  const std::size_t m =
      line_count < config::kMaxLineLandmarks ? line_count : std::size_t{config::kMaxLineLandmarks};
  const estimation::Vector3 state(pose.x_m, pose.y_m, pose.theta_rad);
  const double c_th = std::cos(pose.theta_rad);
  const double s_th = std::sin(pose.theta_rad);
  double longest_m = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const planning::ClusterShape& k = clusters[i];
    const double range_m = std::hypot(k.x_m, k.y_m);
    if (!in_view(k, config) || k.a_m < config.lost_min_semi_axis_m ||
        k.a_m < config.lost_min_aspect * k.b_m || k.b_m > config.lost_max_semi_minor_m) {
      continue;
    }
    // The centroid in the world as the filter places it, and the lines nearest and next to it
    // among those the cluster runs along and beside (a row counts as a rival, never as the wall).
    const double wx_m = pose.x_m + c_th * k.x_m - s_th * k.y_m;
    const double wy_m = pose.y_m + s_th * k.x_m + c_th * k.y_m;
    double nearest_m = HUGE_VAL;
    double next_m = HUGE_VAL;
    std::size_t wall = m;
    for (std::size_t l = 0; l < m; ++l) {
      const LineLandmark& w = lines[l];
      const LineAxis a = line_axis(w);
      const double skew = std::fabs(std::sin(k.tilt_rad + pose.theta_rad - std::atan2(a.uy, a.ux)));
      const double along_m = a.ux * (wx_m - w.x0_m) + a.uy * (wy_m - w.y0_m);
      if (skew > std::sin(config.lost_max_skew_rad) || along_m < -config.line_end_margin_m ||
          along_m > a.length_m + config.line_end_margin_m) {
        continue;
      }
      const double d_m = std::fabs(-a.uy * (wx_m - w.x0_m) + a.ux * (wy_m - w.y0_m)) - w.radius_m;
      if (d_m < nearest_m) {
        next_m = nearest_m;
        nearest_m = d_m;
        wall = l;
      } else if (d_m < next_m) {
        next_m = d_m;
      }
    }
    if (wall == m || lines[wall].radius_m != 0.0 || nearest_m > config.lost_max_offset_m ||
        next_m < nearest_m + config.lost_ambiguity_m) {
      continue;  // no wall, a row nearest, or two lines it could be
    }
    const LineLandmark& w = lines[wall];
    const LineAxis axis = line_axis(w);
    // The normal on the filter's side, pointing from the rover to the wall (a wall's face is
    // what the range map sees: no shift).
    double nx = 0.0;
    double ny = 0.0;
    normal_toward_line(w, axis, pose, &nx, &ny);
    const estimation::LineSighting point{std::atan2(ny, nx),
                                         nx * w.x0_m + ny * w.y0_m,
                                         k.x_m,
                                         k.y_m,
                                         sighting_sigma_m(config, range_m),
                                         config.line_gate_chi2};
    const estimation::LineInnovation in = estimation::line_innovation(state, covariance, point);
    const double offset_m = std::fabs(in.innovation_m);
    if (in.mahalanobis_sq <= config.line_gate_chi2 &&
        offset_m <= config.lone_match_m + config.lone_match_rad * range_m) {
      return LostWall{};  // the filter sees a wall where it expects it: it is not lost
    }
    if (k.a_m > longest_m) {
      longest_m = k.a_m;
      // The rover's heading the wall implies: the wall's direction less the cluster's, modulo pi
      // nearest the filter's heading.
      const double heading_rad =
          pose.theta_rad +
          std::remainder(std::atan2(axis.uy, axis.ux) - k.tilt_rad - pose.theta_rad, geometry::kPi);
      result = LostWall{true, wall, point,
                        estimation::HeadingSighting{heading_rad, config.wall_heading_sigma_rad,
                                                    config.line_gate_chi2},
                        offset_m};
    }
  }
  return result;
}

bool lost_wall_confirmed(const LostWallTrack& previous, const LostWallTrack& current,
                         const LandmarkConfig& config) {
  if (!previous.seen || !current.seen || current.iteration != previous.iteration + 1U ||
      current.line != previous.line) {
    return false;
  }
  const double implied_turn_rad = current.implied_heading_rad - previous.implied_heading_rad;
  const double filter_turn_rad = current.filter_heading_rad - previous.filter_heading_rad;
  const double disagreement_rad = geometry::wrap_angle_rad(implied_turn_rad - filter_turn_rad);
  return std::fabs(disagreement_rad) <= config.lost_agreement_rad;
}

}  // namespace rovernav::localisation
