#pragma once
// The navigation executive: one stop-look-think-move iteration after another (DESIGN.md):
//   acquire a stereo pair -> range map (section 2.1) -> register it against the reference map
//   (section 2.2) -> Kalman filter update (section 3) -> plan (section 5.2, or reactive
//   avoidance) -> start the bang-bang step -> when the step executor (a tick task) reports it
//   done, propagate the filter with the step's wheel rotations.
// It is the scheduler's background job: every step() does one stage and returns; the tick work
// (the step executor's motor control) preempts it on the board.
//
// Vision: the reference range map is the one the last used vision motion ended on (or the first
// map). After a vision failure or a rejection by the filter's gate, the filter carries on by dead
// reckoning; a map too thin to register leaves the reference as it is (the next map measures both
// steps), while a failed or rejected registration replaces the reference by the latest map once
// it is config::kMaxReferenceAgeIterations old (at once, with the flight value 1). The failures
// are counted and raised as events.
//
// Landmarks (go-to-goal and reactive roam, beyond the paper): rocks added with add_landmark() are
// looked for among the obstacle clusters of each range map (landmarks.hpp) and fused by the filter
// after the vision update; a fix makes the latest map the vision reference, taken at the fixed
// pose. Rows of rocks and wall faces added with add_line_landmark() are looked for among the same
// clusters and fused as lines.
#include <cstdint>

#include "fsw/camera/cahvor.hpp"
#include "fsw/config/config.hpp"
#include "fsw/config/navigation_config.hpp"
#include "fsw/estimation/estimator.hpp"
#include "fsw/events/events.hpp"
#include "fsw/geometry/pose2.hpp"
#include "fsw/motion/step.hpp"
#include "fsw/navigation/landmarks.hpp"
#include "fsw/planning/obstacle_extractor.hpp"
#include "fsw/planning/planner.hpp"
#include "fsw/rangemap/camera_rig.hpp"
#include "fsw/rangemap/generator.hpp"
#include "fsw/rangemap/range_map.hpp"
#include "fsw/reactive/reactive.hpp"
#include "fsw/registration/icp.hpp"
#include "fsw/registration/self_check.hpp"
#include "fsw/sched/scheduler.hpp"
#include "hal/frame_grabber.hpp"

namespace rovernav::navigation {

//! What the rover is doing.
enum class Mode : std::uint8_t {
  kIdle = 0,      //!< nothing: step() has no work
  kReactive = 1,  //!< roam, avoiding what the range map shows (no goal)
  kGoToGoal = 2,  //!< potential-flow path to the goal around the obstacles
};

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

//! Short lower-case names ("used", "thin_map", "reactive").
const char* vision_status_name(VisionStatus status);
const char* vision_failure_name(VisionFailure failure);
const char* mode_name(Mode mode);

//! Event ids.
enum EventId : std::uint16_t {
  kEventIteration = events::kNavigationBase + 1,       //!< arg0 iteration, arg1 VisionStatus
  kEventVisionFailed = events::kNavigationBase + 2,    //!< arg0 VisionFailure, arg1 iteration
  kEventGoalReached = events::kNavigationBase + 3,     //!< arg0 iteration, arg1 distance in mm
  kEventMissionEnded = events::kNavigationBase + 4,    //!< arg0 iterations, arg1 goal reached
  kEventStepNotStarted = events::kNavigationBase + 5,  //!< arg0 StepKind, arg1 iteration
  //! The filter, found lost on a wall two maps in a row agreed on (lost_wall_confirmed), fixed
  //! its pose on it: arg0 iteration, arg1 the heading's correction in mrad.
  kEventRelocalised = events::kNavigationBase + 6,
  //! A map showed the filter lost on a wall (find_lost_wall): arg0 iteration, arg1 how far the
  //! filter places the cluster from the wall in mm.
  kEventLostWallSeen = events::kNavigationBase + 7,
};

//! Telemetry of one iteration, taken after the filter update while the rover stands still.
struct IterationRecord {
  std::uint32_t iteration;  //!< from 0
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
  std::uint32_t icp_iterations;
  double icp_matched_fraction;
  double icp_mu_m;
  std::uint32_t icp_matches;    //!< pairs of the registration's last iteration
  double vision_noise_scale;    //!< the scale on R given to the filter (1 when none was fused)
  std::uint8_t landmark_fixes;  //!< designated rocks, rows and walls fused this iteration
  bool relocalised;             //!< a lost filter fixed its pose on a wall (counted above)
  motion::StepKind step;        //!< the step chosen after this record (kNone at the end)
  std::uint64_t stage_ns[4];    //!< range map, registration, filter, planning
};

//! Counts since configure().
struct ExecutiveStats {
  std::uint32_t iterations;
  std::uint32_t vision_used;
  std::uint32_t vision_rejected;
  std::uint32_t vision_failed[static_cast<std::size_t>(VisionFailure::kCount)];
  std::uint32_t turns_left;
  std::uint32_t turns_right;
  std::uint32_t forwards;
  std::uint32_t steps_stalled;
  std::uint32_t landmark_fixes;         //!< sightings fused
  std::uint32_t landmark_rejected;      //!< sightings the filter's gate refused
  std::uint32_t landmark_inconsistent;  //!< sightings whose distances to others did not fit
  std::uint32_t landmark_lone_far;      //!< lone sightings too far from where expected
  std::uint32_t landmark_lone_unseen;   //!< lone sightings of a rock expected outside the view
  std::uint32_t line_fixes;             //!< line (row, wall) sightings fused, headings included
  std::uint32_t line_rejected;          //!< line sightings the filter's gate refused
  std::uint32_t lost_wall_maps;         //!< maps that showed the filter lost on a wall
  std::uint32_t relocalisations;        //!< fixes on a wall two such maps in a row confirmed
                                        //!< (each 1 or 2 in line_fixes: heading and point)
};

//! The points of a range map nearer than a range, read through the nanoflann-style adaptor
//! (size(), point(i)) without copying them: registration uses only the points whose range
//! error is small (stereo range error grows with the square of range).
class NearPoints {
 public:
  //! Indexes the points of `map` within `max_range_m` of the rover-frame origin.
  void select(const rangemap::RangeMap& map, double max_range_m);
  std::size_t size() const { return count_; }
  Eigen::Vector3f point(std::size_t i) const { return map_->point(index_[i]); }

