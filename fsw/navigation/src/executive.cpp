#include "fsw/navigation/executive.hpp"

#include <cmath>

#include "fsw/planning/range_map_adaptor.hpp"
#include "fsw/rangemap/self_check.hpp"
#include "platform/assert.hpp"
#include "platform/time.hpp"

namespace rovernav::navigation {
namespace {

using platform::Severity;

Eigen::Isometry3d planar_isometry(const geometry::Pose2& motion) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(motion.theta_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(motion.x_m, motion.y_m, 0.0);
  return t;
}

bool level_valid(std::uint8_t level_px) {
  return level_px == 16U || level_px == 8U || level_px == 4U || level_px == 2U || level_px == 1U;
}

}  // namespace

void NearPoints::select(const rangemap::RangeMap& map, double max_range_m) {
  map_ = &map;
  count_ = 0;
  const float max_sq = static_cast<float>(max_range_m * max_range_m);
  const std::size_t n = map.size() < config::kRangeMapCapacityPoints
                            ? map.size()
                            : std::size_t{config::kRangeMapCapacityPoints};
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f p = map.point(i);
    if (p.squaredNorm() <= max_sq) {
      index_[count_++] = static_cast<std::uint16_t>(i);
    }
  }
}

double vision_noise_scale(std::uint32_t reference_matches, std::uint32_t matches) {
  if (reference_matches == 0U || matches == 0U) {
    return 1.0;
  }
  const double ratio = static_cast<double>(reference_matches) / static_cast<double>(matches);
  const double scale = ratio * ratio;
  return scale < config::kVisionNoiseScaleMin
             ? config::kVisionNoiseScaleMin
             : (scale > config::kVisionNoiseScaleMax ? config::kVisionNoiseScaleMax : scale);
}

const char* vision_status_name(VisionStatus status) {
  switch (status) {
    case VisionStatus::kNone:
      return "none";
    case VisionStatus::kUsed:
      return "used";
    case VisionStatus::kRejected:
      return "rejected";
    case VisionStatus::kFailed:
      return "failed";
  }
  return "?";
}

const char* vision_failure_name(VisionFailure failure) {
  switch (failure) {
    case VisionFailure::kNone:
      return "none";
    case VisionFailure::kAcquire:
      return "acquire";
    case VisionFailure::kRangeMap:
      return "range_map";
    case VisionFailure::kThinMap:
      return "thin_map";
    case VisionFailure::kRegistration:
      return "registration";
    case VisionFailure::kImplausible:
      return "implausible";
    case VisionFailure::kCount:
      break;
  }
  return "?";
}

const char* mode_name(Mode mode) {
  switch (mode) {
    case Mode::kIdle:
      return "idle";
    case Mode::kReactive:
      return "reactive";
    case Mode::kGoToGoal:
      return "go_to_goal";
  }
  return "?";
}

ExecutiveConfig default_executive_config(hal::FrameGrabber* grabber, motion::StepExecutor* motion,
                                         const camera::Cahvor& left, const camera::Cahvor& right,
                                         Mode mode, const geometry::Pose2& start) {
  ExecutiveConfig c{};
  c.grabber = grabber;
  c.motion = motion;
  c.left_camera = left;
  c.right_camera = right;
  c.mode = mode;
  c.goal_x_m = start.x_m;
  c.goal_y_m = start.y_m;
  c.max_iterations = config::kDefaultNavigationIterations;
  c.level_px = config::kFinalStepPx;
  c.danger_distance_m = config::kRefineDistanceM;
  c.map_obstacles = false;
  c.min_map_points = config::kMinRegistrationPoints;
  c.registration_range_m = config::kRegistrationRangeM;
  c.max_registration_mu_m = config::kMaxRegistrationMuM;
  c.vision_noise_reference_matches = 0;
  c.filter = estimation::default_filter_config();
  c.filter.initial_pose = start;
  // Tangent planes (the registration default): on the bench's rock-only maps, pairing with the
  // points themselves measures 20 cm drives and turns in place shorter (`bench-registration
  // --seeds 6 --stops 40`, Level 4: drives 3.6 cm rms, 1.7 cm short, with points; 2.4 cm, 1.2 cm
  // short, with planes; turns 0.033 rad rms, 0.019 rad short, with points; 0.024 rad, 0.010 rad
  // short, with planes).
  c.icp = registration::default_config();
  c.planner = planning::default_planner_config();
  c.extractor = planning::default_extractor_config();
  c.reactive = reactive::default_reactive_config();
  c.landmarks = default_landmark_config();
  return c;
}

