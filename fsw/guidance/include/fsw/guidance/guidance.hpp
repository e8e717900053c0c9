#pragma once
// Guidance: where the next step goes. In go-to-goal the potential-flow planner (paper section
// 5.2) steers from the filtered pose around the designated obstacles and those the range maps
// show; in the reactive roam the avoider (section 5.1) turns away from what the latest range map
// shows. In go-to-goal the avoider also guards the next forward step's own path in the latest
// map, in the rover frame, so that a pose error cannot drive the rover into a rock it sees: a
// blocked path turns the rover (committed, as in the roam) and, once clear, it drives that way
// while the avoider keeps the turn's direction (the danger distance) and the planner finds the
// step safe, before the planner steers again. The planner, the obstacle extractor and the
// avoider are the topology's instances.
#include <cstddef>
#include <cstdint>

#include "fsw/geometry/pose2.hpp"
#include "fsw/motion/step.hpp"
#include "fsw/planning/obstacle_extractor.hpp"
#include "fsw/planning/planner.hpp"
#include "fsw/rangemap/range_map.hpp"
#include "fsw/reactive/reactive.hpp"

namespace rovernav::guidance {

//! Event ids of guidance.
enum EventId : std::uint16_t {
  //! The latest range map shows a rock in the next forward step's path (rover frame, whatever the
  //! pose): the step turns instead. arg0 the step taken, arg1 obstacle points in the path.
  kEventPathBlocked = events::kGuidanceBase + 1,
  //! Go-to-goal gave up (config::kNoWayDecisions): the guard blocked and the goal came no nearer.
  //! The mission ends. arg0 the guard's blocks since the last progress, arg1 the goal distance
  //! (mm).
  kEventNoWayThrough = events::kGuidanceBase + 2,
  //! Go-to-goal stopped: the obstacles grown for the pose's uncertainty close every way to the
  //! goal that their believed positions leave open. The mission ends. arg0 the largest growth
  //! (mm), arg1 the goal distance (mm).
  kEventPoseTooUncertain = events::kGuidanceBase + 3,
};

//! What the rover is doing.
enum class Mode : std::uint8_t {
  kIdle = 0,      //!< nothing: the sequencer has no work
  kReactive = 1,  //!< roam, avoiding what the range map shows (no goal)
  kGoToGoal = 2,  //!< potential-flow path to the goal around the obstacles
};

//! "idle", "reactive" or "go_to_goal".
const char* mode_name(Mode mode);

//! A mission's guidance.
struct GuidanceConfig {
  Mode mode;
  double goal_x_m;  //!< world frame (go-to-goal)
  double goal_y_m;
  bool map_obstacles;  //!< go-to-goal: add the obstacles found in the range maps
  planning::PlannerConfig planner;
  planning::ExtractorConfig extractor;
  reactive::ReactiveConfig reactive;
};

//! The flight defaults for `mode` with the goal at (goal_x_m, goal_y_m).
GuidanceConfig default_guidance_config(Mode mode, double goal_x_m, double goal_y_m);

//! The instances guidance works with (the topology's).
struct GuidancePorts {
  planning::Planner* planner;
  planning::ObstacleExtractor* extractor;
  reactive::ReactiveAvoider* reactive;
};

//! The next step and what the planner said of the goal.
struct Decision {
  motion::StepKind step;  //!< kNone: nothing more to do
  bool goal_reached;
  double goal_distance_m;  //!< go-to-goal only
};

class Guidance {
 public:
  Guidance() = default;
  Guidance(const Guidance&) = delete;
  Guidance& operator=(const Guidance&) = delete;

  //! Stores the instances; false when one is missing.
  bool connect(const GuidancePorts& ports);
  //! Validates and applies a mission: the planner, extractor and avoider configured, the
  //! obstacle list and the workspace emptied, the goal set in go-to-goal.
  bool configure(const GuidanceConfig& config);
  //! Adds a user-designated obstacle (world frame) seen from `rover`; false when it is invalid,
  //! the list is full or guidance is unconfigured.
  bool add_obstacle(const planning::Obstacle& obstacle, const geometry::Pose2& rover);
  //! Bounds the go-to-goal steps to a workspace; false when the rectangle is not valid.
  bool set_workspace(const planning::Workspace& workspace);
  //! Sets how many standard deviations of the pose's uncertainty the planner grows obstacles by
  //! and shrinks the workspace by (kept across missions); false (unchanged) unless within 0 ..
  //! config::kMaxPoseUncertaintySigmas and connected.
  bool set_pose_margin(double sigmas);
  //! Sets the go-to-goal goal (world); false (nothing changes) when invalid or unconfigured.
  bool set_goal(double x_m, double y_m);
  //! Changes the mode; go-to-goal needs a goal. False (nothing changes) when refused.
  bool set_mode(Mode mode);
  Mode mode() const { return config_.mode; }
  //! Forgets every obstacle the planner holds (designated and mapped).
  void clear_obstacles();
  //! The obstacles the planner holds (world frame).
  const planning::ObstacleMap& obstacles() const { return ports_.planner->obstacles(); }

  //! True when the range maps' obstacles go into the planner's list.
  bool maps_obstacles() const { return config_.mode == Mode::kGoToGoal && config_.map_obstacles; }
  //! Finds the obstacle clusters of `map` seen from `pose` (world) with the pose's `uncertainty`,
  //! adding them to the planner's list when maps_obstacles().
  void perceive(const rangemap::RangeMap& map, const geometry::Pose2& pose,
                const planning::PoseUncertainty& uncertainty = {});
  //! The clusters of the last perceive() in the rover frame (cluster_count() of them).
  const planning::ClusterShape* clusters() const { return ports_.extractor->found_shapes(); }
  std::size_t cluster_count() const { return ports_.extractor->found(); }
  //! The step from `pose`; `map` is the latest range map, null when the iteration has none. In
  //! go-to-goal the planner grows every obstacle for the pose's `uncertainty`.
  Decision decide(const geometry::Pose2& pose, const rangemap::RangeMap* map,
                  const planning::PoseUncertainty& uncertainty = {});
  //! Built-in test of the planner, extractor and avoider; leaves guidance unconfigured.
  bool self_check();

  const planning::Planner& planner() const { return *ports_.planner; }
  //! Forward steps the path guard turned into turns since configure().
  std::uint32_t path_blocks() const { return path_blocks_; }
  //! Go-to-goal stops because the pose's uncertainty closed the way (kEventPoseTooUncertain)
  //! since configure().
  std::uint32_t uncertainty_stops() const { return uncertainty_stops_; }

 private:
  Decision goal_step(const geometry::Pose2& pose, const rangemap::RangeMap* map,
                     const planning::PoseUncertainty& uncertainty);

  GuidancePorts ports_{};
  GuidanceConfig config_{};
  bool configured_ = false;
  std::uint32_t path_blocks_ = 0;
  std::uint32_t uncertainty_stops_ = 0;
  // Progress toward the goal (config::kNoWayDecisions): the nearest goal distance so far, the
  // decisions since it came a step nearer, and the guard's blocks since then.
  double best_goal_m_ = 0.0;
  std::uint32_t decisions_since_progress_ = 0;
  std::uint32_t blocks_since_progress_ = 0;
  void reset_progress();
};

}  // namespace rovernav::guidance