 private:
  const rangemap::RangeMap* map_ = nullptr;
  std::size_t count_ = 0;
  std::uint16_t index_[config::kRangeMapCapacityPoints] = {};
};
static_assert(config::kRangeMapCapacityPoints <= 65536U, "NearPoints indexes with uint16");

//! The scale on R for a registration with `matches` pairs: (reference_matches / matches)^2 within
//! config::kVisionNoiseScaleMin..Max; 1 when reference_matches (or matches) is 0.
double vision_noise_scale(std::uint32_t reference_matches, std::uint32_t matches);

//! Everything one mission needs.
struct ExecutiveConfig {
  hal::FrameGrabber* grabber;
  motion::StepExecutor* motion;  //!< configured by the board; the scheduler runs it every tick
  camera::Cahvor left_camera;    //!< rover frame
  camera::Cahvor right_camera;
  Mode mode;
  double goal_x_m;  //!< world frame (go-to-goal)
  double goal_y_m;
  std::uint32_t max_iterations;  //!< 1 .. config::kMaxNavigationIterations
  std::uint8_t level_px;         //!< requested range-map level: 16, 8, 4, 2 or 1
  double danger_distance_m;      //!< range-map points nearer than this are refined to level_px
  bool map_obstacles;            //!< go-to-goal: add obstacles found in the range maps
  std::uint32_t min_map_points;  //!< thinner maps are not registered
  double registration_range_m;   //!< only points nearer than this are registered
  double max_registration_mu_m;  //!< a registration whose pairs lie farther apart failed
  //! Sparse maps register worse: with N matched pairs the filter takes R times (N_ref / N)^2,
  //! clamped to config::kVisionNoiseScaleMin..Max, where N_ref is this (0: R as configured).
  std::uint32_t vision_noise_reference_matches;
  estimation::FilterConfig filter;
  registration::Config icp;
  planning::PlannerConfig planner;
  planning::ExtractorConfig extractor;
  reactive::ReactiveConfig reactive;
  LandmarkConfig landmarks;
};

//! The flight defaults for a mission in `mode` starting at `start`.
ExecutiveConfig default_executive_config(hal::FrameGrabber* grabber, motion::StepExecutor* motion,
                                         const camera::Cahvor& left, const camera::Cahvor& right,
                                         Mode mode, const geometry::Pose2& start);

class Executive final : public sched::BackgroundJob {
 public:
  Executive() = default;
  Executive(const Executive&) = delete;
  Executive& operator=(const Executive&) = delete;

  //! Validates and applies a mission; resets every component and counter. False (nothing runs)
  //! when any part is refused.
  bool configure(const ExecutiveConfig& config);

