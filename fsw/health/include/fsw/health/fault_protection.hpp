#pragma once
// Fault protection: the one table of the faults the flight software detects, the response to
// each, and the safe mode that ends them (F Prime's Health, cFS's fault table, ArduPilot's
// failsafes). Components detect; they report here and act on the response the table gives.
// A run of the same fault without a nominal outcome between escalates to the table's escalation
// once it is `escalate_after` long.
//
// Safe mode: motors off at once, the mission halted at the next stage boundary (a step under way
// ends with the rotation it made), telemetry and commands still served, no mission started until
// a clear_safe_mode command leaves it.
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "fsw/events/events.hpp"
#include "fsw/motion/step.hpp"

namespace rovernav::health {

//! Every fault the flight software detects (the values are telemetry: events' arg0).
enum class Fault : std::uint8_t {
  kNone = 0,
  kCameraTimeout = 1,        //!< the frame grabber timed out or delivered a bad frame
  kBadFrame = 2,             //!< a blank or over-exposed pair, from its statistics
  kEncoderStuck = 3,         //!< one side reports no counts while its motor runs
  kEncoderFault = 4,         //!< an encoder read failed during a step
  kWheelStall = 5,           //!< a step ran past its time bound
  kMotorFault = 6,           //!< a motor drive refused a command
  kVisionDivergence = 7,     //!< registration failed, or moved beyond what the wheels allow
  kPoseLost = 8,             //!< the position covariance beyond config::kPoseLost3SigmaM
  kNonFinite = 9,            //!< a NaN or infinity in the filter's pose or covariance
  kLinkSilent = 10,          //!< no command accepted for config::kLinkSilenceBoundTicks
  kWatchdog = 11,            //!< the board reset by its watchdog
  kMotionBeyondWheels = 12,  //!< vision measured a motion the wheels cannot have made (a slide)
  kCount = 13,
};

//! What the flight software does about a fault.
enum class Response : std::uint8_t {
  kRetry = 0,          //!< try again within the iteration
  kDeadReckoning = 1,  //!< the iteration goes on without vision
  kInflate = 2,        //!< the step ends; the filter widens its covariance by what is unknown
  kEndStep = 3,        //!< the step ends with the rotation it measured
  kStop = 4,           //!< the mission ends, motors off: the operator decides
  kSafeMode = 5,       //!< safe mode
  kGate = 6,           //!< the filter's gate decides: fused when consistent, else dead reckoning
};

//! One row of the fault table.
struct FaultEntry {
  Fault fault;
  const char* name;             //!< "camera_timeout", ...
  const char* detection;        //!< how it is detected, in a phrase
  Response response;            //!< what each occurrence gets
  std::uint8_t escalate_after;  //!< occurrences in a row that escalate (0: never)
  Response escalation;          //!< what the last of them gets
};

//! The fault table, in Fault order from kCameraTimeout.
const FaultEntry& fault_entry(Fault fault);
//! "camera_timeout", ...; "none" for kNone and "?" outside the enum.
const char* fault_name(Fault fault);
//! "retry", "dead_reckoning", "inflate", "end_step", "stop", "safe_mode".
const char* response_name(Response response);

//! Event ids of fault protection.
enum EventId : std::uint16_t {
  kEventSafeModeEntered = events::kHealthBase + 1,  //!< arg0 fault, arg1 iteration
  kEventFaultDetected = events::kHealthBase + 2,    //!< arg0 fault, arg1 iteration
  kEventSafeModeLeft = events::kHealthBase + 3,     //!< arg0 0, arg1 iteration
};

//! Counters since boot.
struct HealthStats {
  std::uint32_t detected[static_cast<std::size_t>(Fault::kCount)];  //!< per fault
  std::uint32_t safe_mode_entries;
};

class FaultProtection {
 public:
  FaultProtection() = default;
  FaultProtection(const FaultProtection&) = delete;
  FaultProtection& operator=(const FaultProtection&) = delete;

  //! The step executor whose motors safe mode stops; starts afresh (out of safe mode, no runs,
  //! zero counters). False when null.
  bool connect(motion::StepExecutor* motion);

  //! A fault was detected at `iteration`: counts it, raises kEventFaultDetected and returns the
  //! table's response (the escalation once the run is long enough); enters safe mode when that
  //! is the response. Callable from tick and background context.
  Response report(Fault fault, std::uint32_t iteration);
  //! A nominal outcome: the run of `fault` ends.
  void clear(Fault fault);
  //! Enters safe mode for `reason` (motors off now); a second entry only counts the fault.
  void enter_safe_mode(Fault reason, std::uint32_t iteration);
  //! Leaves safe mode (the operator's command): every run of faults starts afresh. False when
  //! not in safe mode.
  bool leave_safe_mode(std::uint32_t iteration);

  bool safe_mode() const { return safe_mode_.load(); }
  //! The fault that entered safe mode (kNone outside it).
  Fault safe_mode_reason() const { return static_cast<Fault>(reason_.load()); }
  //! Occurrences of `fault` in a row.
  std::uint8_t run_length(Fault fault) const;
  HealthStats stats() const;

 private:
  motion::StepExecutor* motion_ = nullptr;
  std::atomic<bool> safe_mode_{false};
  std::atomic<std::uint8_t> reason_{0};
  std::uint8_t runs_[static_cast<std::size_t>(Fault::kCount)] = {};
  HealthStats stats_{};
};

}  // namespace rovernav::health
