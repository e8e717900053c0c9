#pragma once
// Rover motion per paper section 5.2.3: the rover only moves the way it faces, so it first turns
// in nominal 10-degree steps until it points within 5 degrees of the streamline, then drives
// nominal 20 cm steps. Steps are bang-bang (hal::MotorDrive) and end on wheel-encoder counts.
#include <array>
#include <cstddef>
#include <cstdint>

#include "fsw/config/config.hpp"
#include "fsw/config/motion_config.hpp"
#include "fsw/events/events.hpp"
#include "fsw/sched/scheduler.hpp"
#include "hal/motor_drive.hpp"
#include "hal/wheel_encoders.hpp"

namespace rovernav::motion {

//! One motion step.
enum class StepKind : std::uint8_t { kNone = 0, kTurnLeft = 1, kTurnRight = 2, kForward = 3 };

//! "turn_left", "turn_right", "forward" or "none".
const char* step_name(StepKind kind);

//! Section 5.2.3: turn toward the desired heading when off by more than tolerance_rad, else
//! drive forward; a forward step that is not clear (the planner's guard) turns instead, toward
//! the desired heading's side (left when dead ahead).
StepKind choose_step(double heading_rad, double desired_heading_rad, bool forward_clear,
                     double tolerance_rad = config::kHeadingToleranceRad);

//! Event ids of the motion component.
enum EventId : std::uint16_t {
  kEventStepStalled = events::kMotionBase + 1,   //!< arg0 step kind, arg1 least side progress
  kEventEncoderFault = events::kMotionBase + 2,  //!< arg0 hal status, arg1 step kind
  kEventMotorFault = events::kMotionBase + 3,    //!< arg0 hal status, arg1 side
  kEventEncoderStuck = events::kMotionBase + 4,  //!< arg0 side (0 left), arg1 step kind
};

struct MotionConfig {
  hal::MotorDrive* motors;
  hal::WheelEncoders* encoders;
  double wheel_radius_m;                //!< R
  double half_wheel_base_m;             //!< B
  std::int32_t counts_per_rev;          //!< encoder counts per wheel turn
  double forward_step_m;                //!< nominal forward step
  double turn_step_rad;                 //!< nominal turn step
  std::uint32_t forward_timeout_ticks;  //!< a forward step longer than this has stalled
  std::uint32_t turn_timeout_ticks;     //!< a turn step longer than this has stalled
  std::uint32_t settle_ticks;           //!< ticks after both sides are off before the last reading
  //! The other side's progress (counts) at which a side counting nothing is stuck.
  std::int32_t stuck_evidence_counts;
  double max_wheel_rad_per_tick;  //!< bounds a rotation the encoders did not measure
};

//! The rover constants and defaults from fsw/config with these devices.
MotionConfig default_motion_config(hal::MotorDrive* motors, hal::WheelEncoders* encoders);

//! Encoder counts for a wheel rotation of wheel_rad (nearest count).
std::int32_t counts_for_wheel_rad(double wheel_rad, std::int32_t counts_per_rev);

//! What each side does in a step, and how far its wheels turn (counts, >= 0).
struct WheelTargets {
  hal::Drive left;
  hal::Drive right;
  std::int32_t counts;
};

//! How a step ended.
enum class StepOutcome : std::uint8_t {
  kNone = 0,          //!< no step has ended yet
  kDone = 1,          //!< both sides reached the target
  kStalled = 2,       //!< the time bound ran out first: motors stopped, stall event
  kEncoderFault = 3,  //!< the encoders failed: motors stopped
  kMotorFault = 4,    //!< a motor command failed: motors stopped
  kAborted = 5,       //!< abort() was called
  kEncoderStuck = 6,  //!< one side counted nothing while the other turned: motors stopped
};

//! The last step that ended, with the wheel rotations the filter propagates with (eq. 8-12).
struct StepRecord {
  StepKind kind;
  StepOutcome outcome;
  std::uint32_t ticks;         //!< from the first motor command to the end
  std::int32_t target_counts;  //!< per side
  std::array<std::int32_t, hal::kWheelCount> delta_counts;  //!< per wheel over the step, + fwd
  double left_wheel_rad;   //!< mean rotation of the left wheels over the step, + forward
  double right_wheel_rad;  //!< mean rotation of the right wheels over the step, + forward
  //! Standard deviation of each side's rotation where the encoders did not measure it (0 when
  //! they did): a part of it unknown within [0, u] is taken as u / 2 with deviation u / 2, so
  //! that either end is one deviation away.
  double left_wheel_sd_rad;
  double right_wheel_sd_rad;
};

//! Counters for telemetry.
struct MotionStats {
  std::uint32_t started;
  std::uint32_t rejected;  //!< start() refused (busy or kNone)
  std::uint32_t done;
  std::uint32_t stalled;
  std::uint32_t encoder_faults;
  std::uint32_t motor_faults;
  std::uint32_t aborted;
  std::uint32_t encoders_stuck;
};

//! Runs one bang-bang step at a time from the scheduler tick (schedule it every tick): both sides
//! on in the step's directions, each side off when the median of its three wheels reports the
//! nominal rotation, the step done once both are off and the wheels have settled.
class StepExecutor final : public sched::Task {
 public:
  StepExecutor() = default;

