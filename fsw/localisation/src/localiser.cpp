#include "fsw/localisation/localiser.hpp"

#include <cmath>

#include "platform/assert.hpp"

namespace rovernav::localisation {

bool Localiser::configure(const LandmarkConfig& config, estimation::Estimator* estimator) {
  if (estimator == nullptr || !landmark_config_valid(config)) {
    return false;
  }
  config_ = config;
  estimator_ = estimator;
  stats_ = LocaliserStats{};
  landmark_count_ = 0;
  line_count_ = 0;
  lost_track_ = LostWallTrack{};
  return true;
}

void Localiser::clear_landmarks() {
  landmark_count_ = 0;
  line_count_ = 0;
  lost_track_ = LostWallTrack{};
}

bool Localiser::set_min_sightings(std::uint32_t min_sightings) {
  LandmarkConfig changed = config_;
  changed.min_sightings = min_sightings;
  if (estimator_ == nullptr || !landmark_config_valid(changed)) {
    return false;
  }
  config_ = changed;
  return true;
}

bool Localiser::add_landmark(const Landmark& landmark) {
  // A command may arrive before any mission configured the localiser: refused, not fatal.
  if (estimator_ == nullptr || landmark_count_ >= config::kMaxLandmarks ||
      !std::isfinite(landmark.x_m) || !std::isfinite(landmark.y_m) || !(landmark.radius_m > 0.0) ||
      !std::isfinite(landmark.radius_m)) {
    return false;
  }
  landmarks_[landmark_count_] = landmark;
  fixed_before_[landmark_count_] = false;
  ++landmark_count_;
  return true;
}

bool Localiser::add_line_landmark(const LineLandmark& line) {
  if (estimator_ == nullptr || line_count_ >= config::kMaxLineLandmarks ||
      !line_landmark_valid(line)) {
    return false;
  }
  lines_[line_count_] = line;
  line_fixed_before_[line_count_] = false;
  ++line_count_;
  return true;
}

Fix Localiser::fuse(const planning::ClusterShape* clusters, std::size_t cluster_count,
                    std::uint32_t iteration) {
  RN_ASSERT(estimator_ != nullptr);
  Fix fix{0U, false};
  fix.fused = fuse_rocks(clusters, cluster_count);
  fix.fused += fuse_lines(clusters, cluster_count, iteration, &fix.relocalised);
  return fix;
}

bool Localiser::refix_due(bool fixed_before, const geometry::Pose2& last_fix) const {
  if (!fixed_before) {
    return true;
  }
  // Sightings of one landmark from nearly one place err alike: fusing them again adds nothing.
  const geometry::Pose2 now = estimator_->state();
  const double moved_m = std::hypot(now.x_m - last_fix.x_m, now.y_m - last_fix.y_m);
  const double turned_rad = std::fabs(geometry::wrap_angle_rad(now.theta_rad - last_fix.theta_rad));
  return moved_m >= config_.refix_distance_m || turned_rad >= config_.refix_turn_rad;
}

std::uint32_t Localiser::fuse_rocks(const planning::ClusterShape* clusters, std::size_t count) {
  if (landmark_count_ == 0U) {
    return 0U;
  }
  LandmarkAssociation sightings[config::kMaxClustersPerMap] = {};
  const AssociationResult association =
      associate_landmarks(clusters, count, landmarks_, landmark_count_, estimator_->state(),
                          estimator_->covariance(), config_, sightings);
  stats_.landmark_inconsistent += association.inconsistent;
  stats_.landmark_lone_far += association.lone_far;
  stats_.landmark_lone_unseen += association.lone_unseen;
  std::uint32_t fused = 0;
  for (std::size_t a = 0;
       association.sightings >= config_.min_sightings && a < association.sightings; ++a) {
    const std::size_t l = sightings[a].landmark;
    if (landmarks_[l].radius_m < config_.min_fix_radius_m ||
        !refix_due(fixed_before_[l], last_fix_pose_[l])) {
      continue;
    }
    const Landmark& rock = landmarks_[l];
    const estimation::VisionOutcome outcome =
        estimator_->update_landmark(estimation::LandmarkSighting{
            rock.x_m, rock.y_m, sightings[a].seen_x_m, sightings[a].seen_y_m, sightings[a].sigma_m,
            config_.gate_chi2});
    if (outcome.status == estimation::VisionStatus::kUsed) {
      ++fused;
      ++stats_.landmark_fixes;
      fixed_before_[l] = true;
      last_fix_pose_[l] = estimator_->state();
    } else if (outcome.status == estimation::VisionStatus::kRejected) {
      ++stats_.landmark_rejected;
    }
  }
  return fused;
}

std::uint32_t Localiser::fuse_lines(const planning::ClusterShape* clusters, std::size_t count,
                                    std::uint32_t iteration, bool* relocalised) {
  if (line_count_ == 0U) {
    return 0U;
  }
  LineAssociation sightings[config::kMaxLineLandmarks] = {};
  const LineAssociationResult association =
      associate_lines(clusters, count, lines_, line_count_, estimator_->state(),
                      estimator_->covariance(), config_, sightings);
  std::uint32_t fused = 0;
  if (association.sightings == 0U) {
    fused += relocalise_on_a_wall(clusters, count, iteration);
    *relocalised = fused > 0U;
  } else {
    lost_track_ = LostWallTrack{};  // the filter sees a line where it expects it
  }
  for (std::size_t a = 0; a < association.sightings; ++a) {
    const std::size_t l = sightings[a].line;
    if (!refix_due(line_fixed_before_[l], last_line_fix_pose_[l])) {
      continue;
    }
    const estimation::VisionOutcome outcome = estimator_->update_line(sightings[a].sighting);
    if (outcome.status == estimation::VisionStatus::kUsed) {
      ++fused;
      ++stats_.line_fixes;
      line_fixed_before_[l] = true;
      last_line_fix_pose_[l] = estimator_->state();
    } else if (outcome.status == estimation::VisionStatus::kRejected) {
      ++stats_.line_rejected;
    }
  }
  return fused;
}

std::uint32_t Localiser::relocalise_on_a_wall(const planning::ClusterShape* clusters,
                                              std::size_t count, std::uint32_t iteration) {
  const LostWall lost = find_lost_wall(clusters, count, lines_, line_count_, estimator_->state(),
                                       estimator_->covariance(), config_);
  const LostWallTrack previous = lost_track_;
  lost_track_ = LostWallTrack{lost.found, iteration, lost.line, lost.heading.heading_rad,
                              estimator_->state().theta_rad};
  if (!lost.found) {
    return 0U;
  }
  ++stats_.lost_wall_maps;
  events::raise(kEventLostWallSeen, platform::Severity::kDebug,
                static_cast<std::int32_t>(iteration),
                static_cast<std::int32_t>(lost.offset_m * 1000.0));
  if (!lost_wall_confirmed(previous, lost_track_, config_)) {
    return 0U;
  }
  lost_track_.seen = false;  // the next map's must agree with a map after the fix
  // The filter's estimate stands; its confidence goes, so that the wall passes its gates.
  const double before_rad = estimator_->state().theta_rad;
  const double sigma_m2 = config_.lost_sigma_m * config_.lost_sigma_m;
  const bool inflated = estimator_->inflate(
      estimation::Vector3(sigma_m2, sigma_m2, config_.lost_sigma_rad * config_.lost_sigma_rad));
  RN_ASSERT(inflated);  // the configuration was validated: finite and bounded
  const estimation::VisionOutcome outcomes[2] = {estimator_->update_heading(lost.heading),
                                                 estimator_->update_line(lost.point)};
  std::uint32_t fused = 0;
  for (const estimation::VisionOutcome& o : outcomes) {
    if (o.status == estimation::VisionStatus::kUsed) {
      ++fused;
    } else if (o.status == estimation::VisionStatus::kRejected) {
      ++stats_.line_rejected;
    }
  }
  if (fused == 0U) {
    return 0U;  // both refused (raised by the filter): the inflated covariance says it is lost
  }
  const double turned_mrad =
      geometry::wrap_angle_rad(estimator_->state().theta_rad - before_rad) * 1000.0;
  events::raise(kEventRelocalised, platform::Severity::kWarning,
                static_cast<std::int32_t>(iteration), static_cast<std::int32_t>(turned_mrad));
  ++stats_.relocalisations;
  stats_.line_fixes += fused;
  line_fixed_before_[lost.line] = true;
  last_line_fix_pose_[lost.line] = estimator_->state();
  return fused;
}

}  // namespace rovernav::localisation