bool Executive::configure(const ExecutiveConfig& config) {
  configured_ = false;
  stage_ = Stage::kFinished;
  if (config.grabber == nullptr || config.motion == nullptr || config.max_iterations == 0U ||
      config.max_iterations > config::kMaxNavigationIterations || !level_valid(config.level_px) ||
      config.min_map_points < 3U || !(config.registration_range_m > 0.0) ||
      !(config.danger_distance_m > 0.0) || !(config.max_registration_mu_m > 0.0) ||
      !landmark_config_valid(config.landmarks)) {
    return false;
  }
  rangemap::GeneratorConfig generator =
      rangemap::default_generator_config(config.left_camera.width_px, config.left_camera.height_px);
  generator.final_step_px = config.level_px;
  generator.danger_distance_m = config.danger_distance_m;
  const rangemap::CameraRigConfig rig =
      rangemap::default_camera_rig_config(config.left_camera, config.right_camera);
  if (!rig_.configure(rig) || !generator_.configure(generator) || !icp_.configure(config.icp) ||
      !estimator_.configure(config.filter) || !planner_.configure(config.planner) ||
      !extractor_.configure(config.extractor) || !reactive_.configure(config.reactive)) {
    return false;
  }
  planner_.obstacles().clear();
  planner_.clear_goal();
  planner_.clear_workspace();
  if (config.mode == Mode::kGoToGoal && !planner_.set_goal(config.goal_x_m, config.goal_y_m)) {
    return false;
  }
  config_ = config;
  iteration_ = 0;
  records_ = 0;
  goal_reached_ = false;
  have_map_ = false;
  have_reference_ = false;
  latest_ = 0;
  reference_ = 0;
  reference_iteration_ = 0;
  record_ = IterationRecord{};
  stats_ = ExecutiveStats{};
  landmark_count_ = 0;
  line_count_ = 0;
  lost_track_ = LostWallTrack{};
  stage_ = (config.mode == Mode::kIdle) ? Stage::kFinished : Stage::kAcquire;
  configured_ = true;
  return true;
}

bool Executive::self_check(const camera::Cahvor& left, const camera::Cahvor& right) {
  configured_ = false;
  stage_ = Stage::kFinished;
  const planning::EmptyRangeMap none;
  const geometry::Pose2 origin{0.0, 0.0, 0.0};
  bool ok = camera::self_check(left, right);
  ok = ok && rangemap::self_check(&generator_, &maps_[0], left_image_, right_image_,
                                  hal::kFrameWidthPx, hal::kFrameHeightPx);
  ok = ok && icp_.configure(registration::default_config()) && registration::self_check(icp_);
  ok = ok && estimation::self_check(estimator_);
  ok = ok && planner_.configure(planning::default_planner_config()) &&
       extractor_.configure(planning::default_extractor_config()) &&
       reactive_.configure(reactive::default_reactive_config());
  if (ok) {
    planner_.obstacles().clear();
    (void)extractor_.extract(none, origin, &planner_.obstacles());
    ok = planner_.set_goal(1.0, 0.0) &&
         planner_.plan(origin).status == planning::PlanStatus::kSteer &&
         reactive_.decide(none).step == motion::StepKind::kForward;
    planner_.clear_goal();
  }
  maps_[0].reset(true);
  return ok;
}

bool Executive::add_obstacle(const planning::Obstacle& obstacle) {
  RN_ASSERT(configured_);
  return planner_.obstacles().add_commanded(obstacle, estimator_.state()) ==
         planning::MapStatus::kAdded;
}

bool Executive::add_landmark(const Landmark& landmark) {
  RN_ASSERT(configured_);
  if (landmark_count_ >= config::kMaxLandmarks || !std::isfinite(landmark.x_m) ||
      !std::isfinite(landmark.y_m) || !(landmark.radius_m > 0.0) ||
      !std::isfinite(landmark.radius_m)) {
    return false;
  }
  landmarks_[landmark_count_] = landmark;
  fixed_before_[landmark_count_] = false;
  ++landmark_count_;
  return true;
}