  //! Validates and stores; false (and unconfigured) on a null device or a bad number.
  bool configure(const MotionConfig& config);
  //! Requests a step, begun at the next run(); false when busy or kind is kNone.
  bool start(StepKind kind);
  //! Stops the motors at the next run() and ends the step as kAborted once the wheels have
  //! settled, with the rotation they made (a step not yet begun ends at once, with none).
  void abort();
  //! True from start() until the step has ended.
  bool busy() const;
  //! The tick task.
  void run(std::uint32_t tick) override;

  //! Targets of a step of this kind.
  WheelTargets targets(StepKind kind) const;
  //! The last step that ended.
  StepRecord last_step() const;
  //! Counters since construction.
  MotionStats stats() const;

 private:
  enum class State : std::uint8_t { kIdle, kPending, kDriving, kSettling };

  void begin(std::uint32_t tick);
  void drive(std::uint32_t tick);
  void settle(std::uint32_t tick);
  void stop_all();
  //! Motors off now; the step ends as `outcome` after the settle ticks.
  void end_early(StepOutcome outcome, std::uint32_t tick);
  //! Records the step from `last` (null: no rotation), `unmeasured_ticks` of it unmeasured.
  void finish(StepOutcome outcome, std::uint32_t tick, const hal::EncoderSample* last,
              std::uint32_t unmeasured_ticks = 0);
  std::int32_t side_progress(const hal::EncoderSample& now, std::size_t first_wheel,
                             hal::Drive drive) const;
  //! The rotation (rad) a side with an unmeasured part made: the midpoint and deviation of [0, u].
  void add_unmeasured(double unknown_rad, hal::Drive drive, double* wheel_rad,
                      double* sd_rad) const;
  StepOutcome settle_outcome_ = StepOutcome::kDone;  // what the step ends as once settled

  MotionConfig config_{};
  bool configured_ = false;
  volatile State state_ = State::kIdle;
  volatile bool abort_requested_ = false;
  StepKind kind_ = StepKind::kNone;
  WheelTargets targets_{hal::Drive::kOff, hal::Drive::kOff, 0};
  std::int32_t forward_counts_ = 0;
  std::int32_t turn_counts_ = 0;
  hal::EncoderSample start_{};
  hal::EncoderSample last_good_{};  // the last sample read during the step
  std::uint32_t last_good_tick_ = 0;
  std::int8_t stuck_side_ = -1;          // 0 left, 1 right: the side found stuck
  std::int32_t stuck_other_counts_ = 0;  // the other side's progress when it was found
  std::uint32_t start_tick_ = 0;
  std::uint32_t settle_count_ = 0;
  bool left_on_ = false;
  bool right_on_ = false;
  StepRecord last_{StepKind::kNone, StepOutcome::kNone, 0, 0, {}, 0.0, 0.0, 0.0, 0.0};
  MotionStats stats_{0, 0, 0, 0, 0, 0, 0, 0};
};

}  // namespace rovernav::motion
