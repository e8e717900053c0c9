#pragma once
// What the navigation sequencer is told (a mission) and what it tells (one record per iteration,
// counters, events).
#include <cstddef>
#include <cstdint>

#include "fsw/camera/cahvor.hpp"
#include "fsw/estimation/estimator.hpp"
#include "fsw/events/events.hpp"
#include "fsw/geometry/pose2.hpp"
#include "fsw/guidance/guidance.hpp"
#include "fsw/localisation/landmarks.hpp"
#include "fsw/motion/step.hpp"
#include "fsw/rangemap/range_map_stage.hpp"
#include "fsw/registration/registration_stage.hpp"
#include "hal/frame_grabber.hpp"
#include "platform/time.hpp"

namespace rovernav::navigation {

using guidance::Mode;
using guidance::mode_name;

//! What became of one iteration's vision motion.
enum class VisionStatus : std::uint8_t {
  kNone = 0,      //!< nothing to register against yet (the first map)
  kUsed = 1,      //!< fused by the filter
  kRejected = 2,  //!< refused by the filter's gate
  kFailed = 3,    //!< no usable motion (see VisionFailure)
};

//! Why vision produced no motion.
enum class VisionFailure : std::uint8_t {
  kNone = 0,
  kAcquire = 1,       //!< the frame grabber returned no good pair
  kRangeMap = 2,      //!< the range-map generator refused the pair
  kThinMap = 3,       //!< too few range points to register
  kRegistration = 4,  //!< ICP failed or did not converge
  kImplausible = 5,   //!< ICP's motion is larger than one step can be
  kCount = 6,
};

//! Short lower-case names ("used", "thin_map").
const char* vision_status_name(VisionStatus status);
const char* vision_failure_name(VisionFailure failure);

//! Event ids.
enum EventId : std::uint16_t {
  kEventIteration = events::kNavigationBase + 1,       //!< arg0 iteration, arg1 VisionStatus
  kEventVisionFailed = events::kNavigationBase + 2,    //!< arg0 VisionFailure, arg1 iteration
  kEventGoalReached = events::kNavigationBase + 3,     //!< arg0 iteration, arg1 distance in mm
  kEventMissionEnded = events::kNavigationBase + 4,    //!< arg0 iterations, arg1 goal reached
  kEventStepNotStarted = events::kNavigationBase + 5,  //!< arg0 StepKind, arg1 iteration
};

//! The stages of an iteration whose cost is recorded.
enum class Stage : std::uint8_t { kRangeMap, kRegistration, kFilter, kPlanning, kCount };

//! "range_map", "registration", "filter", "planning".
const char* stage_name(Stage stage);

//! Each stage's cost in one iteration, ns of the board's clock (instructions under QEMU's
//! `-icount shift=0`); 0 for a stage that did not run.
struct StageCosts {
  std::uint64_t ns[static_cast<std::size_t>(Stage::kCount)];
  std::uint64_t& operator[](Stage s) { return ns[static_cast<std::size_t>(s)]; }
  std::uint64_t operator[](Stage s) const { return ns[static_cast<std::size_t>(s)]; }
};

//! Records the board clock's time from its construction to its end as one stage's cost.
class StageTimer {
 public:
  StageTimer(StageCosts* costs, Stage stage)
      : costs_(costs), stage_(stage), start_ns_(platform::monotonic_ns()) {}
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;
  ~StageTimer() { (*costs_)[stage_] = platform::monotonic_ns() - start_ns_; }

 private:
  StageCosts* costs_;
  Stage stage_;
  std::uint64_t start_ns_;
};

//! Telemetry of one iteration, taken after the filter update while the rover stands still.
struct IterationRecord {
  std::uint32_t iteration;  //!< from 0
  std::uint64_t time_ns;    //!< the board clock when the record was taken
  geometry::Pose2 filtered;
  double p_xx_m2;
  double p_yy_m2;
  double p_tt_rad2;
  geometry::Pose2 dead_reckoned;
  VisionStatus vision;
  VisionFailure failure;
  bool motion_measured;           //!< registration gave a motion (used, rejected or implausible)
  geometry::Pose2 vision_motion;  //!< the registered motion (rover frame at the reference)
  //! The filter's prediction since the reference: the wheels' motion less the configured mean
  //! slip (ICP's first guess).
  geometry::Pose2 wheel_motion;
  std::uint32_t reference_iteration;  //!< the iteration whose map was the reference
  std::uint32_t range_points;
  std::uint8_t level_px;  //!< the range map's finest level (0: no map)
  std::uint32_t icp_iterations;
  double icp_matched_fraction;
  double icp_mu_m;
  std::uint32_t icp_matches;    //!< pairs of the registration's last iteration
  double vision_noise_scale;    //!< the scale on R given to the filter (1 when none was fused)
  double mahalanobis_sq;        //!< the vision update's innovation distance squared (0: none)
  std::uint8_t landmark_fixes;  //!< designated rocks, rows and walls fused this iteration
  bool relocalised;             //!< a lost filter fixed its pose on a wall (counted above)
  motion::StepKind step;        //!< the step chosen after this record (kNone at the end)
  StageCosts costs;
};

//! Counts since configure().
struct NavigationStats {
  std::uint32_t iterations;
  std::uint32_t vision_used;
  std::uint32_t vision_rejected;
  std::uint32_t vision_failed[static_cast<std::size_t>(VisionFailure::kCount)];
  std::uint32_t turns_left;
  std::uint32_t turns_right;
  std::uint32_t forwards;
  std::uint32_t steps_stalled;
};

//! Everything one mission needs; each part configures one component.
struct MissionConfig {
  std::uint32_t max_iterations;  //!< 1 .. config::kMaxNavigationIterations
  rangemap::RangeMapStageConfig range_map;
  registration::RegistrationStageConfig registration;
  estimation::FilterConfig filter;
  guidance::GuidanceConfig guidance;
  localisation::LandmarkConfig landmarks;
};

//! The flight defaults for a mission in `mode` starting at `start` with the cameras `left` and
//! `right` (rover frame); the goal is the start until set.
MissionConfig default_mission_config(const camera::Cahvor& left, const camera::Cahvor& right,
                                     Mode mode, const geometry::Pose2& start);

//! The stereo pair's image buffers, filled by the frame grabber.
struct StereoFrame {
  std::uint8_t left[hal::kFrameBytes];
  std::uint8_t right[hal::kFrameBytes];
};

}  // namespace rovernav::navigation