  //! Built-in test at boot, before configure(): runs every component's self-check on the
  //! executive's own instances (camera pair, range map on a synthetic pair, registration,
  //! filter, planning and reactive avoidance). Leaves the executive unconfigured.
  bool self_check(const camera::Cahvor& left, const camera::Cahvor& right);

  //! Adds a user-designated obstacle (world frame); false when it is invalid or the list is full.
  bool add_obstacle(const planning::Obstacle& obstacle);
  //! Adds a designated rock as a landmark; false when it is invalid or the list
  //! (config::kMaxLandmarks) is full. Call after configure().
  bool add_landmark(const Landmark& landmark);
  //! Adds a designated row of rocks or wall face as a line landmark; false when it is invalid or
  //! the list (config::kMaxLineLandmarks) is full. Call after configure().
  bool add_line_landmark(const LineLandmark& line);
  //! Bounds the go-to-goal steps to a workspace (e.g. a pit's walls less the radius the footprint
  //! sweeps turning in place); false when the rectangle is not valid. Call after configure().
  bool set_workspace(const planning::Workspace& workspace);

  //! One stage of the iteration; true while there is more to do before the next tick, false
  //! while waiting for the step executor, and once the mission has ended.
  bool step() override;

  //! True once the iteration bound or the goal ended the mission (or in idle mode).
  bool finished() const { return stage_ == Stage::kFinished; }
  bool goal_reached() const { return goal_reached_; }
  //! Iterations recorded so far; last_record() is the newest.
  std::uint32_t records() const { return records_; }
  const IterationRecord& last_record() const { return record_; }
  const ExecutiveStats& stats() const { return stats_; }
  const estimation::Estimator& estimator() const { return estimator_; }
  const planning::Planner& planner() const { return planner_; }
  //! The range map of the latest iteration (empty when it failed).
  const rangemap::RangeMap& latest_map() const { return maps_[latest_]; }
  //! Bytes of static storage one executive takes.
  static constexpr std::size_t static_bytes() { return sizeof(Executive); }

 private:
  enum class Stage : std::uint8_t {
    kAcquire,
    kRangeMap,
    kRegister,
    kPlan,
    kMoving,
    kFinished,
  };

  void acquire();
  void make_range_map();
  void register_and_update();
  void plan_and_move();
  void finish_step();
  void fail_vision(VisionFailure failure);
  void adopt_latest_map_as_reference();
  void take_reference();
  void keep_or_renew_reference();
  motion::StepKind choose_goal_step();
  void fuse_landmarks();
  std::uint32_t fuse_lines();
  //! When no line was sighted: the fix on a wall the filter has lost (find_lost_wall), once two
  //! maps in a row agree on it (lost_wall_confirmed); 1 fused.
  std::uint32_t relocalise_on_a_wall();
  bool refix_due(bool fixed_before, const geometry::Pose2& last_fix) const;
  void end_mission();

  ExecutiveConfig config_{};
  bool configured_ = false;
  Stage stage_ = Stage::kFinished;
  std::uint32_t iteration_ = 0;
  std::uint32_t records_ = 0;
  bool goal_reached_ = false;
  bool have_map_ = false;        // this iteration produced a usable map in maps_[latest_]
  bool have_reference_ = false;  // maps_[reference_] is the reference map
  std::uint8_t latest_ = 0;
  std::uint8_t reference_ = 0;
  std::uint32_t reference_iteration_ = 0;
  IterationRecord record_{};
  ExecutiveStats stats_{};
  Landmark landmarks_[config::kMaxLandmarks] = {};
  geometry::Pose2 last_fix_pose_[config::kMaxLandmarks] = {};
  bool fixed_before_[config::kMaxLandmarks] = {};
  std::size_t landmark_count_ = 0;
  LineLandmark lines_[config::kMaxLineLandmarks] = {};
  geometry::Pose2 last_line_fix_pose_[config::kMaxLineLandmarks] = {};
  bool line_fixed_before_[config::kMaxLineLandmarks] = {};
  std::size_t line_count_ = 0;
  LostWallTrack lost_track_{};  // the last map that showed the filter lost on a wall

  std::uint8_t left_image_[hal::kFrameBytes] = {};
  std::uint8_t right_image_[hal::kFrameBytes] = {};
  rangemap::CameraRig rig_;
  rangemap::FlightRangeMapGenerator generator_;
  rangemap::FlightRangeMap maps_[2];
  NearPoints near_[2];  // the registered points of maps_[i]
  registration::RangeMapIcp icp_;
  estimation::Estimator estimator_;
  planning::Planner planner_;
  planning::ObstacleExtractor extractor_;
  reactive::ReactiveAvoider reactive_;
};

}  // namespace rovernav::navigation
