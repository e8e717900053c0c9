#include "fsw/navigation/sequencer.hpp"

#include <cmath>

#include "fsw/config/health_config.hpp"
#include "fsw/config/navigation_config.hpp"
#include "fsw/imaging/exposure.hpp"

namespace rovernav::navigation {
namespace {
using health::Fault;
using health::Response;
using platform::Severity;
}  // namespace

const char* phase_name(Phase phase) {
  switch (phase) {
    case Phase::kAcquire:
      return "acquire";
    case Phase::kRangeMap:
      return "range_map";
    case Phase::kRegister:
      return "register";
    case Phase::kPlan:
      return "plan";
    case Phase::kMoving:
      return "moving";
    case Phase::kIdle:
      return "idle";
  }
  return "?";
}

bool Sequencer::connect(const SequencerPorts& ports) {
  connected_ = ports.grabber != nullptr && ports.frame != nullptr && ports.maps[0] != nullptr &&
               ports.maps[1] != nullptr && ports.maps[0] != ports.maps[1] &&
               ports.range_map != nullptr && ports.registration != nullptr &&
               ports.estimator != nullptr && ports.localiser != nullptr &&
               ports.guidance != nullptr && ports.motion != nullptr && ports.health != nullptr;
  ports_ = connected_ ? ports : SequencerPorts{};
  configured_ = false;  // a new connection needs a mission configured on it
  state_ = State::kIdle;
  return connected_;
}

bool Sequencer::configure(const MissionConfig& mission) {
  configured_ = false;
  state_ = State::kIdle;
  // The parts with a validator are checked before any component is touched.
  if (!connected_ || mission.max_iterations == 0U ||
      mission.max_iterations > config::kMaxNavigationIterations ||
      estimation::check_config(mission.filter) != estimation::ConfigStatus::kOk ||
      !localisation::landmark_config_valid(mission.landmarks) ||
      !ports_.range_map->configure(mission.range_map) ||
      !ports_.registration->configure(mission.registration) ||
      !ports_.estimator->configure(mission.filter) ||
      !ports_.guidance->configure(mission.guidance) ||
      !ports_.localiser->configure(mission.landmarks, ports_.estimator)) {
    return false;
  }
  mission_ = mission;
  begin_mission();
  state_ = (mission.guidance.mode == Mode::kIdle) ? State::kIdle : State::kAcquire;
  configured_ = true;
  return true;
}

bool Sequencer::start(Mode mode, std::uint32_t max_iterations) {
  if (!configured_ || state_ != State::kIdle || safe_mode() || mode == Mode::kIdle ||
      max_iterations == 0U || max_iterations > config::kMaxNavigationIterations ||
      !ports_.guidance->set_mode(mode)) {
    return false;
  }
  mission_.max_iterations = max_iterations;
  mission_.guidance.mode = mode;
  begin_mission();
  state_ = State::kAcquire;
  return true;
}

void Sequencer::request_stop() {
  if (state_ != State::kIdle) {
    stop_requested_ = true;
  }
}

bool Sequencer::clear_safe_mode() {
  return connected_ && state_ == State::kIdle && ports_.health->leave_safe_mode(iteration_);
}

void Sequencer::begin_mission() {
  iteration_ = 0;
  records_ = 0;
  goal_reached_ = false;
  have_map_ = false;
  have_reference_ = false;
  latest_ = 0;
  reference_ = 0;
  reference_iteration_ = 0;
  record_ = IterationRecord{};
  stats_ = NavigationStats{};
  stop_requested_ = false;
  non_finite_seen_ = ports_.estimator->counters().non_finite;
}

bool Sequencer::step() {
  if (!configured_) {
    return false;
  }
  if (state_ != State::kIdle && ports_.health->safe_mode()) {
    stop_requested_ = true;  // fault protection has stopped the motors; the mission ends here
  }
  if (stop_requested_ && state_ != State::kMoving && state_ != State::kIdle) {
    end_mission();
    return false;
  }
  switch (state_) {
    case State::kAcquire:
      acquire();
      return true;
    case State::kRangeMap:
      make_range_map();
      return true;
    case State::kRegister:
      register_and_update();
      return true;
    case State::kPlan:
      plan_and_move();
      return state_ != State::kIdle;
    case State::kMoving:
      if (ports_.motion->busy()) {
        return false;
      }
      finish_step();
      if (stop_requested_) {
        end_mission();
        return false;
      }
      return true;
    case State::kIdle:
      return false;
  }
  return false;
}

void Sequencer::acquire() {
  record_ = IterationRecord{};
  record_.iteration = iteration_;
  record_.vision_noise_scale = 1.0;
  record_.step = motion::StepKind::kNone;
  have_map_ = false;
  for (std::uint32_t attempt = 0; attempt < config::kCameraAttemptsPerIteration; ++attempt) {
    const Fault fault = acquire_once();
    if (fault == Fault::kNone) {
      ports_.health->clear(Fault::kCameraTimeout);
      ports_.health->clear(Fault::kBadFrame);
      state_ = State::kRangeMap;
      return;
    }
    if (ports_.health->report(fault, iteration_) == Response::kSafeMode) {
      break;
    }
  }
  fail_vision(VisionFailure::kAcquire);
  state_ = State::kPlan;
}

health::Fault Sequencer::acquire_once() {
  hal::FrameInfo info{};
  RN_ASSERT(ports_.frame_region == nullptr || ports_.frame_region->holder() == nullptr);
  const hal::Status status =
      ports_.grabber->acquire(ports_.frame->left, ports_.frame->right, hal::kFrameBytes, &info);
  const camera::Cahvor& camera = mission_.range_map.left_camera;
  if (status != hal::Status::kOk || info.width_px != camera.width_px ||
      info.height_px != camera.height_px) {
    return Fault::kCameraTimeout;
  }
  const imaging::GreyView left{ports_.frame->left, camera.width_px, camera.height_px};
  const imaging::GreyView right{ports_.frame->right, camera.width_px, camera.height_px};
  if (imaging::check_exposure(left) != imaging::Exposure::kGood ||
      imaging::check_exposure(right) != imaging::Exposure::kGood) {
    return Fault::kBadFrame;
  }
  return Fault::kNone;
}

void Sequencer::report_if_beyond_wheels(const geometry::Pose2& measured,
                                        const geometry::Pose2& predicted) {
  const double steps = static_cast<double>(iteration_ - reference_iteration_);
  const double residual_m = std::hypot(measured.x_m - predicted.x_m, measured.y_m - predicted.y_m);
  const double residual_rad =
      std::fabs(geometry::wrap_angle_rad(measured.theta_rad - predicted.theta_rad));
  if (residual_m > steps * config::kSlidePerStepM ||
      residual_rad > steps * config::kSlidePerStepRad) {
    (void)ports_.health->report(Fault::kMotionBeyondWheels, iteration_);
  }
}

bool Sequencer::filter_finite() {
  const std::uint32_t count = ports_.estimator->counters().non_finite;
  if (count == non_finite_seen_ && ports_.estimator->finite()) {
    return true;
  }
  non_finite_seen_ = count;
  (void)ports_.health->report(Fault::kNonFinite, iteration_);
  return false;
}

planning::PoseUncertainty Sequencer::uncertainty() const {
  const estimation::Matrix3& p = ports_.estimator->covariance();
  return planning::PoseUncertainty{p(0, 0), p(0, 1), p(1, 1), p(2, 2)};
}

bool Sequencer::pose_lost() {
  // The position covariance's larger eigenvalue: the 1-sigma ellipse's semi-major axis squared.
  const planning::PoseUncertainty u = uncertainty();
  const double major_m2 = planning::major_variance_m2(u.xx_m2, u.xy_m2, u.yy_m2);
  const double bound_m = config::kPoseLost3SigmaM / 3.0;
  if (major_m2 <= bound_m * bound_m) {
    return false;
  }
  (void)ports_.health->report(Fault::kPoseLost, iteration_);
  return true;
}

void Sequencer::make_range_map() {
  RN_ASSERT(ports_.frame_region == nullptr || ports_.frame_region->holder() == nullptr);
  const camera::Cahvor& camera = mission_.range_map.left_camera;
  const imaging::GreyView left{ports_.frame->left, camera.width_px, camera.height_px};
  const imaging::GreyView right{ports_.frame->right, camera.width_px, camera.height_px};
  latest_ = have_reference_ ? static_cast<std::uint8_t>(1U - reference_) : std::uint8_t{0};
  rangemap::RangeMap& map = *ports_.maps[latest_];
  rangemap::GenerateStatus status = rangemap::GenerateStatus::kOk;
  {
    const StageTimer timer(&record_.costs, Stage::kRangeMap);
    status = ports_.range_map->generate(left, right, &map);
  }
  record_.range_points = static_cast<std::uint32_t>(map.size());
  record_.level_px = ports_.range_map->level_px();
  if (status != rangemap::GenerateStatus::kOk) {
    fail_vision(VisionFailure::kRangeMap);
    state_ = State::kPlan;
    return;
  }
  have_map_ = ports_.registration->select(latest_, map);
  state_ = State::kRegister;
}

void Sequencer::register_and_update() {
  state_ = State::kPlan;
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
  // The initial guess is the filter's own prediction: the reference propagated by the wheels.
  const geometry::Pose2 predicted =
      geometry::relative_pose(ports_.estimator->vision_reference(), ports_.estimator->state());
  record_.wheel_motion = predicted;
  record_.reference_iteration = reference_iteration_;
  registration::Measurement measured{};
  {
    const StageTimer timer(&record_.costs, Stage::kRegistration);
    measured = ports_.registration->measure(latest_, reference_, predicted,
                                            iteration_ - reference_iteration_);
  }
  record_.icp_iterations = measured.icp.iterations;
  record_.icp_matched_fraction = measured.icp.matched_fraction;
  record_.icp_mu_m = measured.icp.mu_m;
  record_.icp_matches = measured.icp.matches;
  if (measured.verdict == registration::Verdict::kFailed) {
    fail_vision(VisionFailure::kRegistration);
    (void)ports_.health->report(Fault::kVisionDivergence, iteration_);
    keep_or_renew_reference();
    return;
  }
  record_.vision_motion = measured.motion;
  record_.motion_measured = true;
  report_if_beyond_wheels(measured.motion, predicted);
  if (measured.verdict == registration::Verdict::kImplausible) {
    fail_vision(VisionFailure::kImplausible);
    (void)ports_.health->report(Fault::kVisionDivergence, iteration_);
    keep_or_renew_reference();
    return;
  }
  fuse_vision(measured);
  (void)filter_finite();
}

void Sequencer::fuse_vision(const registration::Measurement& measured) {
  record_.vision_noise_scale = measured.noise_scale;
  estimation::VisionOutcome outcome{};
  {
    const StageTimer timer(&record_.costs, Stage::kFilter);
    outcome = ports_.estimator->update_vision(measured.motion, measured.noise_scale);
  }
  record_.mahalanobis_sq = outcome.mahalanobis_sq;
  if (outcome.status == estimation::VisionStatus::kUsed) {
    ports_.health->clear(Fault::kVisionDivergence);
    record_.vision = VisionStatus::kUsed;
    ++stats_.vision_used;
    // The filter made the updated state its reference; this map is where it was taken.
    adopt_latest_map_as_reference();
    return;
  }
  record_.vision = VisionStatus::kRejected;
  ++stats_.vision_rejected;
  (void)ports_.health->report(Fault::kVisionDivergence, iteration_);
  keep_or_renew_reference();
}

void Sequencer::keep_or_renew_reference() {
  // The next map is registered against the same reference, over a longer motion, so that the
  // motion of a failed step is still measured; a reference too old to overlap is replaced.
  if (iteration_ - reference_iteration_ >= config::kMaxReferenceAgeIterations) {
    take_reference();
  }
}

void Sequencer::adopt_latest_map_as_reference() {
  have_reference_ = true;
  reference_ = latest_;  // the next map goes into the other buffer
  reference_iteration_ = iteration_;
}

void Sequencer::take_reference() {
  ports_.estimator->set_vision_reference();
  adopt_latest_map_as_reference();
}

void Sequencer::fail_vision(VisionFailure failure) {
  record_.vision = VisionStatus::kFailed;
  record_.failure = failure;
  ++stats_.vision_failed[static_cast<std::size_t>(failure)];
  events::raise(kEventVisionFailed, Severity::kWarning, static_cast<std::int32_t>(failure),
                static_cast<std::int32_t>(iteration_));
}

void Sequencer::localise(const geometry::Pose2& pose) {
  const bool landmarks = ports_.localiser->active();
  if (!have_map_ || !(landmarks || ports_.guidance->maps_obstacles())) {
    return;
  }
  ports_.guidance->perceive(*ports_.maps[latest_], pose, uncertainty());
  if (!landmarks) {
    return;
  }
  const localisation::Fix fix = ports_.localiser->fuse(
      ports_.guidance->clusters(), ports_.guidance->cluster_count(), iteration_);
  record_.relocalised = fix.relocalised;
  if (fix.fused > 0U) {
    record_.landmark_fixes = static_cast<std::uint8_t>(fix.fused);
    take_reference();  // the next registration measures the motion from the fixed pose
  }
}

void Sequencer::plan_and_move() {
  guidance::Decision decision{};
  {
    const StageTimer timer(&record_.costs, Stage::kPlanning);
    localise(ports_.estimator->state());
    if (!filter_finite() || pose_lost()) {
      // Nowhere to plan from: the iteration is recorded standing, and the mission ends.
      record_iteration(motion::StepKind::kNone);
      end_mission();
      return;
    }
    decision = ports_.guidance->decide(ports_.estimator->state(),
                                       have_map_ ? ports_.maps[latest_] : nullptr, uncertainty());
  }
  if (decision.goal_reached) {
    goal_reached_ = true;
    events::raise(kEventGoalReached, Severity::kInfo, static_cast<std::int32_t>(iteration_),
                  static_cast<std::int32_t>(decision.goal_distance_m * 1000.0));
  }
  record_iteration(decision.step);
  if (decision.step == motion::StepKind::kNone || iteration_ + 1U >= mission_.max_iterations) {
    end_mission();
    return;
  }
  start_step(decision.step);
}

void Sequencer::record_iteration(motion::StepKind step) {
  const estimation::Matrix3& p = ports_.estimator->covariance();
  record_.filtered = ports_.estimator->state();  // after any landmark fix
  record_.p_xx_m2 = p(0, 0);
  record_.p_yy_m2 = p(1, 1);
  record_.p_tt_rad2 = p(2, 2);
  record_.dead_reckoned = ports_.estimator->dead_reckoning();
  record_.step = step;
  record_.time_ns = platform::monotonic_ns();
  ++records_;
  ++stats_.iterations;
  events::raise(kEventIteration, Severity::kDebug, static_cast<std::int32_t>(iteration_),
                static_cast<std::int32_t>(record_.vision));
}

void Sequencer::start_step(motion::StepKind step) {
  if (!ports_.motion->start(step)) {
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
  state_ = State::kMoving;
}

void Sequencer::finish_step() {
  const motion::StepRecord step = ports_.motion->last_step();
  health::FaultProtection& health = *ports_.health;
  switch (step.outcome) {
    case motion::StepOutcome::kDone:
      health.clear(Fault::kWheelStall);
      health.clear(Fault::kEncoderStuck);
      health.clear(Fault::kEncoderFault);
      break;
    case motion::StepOutcome::kStalled:
      ++stats_.steps_stalled;
      (void)health.report(Fault::kWheelStall, iteration_);
      break;
    case motion::StepOutcome::kEncoderStuck:
      (void)health.report(Fault::kEncoderStuck, iteration_);
      break;
    case motion::StepOutcome::kEncoderFault:
      (void)health.report(Fault::kEncoderFault, iteration_);
      break;
    case motion::StepOutcome::kMotorFault:
      (void)health.report(Fault::kMotorFault, iteration_);
      break;
    case motion::StepOutcome::kAborted:
    case motion::StepOutcome::kNone:
      break;
  }
  // The wheels' own rotation drives the filter, whatever the step's outcome (eqs. (8)-(13)); a
  // part the encoders could not measure widens the covariance instead of counting as zero.
  ports_.estimator->propagate(step.left_wheel_rad, step.right_wheel_rad);
  if (step.left_wheel_sd_rad > 0.0 || step.right_wheel_sd_rad > 0.0) {
    (void)ports_.estimator->add_wheel_uncertainty(step.left_wheel_sd_rad, step.right_wheel_sd_rad);
  }
  (void)filter_finite();
  ++iteration_;
  state_ = State::kAcquire;
}

void Sequencer::end_mission() {
  state_ = State::kIdle;
  stop_requested_ = false;
  events::raise(kEventMissionEnded, Severity::kInfo, static_cast<std::int32_t>(records_),
                goal_reached_ ? 1 : 0);
}

}  // namespace rovernav::navigation