bool Executive::add_line_landmark(const LineLandmark& line) {
  RN_ASSERT(configured_);
  if (line_count_ >= config::kMaxLineLandmarks || !line_landmark_valid(line)) {
    return false;
  }
  lines_[line_count_] = line;
  line_fixed_before_[line_count_] = false;
  ++line_count_;
  return true;
}

bool Executive::set_workspace(const planning::Workspace& workspace) {
  RN_ASSERT(configured_);
  return planner_.set_workspace(workspace);
}

bool Executive::step() {
  if (!configured_) {
    return false;
  }
  switch (stage_) {
    case Stage::kAcquire:
      acquire();
      return true;
    case Stage::kRangeMap:
      make_range_map();
      return true;
    case Stage::kRegister:
      register_and_update();
      return true;
    case Stage::kPlan:
      plan_and_move();
      return stage_ != Stage::kFinished;
    case Stage::kMoving:
      if (config_.motion->busy()) {
        return false;
      }
      finish_step();
      return stage_ != Stage::kFinished;
    case Stage::kFinished:
      return false;
  }
  return false;
}

void Executive::acquire() {
  record_ = IterationRecord{};
  record_.iteration = iteration_;
  record_.vision_noise_scale = 1.0;
  record_.step = motion::StepKind::kNone;
  have_map_ = false;
  hal::FrameInfo info{};
  const hal::Status status =
      config_.grabber->acquire(left_image_, right_image_, hal::kFrameBytes, &info);
  if (status != hal::Status::kOk || info.width_px != config_.left_camera.width_px ||
      info.height_px != config_.left_camera.height_px) {
    fail_vision(VisionFailure::kAcquire);
    stage_ = Stage::kPlan;
    return;
  }
  stage_ = Stage::kRangeMap;
}

void Executive::make_range_map() {
  const std::uint64_t start_ns = platform::monotonic_ns();
  const imaging::GreyView left{left_image_, config_.left_camera.width_px,
                               config_.left_camera.height_px};
  const imaging::GreyView right{right_image_, config_.right_camera.width_px,
                                config_.right_camera.height_px};
  latest_ = have_reference_ ? static_cast<std::uint8_t>(1U - reference_) : std::uint8_t{0};
  rangemap::RangeMap& map = maps_[latest_];
  const rangemap::GenerateStatus status = generator_.generate(left, right, rig_, &rig_, &map);
  record_.stage_ns[0] = platform::monotonic_ns() - start_ns;
  record_.range_points = static_cast<std::uint32_t>(map.size());
  if (status != rangemap::GenerateStatus::kOk) {
    fail_vision(VisionFailure::kRangeMap);
    stage_ = Stage::kPlan;
    return;
  }
  near_[latest_].select(map, config_.registration_range_m);
  have_map_ = near_[latest_].size() >= config_.min_map_points;
  stage_ = Stage::kRegister;
}

