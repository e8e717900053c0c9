#pragma once
// The navigation sequencer: one stop-look-think-move iteration after another (DESIGN.md),
//   acquire a stereo pair -> range map (section 2.1) -> register it against the reference map
//   (section 2.2) -> Kalman filter update (section 3) -> localise on landmarks -> plan (section
//   5.2, or reactive avoidance) -> start the bang-bang step -> when the step executor (a tick
//   task) reports it done, propagate the filter with the step's wheel rotations.
// It owns only the iteration's state machine and its failure handling; every stage is a
// component the topology connects. It is the scheduler's background job: every step() does one
// stage and returns, and the tick work (the step executor's motor control) preempts it.
//
// Vision reference: the map the last used vision motion ended on (or the first map). After a
// vision failure or a rejection by the filter's gate the filter carries on by dead reckoning; a
// map too thin to register leaves the reference as it is (the next map measures both steps),
// while a failed or rejected registration replaces it by the latest map once it is
// config::kMaxReferenceAgeIterations old. A landmark fix makes the latest map the reference,
// taken at the fixed pose.
//
// Faults (fsw/health's table): an acquisition that times out or brings a blank or over-exposed
// pair is retried up to config::kCameraAttemptsPerIteration times, then the iteration dead
// reckons; a step that ended on a stuck or failed encoder propagates the filter with the
// rotation's unknown part as covariance; a pose whose 3-sigma ellipse outgrows the stereo range
// ends the mission; a filter result that is not finite, or safe mode entered by anyone, halts it.
#include <cstdint>

#include "fsw/estimation/estimator.hpp"
#include "fsw/guidance/guidance.hpp"
#include "fsw/health/fault_protection.hpp"
#include "fsw/localisation/localiser.hpp"
#include "fsw/motion/step.hpp"
#include "fsw/navigation/mission.hpp"
#include "fsw/rangemap/range_map.hpp"
#include "fsw/rangemap/range_map_stage.hpp"
#include "fsw/registration/registration_stage.hpp"
#include "fsw/sched/scheduler.hpp"
#include "hal/frame_grabber.hpp"

namespace rovernav::navigation {

//! The components and buffers one iteration goes through, all the topology's.
struct SequencerPorts {
  hal::FrameGrabber* grabber;
  StereoFrame* frame;
  rangemap::RangeMap* maps[2];  //!< the latest map and the vision reference, in turn
  rangemap::RangeMapPort* range_map;
  registration::MotionMeasurementPort* registration;
  estimation::Estimator* estimator;
  localisation::Localiser* localiser;
  guidance::Guidance* guidance;
  motion::StepExecutor* motion;     //!< configured by the board; the scheduler runs it every tick
  health::FaultProtection* health;  //!< where faults are reported; its safe mode halts missions
  //! The scratch region `frame` lies in (scratch.hpp), or null when the frame has its own memory:
  //! the frame is written and mapped only while no stage holds the region.
  const platform::ScratchOwner* frame_region = nullptr;
};

//! Where the sequencer is in its iteration.
enum class Phase : std::uint8_t {
  kAcquire = 0,
  kRangeMap = 1,
  kRegister = 2,
  kPlan = 3,
  kMoving = 4,
  kIdle = 5,  //!< no mission: idle mode, or the mission ended or was stopped
};

//! "acquire", "range_map", "register", "plan", "moving", "idle".
const char* phase_name(Phase phase);

class Sequencer final : public sched::BackgroundJob {
 public:
  Sequencer() = default;
  Sequencer(const Sequencer&) = delete;
  Sequencer& operator=(const Sequencer&) = delete;

  //! Stores the connections; false when one is missing.
  bool connect(const SequencerPorts& ports);
  //! Validates and applies a mission to every connected component; resets every counter and the
  //! landmarks. False (nothing runs) when any part is refused.
  bool configure(const MissionConfig& mission);

