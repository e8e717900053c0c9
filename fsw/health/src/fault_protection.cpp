#include "fsw/health/fault_protection.hpp"

#include "fsw/config/health_config.hpp"
#include "platform/assert.hpp"
#include "platform/critical_section.hpp"

namespace rovernav::health {
namespace {

using platform::Severity;

constexpr FaultEntry kTable[] = {
    {Fault::kCameraTimeout, "camera_timeout", "the grabber times out or reports a bad frame",
     Response::kRetry, config::kCameraFailuresToSafeMode, Response::kSafeMode},
    {Fault::kBadFrame, "bad_frame", "a blank or over-exposed image, from its pixel statistics",
     Response::kRetry, config::kCameraFailuresToSafeMode, Response::kSafeMode},
    {Fault::kEncoderStuck, "encoder_stuck",
     "one side counts nothing while its motor runs and the other side turns", Response::kInflate,
     config::kEncoderFaultsToSafeMode, Response::kSafeMode},
    {Fault::kEncoderFault, "encoder_fault", "an encoder read fails during a step",
     Response::kInflate, config::kEncoderFaultsToSafeMode, Response::kSafeMode},
    {Fault::kWheelStall, "wheel_stall", "a step runs past its time bound", Response::kEndStep,
     config::kWheelStallsToSafeMode, Response::kSafeMode},
    {Fault::kMotorFault, "motor_fault", "a motor drive refuses a command", Response::kSafeMode, 0,
     Response::kSafeMode},
    {Fault::kVisionDivergence, "vision_divergence",
     "registration fails, or its motion is implausible or fails the filter's gate",
     Response::kDeadReckoning, 0, Response::kDeadReckoning},
    {Fault::kPoseLost, "pose_lost", "the 3-sigma position ellipse outgrows the stereo range",
     Response::kStop, 0, Response::kStop},
    {Fault::kNonFinite, "non_finite", "a NaN or infinity in the filter's pose or covariance",
     Response::kSafeMode, 0, Response::kSafeMode},
    {Fault::kLinkSilent, "link_silent", "no command accepted for the link's silence bound",
     Response::kSafeMode, 0, Response::kSafeMode},
    {Fault::kWatchdog, "watchdog", "the board was reset by its watchdog", Response::kSafeMode, 0,
     Response::kSafeMode},
    {Fault::kMotionBeyondWheels, "motion_beyond_wheels",
     "the vision motion differs from the wheels' prediction by more than a step can slip",
     Response::kGate, 0, Response::kGate},
};
static_assert(sizeof(kTable) / sizeof(kTable[0]) == static_cast<std::size_t>(Fault::kCount) - 1U,
              "one table row per fault");

std::size_t index_of(Fault fault) {
  return static_cast<std::size_t>(fault);
}

bool known(Fault fault) {
  return fault != Fault::kNone && index_of(fault) < index_of(Fault::kCount);
}

}  // namespace

const FaultEntry& fault_entry(Fault fault) {
  RN_ASSERT(known(fault));
  const FaultEntry& entry = kTable[index_of(fault) - 1U];
  RN_ASSERT(entry.fault == fault);
  return entry;
}

const char* fault_name(Fault fault) {
  if (fault == Fault::kNone) {
    return "none";
  }
  return known(fault) ? fault_entry(fault).name : "?";
}

const char* response_name(Response response) {
  switch (response) {
    case Response::kRetry:
      return "retry";
    case Response::kDeadReckoning:
      return "dead_reckoning";
    case Response::kInflate:
      return "inflate";
    case Response::kEndStep:
      return "end_step";
    case Response::kStop:
      return "stop";
    case Response::kSafeMode:
      return "safe_mode";
    case Response::kGate:
      return "gate";
  }
  return "?";
}

bool FaultProtection::connect(motion::StepExecutor* motion) {
  platform::CriticalSection lock;
  motion_ = motion;
  safe_mode_.store(false);
  reason_.store(0);
  for (std::uint8_t& run : runs_) {
    run = 0;
  }
  stats_ = HealthStats{};
  return motion != nullptr;
}

Response FaultProtection::report(Fault fault, std::uint32_t iteration) {
  RN_ASSERT(known(fault));
  const FaultEntry& entry = fault_entry(fault);
  Response response = entry.response;
  {
    platform::CriticalSection lock;
    std::uint8_t& run = runs_[index_of(fault)];
    if (run < 0xFFU) {
      ++run;
    }
    ++stats_.detected[index_of(fault)];
    if (entry.escalate_after != 0U && run >= entry.escalate_after) {
      response = entry.escalation;
    }
  }
  events::raise(kEventFaultDetected,
                response == Response::kSafeMode ? Severity::kError : Severity::kWarning,
                static_cast<std::int32_t>(fault), static_cast<std::int32_t>(iteration));
  if (response == Response::kSafeMode) {
    enter_safe_mode(fault, iteration);
  }
  return response;
}

void FaultProtection::clear(Fault fault) {
  RN_ASSERT(known(fault));
  platform::CriticalSection lock;
  runs_[index_of(fault)] = 0;
}

void FaultProtection::enter_safe_mode(Fault reason, std::uint32_t iteration) {
  RN_ASSERT(known(reason));
  if (motion_ != nullptr) {
    motion_->abort();  // motors off at the next tick, whatever the sequencer is doing
  }
  bool entered = false;
  {
    platform::CriticalSection lock;
    if (!safe_mode_.load()) {
      safe_mode_.store(true);
      reason_.store(static_cast<std::uint8_t>(reason));
      ++stats_.safe_mode_entries;
      entered = true;
    }
  }
  if (entered) {
    events::raise(kEventSafeModeEntered, Severity::kError, static_cast<std::int32_t>(reason),
                  static_cast<std::int32_t>(iteration));
  }
}

bool FaultProtection::leave_safe_mode(std::uint32_t iteration) {
  {
    platform::CriticalSection lock;
    if (!safe_mode_.load()) {
      return false;
    }
    safe_mode_.store(false);
    reason_.store(0);
    for (std::uint8_t& run : runs_) {
      run = 0;
    }
  }
  events::raise(kEventSafeModeLeft, Severity::kInfo, 0, static_cast<std::int32_t>(iteration));
  return true;
}

std::uint8_t FaultProtection::run_length(Fault fault) const {
  RN_ASSERT(known(fault));
  platform::CriticalSection lock;
  return runs_[index_of(fault)];
}

HealthStats FaultProtection::stats() const {
  platform::CriticalSection lock;
  return stats_;
}

}  // namespace rovernav::health