void Executive::register_and_update() {
  stage_ = Stage::kPlan;
  if (!have_map_) {
    // Too thin to register; the reference stays, and the next map is measured against it.
    fail_vision(VisionFailure::kThinMap);
    return;
  }
  if (!have_reference_) {
    take_reference();
    record_.vision = VisionStatus::kNone;
    return;
  }
  const std::uint64_t start_ns = platform::monotonic_ns();
  // The initial guess is the filter's own prediction: the reference propagated by the wheels.
  const geometry::Pose2 predicted =
      geometry::relative_pose(estimator_.vision_reference(), estimator_.state());
  record_.wheel_motion = predicted;
  record_.reference_iteration = reference_iteration_;
  const registration::Result result =
      icp_.register_maps(near_[latest_], near_[reference_], planar_isometry(predicted));
  record_.stage_ns[1] = platform::monotonic_ns() - start_ns;
  record_.icp_iterations = result.iterations;
  record_.icp_matched_fraction = result.matched_fraction;
  record_.icp_mu_m = result.mu_m;
  record_.icp_matches = result.matches;
  // A registration is trusted when its pairs fit: a mean pair distance above the bound means ICP
  // settled in a wrong alignment (converged or not), one below it that the alignment holds even
  // if the motion still wandered at the iteration bound.
  if (result.status != registration::Status::kOk ||
      !(result.mu_m <= config_.max_registration_mu_m)) {
    fail_vision(VisionFailure::kRegistration);
    keep_or_renew_reference();
    return;
  }
  const geometry::Pose2 motion{result.dx_m, result.dy_m, result.dtheta_rad};
  record_.vision_motion = motion;
  record_.motion_measured = true;
  const double steps = static_cast<double>(iteration_ - reference_iteration_);
  if (std::hypot(motion.x_m, motion.y_m) > config::kMaxVisionStepM * steps ||
      std::fabs(motion.theta_rad) > config::kMaxVisionTurnRad * steps) {
    fail_vision(VisionFailure::kImplausible);
    keep_or_renew_reference();
    return;
  }
  record_.vision_noise_scale =
      vision_noise_scale(config_.vision_noise_reference_matches, result.matches);
  const std::uint64_t filter_start_ns = platform::monotonic_ns();
  const estimation::VisionOutcome outcome =
      estimator_.update_vision(motion, record_.vision_noise_scale);
  record_.stage_ns[2] = platform::monotonic_ns() - filter_start_ns;
  if (outcome.status == estimation::VisionStatus::kUsed) {
    record_.vision = VisionStatus::kUsed;
    ++stats_.vision_used;
    // The filter made the updated state its reference; this map is where it was taken.
    adopt_latest_map_as_reference();
    return;
  }
  record_.vision = VisionStatus::kRejected;
  ++stats_.vision_rejected;
  keep_or_renew_reference();
}

void Executive::keep_or_renew_reference() {
  // The next map is registered against the same reference, over a longer motion, so that the
  // motion of a failed step is still measured; a reference too old to overlap is replaced.
  if (iteration_ - reference_iteration_ >= config::kMaxReferenceAgeIterations) {
    take_reference();
  }
}

void Executive::adopt_latest_map_as_reference() {
  have_reference_ = true;
  reference_ = latest_;  // the next map goes into the other buffer
  reference_iteration_ = iteration_;
}

void Executive::take_reference() {
  estimator_.set_vision_reference();
  adopt_latest_map_as_reference();
}

void Executive::fail_vision(VisionFailure failure) {
  record_.vision = VisionStatus::kFailed;
  record_.failure = failure;
  ++stats_.vision_failed[static_cast<std::size_t>(failure)];
  events::raise(kEventVisionFailed, Severity::kWarning, static_cast<std::int32_t>(failure),
                static_cast<std::int32_t>(iteration_));
}

motion::StepKind Executive::choose_goal_step() {
  const geometry::Pose2 pose = estimator_.state();
  const planning::PlanResult plan = planner_.plan(pose);
  switch (plan.status) {
    case planning::PlanStatus::kGoalReached:
      goal_reached_ = true;
      events::raise(kEventGoalReached, Severity::kInfo, static_cast<std::int32_t>(iteration_),
                    static_cast<std::int32_t>(plan.goal_distance_m * 1000.0));
      return motion::StepKind::kNone;
    case planning::PlanStatus::kSteer:
      return motion::choose_step(pose.theta_rad, plan.heading_rad, plan.forward_clear,
                                 config_.planner.heading_tolerance_rad);
    case planning::PlanStatus::kNoSafeHeading:
      return motion::StepKind::kTurnLeft;  // every forward step is blocked: turn in place
    case planning::PlanStatus::kNoGoal:
      break;
  }
  return motion::StepKind::kNone;
}

bool Executive::refix_due(bool fixed_before, const geometry::Pose2& last_fix) const {
  if (!fixed_before) {
    return true;
  }
  // Sightings of one landmark from nearly one place err alike: fusing them again adds nothing.
  const geometry::Pose2 now = estimator_.state();
  const double moved_m = std::hypot(now.x_m - last_fix.x_m, now.y_m - last_fix.y_m);
  const double turned_rad = std::fabs(geometry::wrap_angle_rad(now.theta_rad - last_fix.theta_rad));
  return moved_m >= config_.landmarks.refix_distance_m ||
         turned_rad >= config_.landmarks.refix_turn_rad;
}