  //! Starts a mission in `mode` (reactive or go-to-goal) of at most `max_iterations` from the
  //! filter's present pose, with the components as they are now configured; counters and the
  //! vision reference start afresh. False (nothing changes) unless idle, in safe mode, or when
  //! guidance refuses the mode (go-to-goal without a goal).
  bool start(Mode mode, std::uint32_t max_iterations);
  //! Ends the mission at the next stage boundary; a step under way is finished first (its
  //! wheel rotations still propagate the filter). The caller stops the motors for a stop.
  void request_stop();
  //! True in fault protection's safe mode (no mission starts).
  bool safe_mode() const { return connected_ && ports_.health->safe_mode(); }
  //! The fault that entered safe mode (kNone outside it).
  health::Fault safe_mode_reason() const {
    return connected_ ? ports_.health->safe_mode_reason() : health::Fault::kNone;
  }
  //! Leaves safe mode (the operator's command); false unless in safe mode and idle.
  bool clear_safe_mode();

  //! One stage of the iteration; true while there is more to do before the next tick, false
  //! while waiting for the step executor, and once the mission has ended.
  bool step() override;

  //! True once the iteration bound, the goal or a stop ended the mission (or in idle mode).
  bool finished() const { return state_ == State::kIdle; }
  Phase phase() const { return state_; }
  //! The iteration in progress (the next record's).
  std::uint32_t iteration() const { return iteration_; }
  bool goal_reached() const { return goal_reached_; }
  //! Iterations recorded so far; last_record() is the newest.
  std::uint32_t records() const { return records_; }
  const IterationRecord& last_record() const { return record_; }
  //! The range map of the newest record's iteration (null when it made none); it stays put
  //! until the next iteration maps.
  const rangemap::RangeMap* latest_map() const {
    return record_.range_points > 0U ? ports_.maps[latest_] : nullptr;
  }
  const NavigationStats& stats() const { return stats_; }

 private:
  using State = Phase;

  void acquire();
  //! One acquisition and its exposure check; kNone when the pair is good.
  health::Fault acquire_once();
  //! Reports a vision motion that differs from the wheels' prediction by more than the steps since
  //! the reference can slip (config::kSlidePerStepM, kSlidePerStepRad).
  void report_if_beyond_wheels(const geometry::Pose2& measured, const geometry::Pose2& predicted);
  //! False, reported, when the filter undid a computation that was not finite.
  bool filter_finite();
  //! True, reported, when the position covariance outgrew config::kPoseLost3SigmaM.
  bool pose_lost();
  //! The filter's covariance as guidance reads it.
  planning::PoseUncertainty uncertainty() const;
  void make_range_map();
  void register_and_update();
  void fuse_vision(const registration::Measurement& measured);
  void plan_and_move();
  void localise(const geometry::Pose2& pose);
  void record_iteration(motion::StepKind step);
  void start_step(motion::StepKind step);
  void finish_step();
  void fail_vision(VisionFailure failure);
  void adopt_latest_map_as_reference();
  void take_reference();
  void keep_or_renew_reference();
  void end_mission();
  void begin_mission();

  SequencerPorts ports_{};
  bool connected_ = false;
  bool configured_ = false;
  MissionConfig mission_{};
  State state_ = State::kIdle;
  bool stop_requested_ = false;
  std::uint32_t iteration_ = 0;
  std::uint32_t records_ = 0;
  bool goal_reached_ = false;
  bool have_map_ = false;        // this iteration produced a usable map in maps[latest_]
  bool have_reference_ = false;  // maps[reference_] is the reference map
  std::uint8_t latest_ = 0;
  std::uint8_t reference_ = 0;
  std::uint32_t reference_iteration_ = 0;
  std::uint32_t non_finite_seen_ = 0;  // the filter's non-finite count already reported
  IterationRecord record_{};
  NavigationStats stats_{};
};

}  // namespace rovernav::navigation
