#include "fsw/motion/step.hpp"

#include <cmath>

#include "fsw/geometry/pose2.hpp"
#include "platform/assert.hpp"
#include "platform/critical_section.hpp"

namespace rovernav::motion {

namespace {

bool positive(double value) {
  return std::isfinite(value) && value > 0.0;
}

std::int32_t median3(std::int32_t a, std::int32_t b, std::int32_t c) {
  if (a > b) {
    const std::int32_t t = a;
    a = b;
    b = t;
  }
  if (b > c) {
    b = c;
  }
  return (a > b) ? a : b;
}

std::int32_t direction_sign(hal::Drive drive) {
  return (drive == hal::Drive::kForward) ? 1 : ((drive == hal::Drive::kReverse) ? -1 : 0);
}

}  // namespace

const char* step_name(StepKind kind) {
  switch (kind) {
    case StepKind::kTurnLeft:
      return "turn_left";
    case StepKind::kTurnRight:
      return "turn_right";
    case StepKind::kForward:
      return "forward";
    case StepKind::kNone:
      break;
  }
  return "none";
}

StepKind choose_step(double heading_rad, double desired_heading_rad, bool forward_clear,
                     double tolerance_rad) {
  const double error_rad = geometry::wrap_angle_rad(desired_heading_rad - heading_rad);
  if (std::fabs(error_rad) > tolerance_rad || !forward_clear) {
    return (error_rad >= 0.0) ? StepKind::kTurnLeft : StepKind::kTurnRight;
  }
  return StepKind::kForward;
}

MotionConfig default_motion_config(hal::MotorDrive* motors, hal::WheelEncoders* encoders) {
  return MotionConfig{motors,
                      encoders,
                      config::kWheelRadiusM,
                      config::kHalfWheelBaseM,
                      config::kEncoderCountsPerRev,
                      config::kForwardStepM,
                      config::kTurnStepRad,
                      config::kForwardStepTimeoutTicks,
                      config::kTurnStepTimeoutTicks,
                      config::kStepSettleTicks,
                      config::kStuckEncoderEvidenceCounts,
                      config::kMaxWheelRadPerTick};
}

std::int32_t counts_for_wheel_rad(double wheel_rad, std::int32_t counts_per_rev) {
  return static_cast<std::int32_t>(
      std::lround(wheel_rad / (2.0 * geometry::kPi) * static_cast<double>(counts_per_rev)));
}

bool StepExecutor::configure(const MotionConfig& config) {
  RN_ASSERT(state_ == State::kIdle);
  configured_ = config.motors != nullptr && config.encoders != nullptr &&
                positive(config.wheel_radius_m) && positive(config.half_wheel_base_m) &&
                config.counts_per_rev > 0 && positive(config.forward_step_m) &&
                positive(config.turn_step_rad) && config.turn_step_rad < geometry::kPi &&
                config.forward_timeout_ticks > 0U && config.turn_timeout_ticks > 0U &&
                config.stuck_evidence_counts > 0 && positive(config.max_wheel_rad_per_tick);
  if (!configured_) {
    return false;
  }
  config_ = config;
  // Forward: every wheel turns step / R. Turn in place (eq. 12): dtheta = (R / B) dpsi, so each
  // side turns B theta / R, the left one backwards for a left turn.
  forward_counts_ =
      counts_for_wheel_rad(config.forward_step_m / config.wheel_radius_m, config.counts_per_rev);
  turn_counts_ =
      counts_for_wheel_rad(config.half_wheel_base_m * config.turn_step_rad / config.wheel_radius_m,
                           config.counts_per_rev);
  configured_ = forward_counts_ > 0 && turn_counts_ > 0;
  return configured_;
}

WheelTargets StepExecutor::targets(StepKind kind) const {
  RN_ASSERT(configured_);
  switch (kind) {
    case StepKind::kForward:
      return WheelTargets{hal::Drive::kForward, hal::Drive::kForward, forward_counts_};
    case StepKind::kTurnLeft:
      return WheelTargets{hal::Drive::kReverse, hal::Drive::kForward, turn_counts_};
    case StepKind::kTurnRight:
      return WheelTargets{hal::Drive::kForward, hal::Drive::kReverse, turn_counts_};
    case StepKind::kNone:
      break;
  }
  return WheelTargets{hal::Drive::kOff, hal::Drive::kOff, 0};
}

bool StepExecutor::start(StepKind kind) {
  RN_ASSERT(configured_);
  platform::CriticalSection lock;
  if (state_ != State::kIdle || kind == StepKind::kNone) {
    ++stats_.rejected;
    return false;
  }
  kind_ = kind;
  abort_requested_ = false;
  state_ = State::kPending;
  ++stats_.started;
  return true;
}

void StepExecutor::abort() {
  platform::CriticalSection lock;
  if (state_ != State::kIdle) {
    abort_requested_ = true;
  }
}

bool StepExecutor::busy() const {
  return state_ != State::kIdle;
}

StepRecord StepExecutor::last_step() const {
  platform::CriticalSection lock;
  return last_;
}

MotionStats StepExecutor::stats() const {
  platform::CriticalSection lock;
  return stats_;
}

void StepExecutor::run(std::uint32_t tick) {
  RN_ASSERT(configured_);
  switch (state_) {
    case State::kIdle:
      return;
    case State::kPending:
      begin(tick);
      return;
    case State::kDriving:
      drive(tick);
      return;
    case State::kSettling:
      settle(tick);
      return;
  }
}

void StepExecutor::begin(std::uint32_t tick) {
  start_tick_ = tick;
  targets_ = targets(kind_);
  if (abort_requested_) {
    finish(StepOutcome::kAborted, tick, nullptr);
    return;
  }
  stuck_side_ = -1;
  const hal::Status read = config_.encoders->read(&start_);
  if (read != hal::Status::kOk) {
    events::raise(kEventEncoderFault, platform::Severity::kError, static_cast<std::int32_t>(read),
                  static_cast<std::int32_t>(kind_));
    finish(StepOutcome::kEncoderFault, tick, nullptr);
    return;
  }
  last_good_ = start_;
  last_good_tick_ = tick;
  const hal::Status left = config_.motors->set(hal::Side::kLeft, targets_.left);
  const hal::Status right = config_.motors->set(hal::Side::kRight, targets_.right);
  left_on_ = true;
  right_on_ = true;
  if (left != hal::Status::kOk || right != hal::Status::kOk) {
    stop_all();
    events::raise(kEventMotorFault, platform::Severity::kError,
                  static_cast<std::int32_t>(left != hal::Status::kOk ? left : right),
                  left != hal::Status::kOk ? 0 : 1);
    finish(StepOutcome::kMotorFault, tick, nullptr);
    return;
  }
  state_ = State::kDriving;
}

std::int32_t StepExecutor::side_progress(const hal::EncoderSample& now, std::size_t first_wheel,
                                         hal::Drive drive) const {
  // The median of the side's three wheels: one slipping or broken encoder cannot end or prolong
  // the step on its own.
  const std::int32_t sign = direction_sign(drive);
  const std::int32_t a = sign * (now.counts[first_wheel] - start_.counts[first_wheel]);
  const std::int32_t b = sign * (now.counts[first_wheel + 1] - start_.counts[first_wheel + 1]);
  const std::int32_t c = sign * (now.counts[first_wheel + 2] - start_.counts[first_wheel + 2]);
  return median3(a, b, c);
}

void StepExecutor::drive(std::uint32_t tick) {
  if (abort_requested_) {
    // Motors off now; the wheels' rotation so far is measured once they have settled, so that
    // the filter still propagates the part of the step that was made.
    stop_all();
    settle_outcome_ = StepOutcome::kAborted;
    settle_count_ = 0;
    state_ = State::kSettling;
    if (config_.settle_ticks == 0U) {
      settle(tick);
    }
    return;
  }
  hal::EncoderSample now{};
  const hal::Status read = config_.encoders->read(&now);
  if (read != hal::Status::kOk) {
    // Motors off; the settle reading measures the whole step if the encoders answer again.
    events::raise(kEventEncoderFault, platform::Severity::kError, static_cast<std::int32_t>(read),
                  static_cast<std::int32_t>(kind_));
    end_early(StepOutcome::kEncoderFault, tick);
    return;
  }
  last_good_ = now;
  last_good_tick_ = tick;
  static_assert(hal::kWheelsPerSide == 3, "side progress is the median of three wheels");
  const std::int32_t left = side_progress(now, 0, targets_.left);
  const std::int32_t right = side_progress(now, hal::kWheelsPerSide, targets_.right);
  if (left_on_ && right_on_) {
    // Both motors have run equally long, so both sides should have turned about equally.
    const std::int32_t evidence = config_.stuck_evidence_counts;
    if ((left <= 0 && right >= evidence) || (right <= 0 && left >= evidence)) {
      stuck_side_ = (left <= 0) ? 0 : 1;
      events::raise(kEventEncoderStuck, platform::Severity::kError, stuck_side_,
                    static_cast<std::int32_t>(kind_));
      end_early(StepOutcome::kEncoderStuck, tick);
      return;
    }
  }
  if (left_on_ && left >= targets_.counts) {
    left_on_ = false;
    const hal::Status s = config_.motors->set(hal::Side::kLeft, hal::Drive::kOff);
    if (s != hal::Status::kOk) {
      stop_all();
      events::raise(kEventMotorFault, platform::Severity::kError, static_cast<std::int32_t>(s), 0);
      finish(StepOutcome::kMotorFault, tick, &now);
      return;
    }
  }
  if (right_on_ && right >= targets_.counts) {
    right_on_ = false;
    const hal::Status s = config_.motors->set(hal::Side::kRight, hal::Drive::kOff);
    if (s != hal::Status::kOk) {
      stop_all();
      events::raise(kEventMotorFault, platform::Severity::kError, static_cast<std::int32_t>(s), 1);
      finish(StepOutcome::kMotorFault, tick, &now);
      return;
    }
  }
  if (!left_on_ && !right_on_) {
    if (config_.settle_ticks == 0U) {
      finish(StepOutcome::kDone, tick, &now);
    } else {
      settle_outcome_ = StepOutcome::kDone;
      settle_count_ = 0;
      state_ = State::kSettling;
    }
    return;
  }
  const std::uint32_t bound =
      (kind_ == StepKind::kForward) ? config_.forward_timeout_ticks : config_.turn_timeout_ticks;
  if (tick - start_tick_ >= bound) {
    stop_all();
    const std::int32_t least = (left < right) ? left : right;
    events::raise(kEventStepStalled, platform::Severity::kWarning, static_cast<std::int32_t>(kind_),
                  least);
    finish(StepOutcome::kStalled, tick, &now);
  }
}

void StepExecutor::end_early(StepOutcome outcome, std::uint32_t tick) {
  stop_all();
  settle_outcome_ = outcome;
  settle_count_ = 0;
  state_ = State::kSettling;
  if (config_.settle_ticks == 0U) {
    settle(tick);
  }
}

void StepExecutor::settle(std::uint32_t tick) {
  ++settle_count_;
  if (settle_count_ < config_.settle_ticks) {
    return;
  }
  hal::EncoderSample now{};
  const hal::Status read = config_.encoders->read(&now);
  if (read != hal::Status::kOk) {
    if (settle_outcome_ != StepOutcome::kEncoderFault) {
      events::raise(kEventEncoderFault, platform::Severity::kError, static_cast<std::int32_t>(read),
                    static_cast<std::int32_t>(kind_));
    }
    // What the wheels did since the last reading is unknown: at most the top speed for as long.
    finish(StepOutcome::kEncoderFault, tick, &last_good_, tick - last_good_tick_);
    return;
  }
  finish(settle_outcome_, tick, &now);
}

void StepExecutor::add_unmeasured(double unknown_rad, hal::Drive drive, double* wheel_rad,
                                  double* sd_rad) const {
  *wheel_rad += 0.5 * unknown_rad * static_cast<double>(direction_sign(drive));
  *sd_rad = 0.5 * unknown_rad;
}

void StepExecutor::stop_all() {
  // Both sides, whatever the first answer: a failed stop must not leave the other side running.
  const hal::Status left = config_.motors->set(hal::Side::kLeft, hal::Drive::kOff);
  const hal::Status right = config_.motors->set(hal::Side::kRight, hal::Drive::kOff);
  left_on_ = false;
  right_on_ = false;
  if (left != hal::Status::kOk || right != hal::Status::kOk) {
    events::raise(kEventMotorFault, platform::Severity::kError,
                  static_cast<std::int32_t>(left != hal::Status::kOk ? left : right),
                  left != hal::Status::kOk ? 0 : 1);
  }
}

void StepExecutor::finish(StepOutcome outcome, std::uint32_t tick, const hal::EncoderSample* last,
                          std::uint32_t unmeasured_ticks) {
  StepRecord record{kind_, outcome, tick - start_tick_, targets_.counts, {}, 0.0, 0.0, 0.0, 0.0};
  if (last != nullptr) {
    double left = 0.0;
    double right = 0.0;
    for (std::size_t w = 0; w < hal::kWheelCount; ++w) {
      record.delta_counts[w] = last->counts[w] - start_.counts[w];
      (w < hal::kWheelsPerSide ? left : right) += static_cast<double>(record.delta_counts[w]);
    }
    const double rad_per_count = 2.0 * geometry::kPi / static_cast<double>(config_.counts_per_rev);
    record.left_wheel_rad = left / static_cast<double>(hal::kWheelsPerSide) * rad_per_count;
    record.right_wheel_rad = right / static_cast<double>(hal::kWheelsPerSide) * rad_per_count;
  }
  if (outcome == StepOutcome::kEncoderStuck && last != nullptr) {
    // The stuck side turned somewhere between not at all and as far as the other side.
    const bool left_stuck = stuck_side_ == 0;
    double& stuck_rad = left_stuck ? record.left_wheel_rad : record.right_wheel_rad;
    double& stuck_sd = left_stuck ? record.left_wheel_sd_rad : record.right_wheel_sd_rad;
    const double other_rad = std::fabs(left_stuck ? record.right_wheel_rad : record.left_wheel_rad);
    stuck_rad = 0.0;
    add_unmeasured(other_rad, left_stuck ? targets_.left : targets_.right, &stuck_rad, &stuck_sd);
  }
  if (unmeasured_ticks > 0U) {
    const double unknown_rad =
        static_cast<double>(unmeasured_ticks) * config_.max_wheel_rad_per_tick;
    add_unmeasured(unknown_rad, targets_.left, &record.left_wheel_rad, &record.left_wheel_sd_rad);
    add_unmeasured(unknown_rad, targets_.right, &record.right_wheel_rad,
                   &record.right_wheel_sd_rad);
  }
  platform::CriticalSection lock;
  last_ = record;
  switch (outcome) {
    case StepOutcome::kDone:
      ++stats_.done;
      break;
    case StepOutcome::kStalled:
      ++stats_.stalled;
      break;
    case StepOutcome::kEncoderFault:
      ++stats_.encoder_faults;
      break;
    case StepOutcome::kMotorFault:
      ++stats_.motor_faults;
      break;
    case StepOutcome::kAborted:
      ++stats_.aborted;
      break;
    case StepOutcome::kEncoderStuck:
      ++stats_.encoders_stuck;
      break;
    case StepOutcome::kNone:
      break;
  }
  abort_requested_ = false;
  state_ = State::kIdle;
}

}  // namespace rovernav::motion