void Executive::fuse_landmarks() {
  const LandmarkConfig& lc = config_.landmarks;
  std::uint32_t fused = 0;
  if (landmark_count_ > 0U) {
    LandmarkAssociation sightings[config::kMaxClustersPerMap] = {};
    const AssociationResult association = associate_landmarks(
        extractor_.found_shapes(), extractor_.found(), landmarks_, landmark_count_,
        estimator_.state(), estimator_.covariance(), lc, sightings);
    stats_.landmark_inconsistent += association.inconsistent;
    stats_.landmark_lone_far += association.lone_far;
    stats_.landmark_lone_unseen += association.lone_unseen;
    for (std::size_t a = 0; association.sightings >= lc.min_sightings && a < association.sightings;
         ++a) {
      const std::size_t l = sightings[a].landmark;
      if (landmarks_[l].radius_m < lc.min_fix_radius_m ||
          !refix_due(fixed_before_[l], last_fix_pose_[l])) {
        continue;
      }
      const Landmark& rock = landmarks_[l];
      const estimation::VisionOutcome outcome = estimator_.update_landmark(
          estimation::LandmarkSighting{rock.x_m, rock.y_m, sightings[a].seen_x_m,
                                       sightings[a].seen_y_m, sightings[a].sigma_m, lc.gate_chi2});
      if (outcome.status == estimation::VisionStatus::kUsed) {
        ++fused;
        stats_.landmark_fixes += 1U;
        fixed_before_[l] = true;
        last_fix_pose_[l] = estimator_.state();
      } else if (outcome.status == estimation::VisionStatus::kRejected) {
        ++stats_.landmark_rejected;
      }
    }
  }
  fused += fuse_lines();
  if (fused > 0U) {
    record_.landmark_fixes = static_cast<std::uint8_t>(fused);
    // The next registration measures the motion from the fixed pose, on this map.
    take_reference();
  }
}

std::uint32_t Executive::fuse_lines() {
  if (line_count_ == 0U) {
    return 0U;
  }
  LineAssociation sightings[config::kMaxLineLandmarks] = {};
  const LineAssociationResult association =
      associate_lines(extractor_.found_shapes(), extractor_.found(), lines_, line_count_,
                      estimator_.state(), estimator_.covariance(), config_.landmarks, sightings);
  std::uint32_t fused = 0;
  if (association.sightings == 0U) {
    fused += relocalise_on_a_wall();
  } else {
    lost_track_ = LostWallTrack{};  // the filter sees a line where it expects it
  }
  for (std::size_t a = 0; a < association.sightings; ++a) {
    const std::size_t l = sightings[a].line;
    if (!refix_due(line_fixed_before_[l], last_line_fix_pose_[l])) {
      continue;
    }
    const estimation::VisionOutcome outcome = estimator_.update_line(sightings[a].sighting);
    if (outcome.status == estimation::VisionStatus::kUsed) {
      ++fused;
      ++stats_.line_fixes;
      line_fixed_before_[l] = true;
      last_line_fix_pose_[l] = estimator_.state();
    } else if (outcome.status == estimation::VisionStatus::kRejected) {
      ++stats_.line_rejected;
    }
  }
  return fused;
}

std::uint32_t Executive::relocalise_on_a_wall() {
  const LandmarkConfig& lc = config_.landmarks;
  const LostWall lost =
      find_lost_wall(extractor_.found_shapes(), extractor_.found(), lines_, line_count_,
                     estimator_.state(), estimator_.covariance(), lc);
  const LostWallTrack previous = lost_track_;
  lost_track_ = LostWallTrack{lost.found, iteration_, lost.line, lost.heading.heading_rad,
                              estimator_.state().theta_rad};
  if (!lost.found) {
    return 0U;
  }
  ++stats_.lost_wall_maps;
  events::raise(kEventLostWallSeen, platform::Severity::kDebug,
                static_cast<std::int32_t>(iteration_),
                static_cast<std::int32_t>(lost.offset_m * 1000.0));
  if (!lost_wall_confirmed(previous, lost_track_, lc)) {
    return 0U;
  }
  lost_track_.seen = false;  // the next map's must agree with a map after the fix
  // The filter's estimate stands; its confidence goes, so that the wall passes its gates.
  const double before_rad = estimator_.state().theta_rad;
  const bool inflated = estimator_.inflate(
      estimation::Vector3(lc.lost_sigma_m * lc.lost_sigma_m, lc.lost_sigma_m * lc.lost_sigma_m,
                          lc.lost_sigma_rad * lc.lost_sigma_rad));
  RN_ASSERT(inflated);  // the configuration was validated: finite and bounded
  const estimation::VisionOutcome outcomes[2] = {estimator_.update_heading(lost.heading),
                                                 estimator_.update_line(lost.point)};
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
      geometry::wrap_angle_rad(estimator_.state().theta_rad - before_rad) * 1000.0;
  events::raise(kEventRelocalised, platform::Severity::kWarning,
                static_cast<std::int32_t>(iteration_), static_cast<std::int32_t>(turned_mrad));
  ++stats_.relocalisations;
  record_.relocalised = true;
  stats_.line_fixes += fused;
  line_fixed_before_[lost.line] = true;
  last_line_fix_pose_[lost.line] = estimator_.state();
  return fused;
}

void Executive::plan_and_move() {
  const std::uint64_t start_ns = platform::monotonic_ns();
  const geometry::Pose2 pose = estimator_.state();
  const rangemap::RangeMap& map = maps_[latest_];
  motion::StepKind step = motion::StepKind::kNone;
  const bool landmarks = landmark_count_ > 0U || line_count_ > 0U;
  const bool map_obstacles = config_.mode == Mode::kGoToGoal && config_.map_obstacles;
  if (have_map_ && (map_obstacles || landmarks)) {
    (void)extractor_.extract(map, pose, map_obstacles ? &planner_.obstacles() : nullptr);
    if (landmarks) {
      fuse_landmarks();
    }
  }
  if (config_.mode == Mode::kGoToGoal) {
    step = choose_goal_step();
  } else if (config_.mode == Mode::kReactive) {
    if (have_map_) {
      step = reactive_.decide(map).step;
    } else {
      step = motion::StepKind::kTurnLeft;  // blind: turning in place is the safe move
    }
  }
  record_.stage_ns[3] = platform::monotonic_ns() - start_ns;

  const estimation::Matrix3& p = estimator_.covariance();
  record_.filtered = estimator_.state();  // after any landmark fix
  record_.p_xx_m2 = p(0, 0);
  record_.p_yy_m2 = p(1, 1);
  record_.p_tt_rad2 = p(2, 2);
  record_.dead_reckoned = estimator_.dead_reckoning();
  record_.step = step;
  ++records_;
  ++stats_.iterations;
  events::raise(kEventIteration, Severity::kDebug, static_cast<std::int32_t>(iteration_),
                static_cast<std::int32_t>(record_.vision));

  if (step == motion::StepKind::kNone || iteration_ + 1U >= config_.max_iterations) {
    end_mission();
    return;
  }
  if (!config_.motion->start(step)) {
    events::raise(kEventStepNotStarted, Severity::kError, static_cast<std::int32_t>(step),
                  static_cast<std::int32_t>(iteration_));
    end_mission();
    return;
  }
  switch (step) {
    case motion::StepKind::kTurnLeft:
      ++stats_.turns_left;
      break;
    case motion::StepKind::kTurnRight:
      ++stats_.turns_right;
      break;
    case motion::StepKind::kForward:
      ++stats_.forwards;
      break;
    case motion::StepKind::kNone:
      break;
  }
  stage_ = Stage::kMoving;
}

void Executive::finish_step() {
  const motion::StepRecord step = config_.motion->last_step();
  if (step.outcome == motion::StepOutcome::kStalled) {
    ++stats_.steps_stalled;
  }
  // The wheels' own rotation drives the filter, whatever the step's outcome (eqs. (8)-(13)).
  estimator_.propagate(step.left_wheel_rad, step.right_wheel_rad);
  ++iteration_;
  stage_ = Stage::kAcquire;
}

void Executive::end_mission() {
  stage_ = Stage::kFinished;
  events::raise(kEventMissionEnded, Severity::kInfo, static_cast<std::int32_t>(records_),
                goal_reached_ ? 1 : 0);
}

}  // namespace rovernav::navigation
