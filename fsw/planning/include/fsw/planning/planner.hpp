#pragma once
// The potential-flow planner of paper section 5.2: at every navigation iteration it rebuilds the
// flow from the rover's current estimated pose (uniform flow toward the goal, eq. (23), plus every
// obstacle's disturbance, eqs. (19)-(22)) and returns the streamline direction (u, v) at the rover
// (eq. (24)) as the heading to steer to.
//
// Superposing single-obstacle solutions is exact only for one obstacle; near a neighbour an
// obstacle's boundary is no longer a streamline and the flow can point into it. The planner keeps
// the method and adds a guard: the heading it returns is the streamline itself whenever a forward
// step along it (and along every heading within the step choice's tolerance of it) keeps the
// rover centre outside every obstacle; otherwise it turns the heading away from the streamline in
// small steps to the nearest safe one, to one side, and keeps that side while it slides along the
// obstacle until the goal is clearly nearer than where the guard engaged (as a Bug algorithm
// leaves a boundary), so that a spot where the approximate flow points straight into an obstacle
// cannot trap it. Like a boundary follower it remembers its heading: the heading turns back toward
// the goal only as the rover moves on, so it follows the wall of a concave pocket out of it. An
// optional workspace (a pit's walls) bounds the steps the same way obstacles do. Stagnation points
// (|velocity| ~ 0) are resolved by evaluating the flow a little to the left of the goal direction.
// Near the goal, when the straight segment to it is clear, the rover drives straight at it. With a
// workspace and the goal out of clear line, the free stream points not at the goal but at the
// farthest point in clear line of a route (route_grid.hpp: a wavefront over the workspace that
// knows the walls and the gaps too narrow to pass), so the flow goes round the side that leads to
// the goal. Obstacles wholly behind the rover are left out of the flow (only their lee remained).
#include <array>
#include <cstddef>
#include <cstdint>

#include "fsw/config/config.hpp"
#include "fsw/config/planning_config.hpp"
#include "fsw/geometry/pose2.hpp"
#include "fsw/planning/obstacle_map.hpp"
#include "fsw/planning/potential_flow.hpp"
#include "fsw/planning/route_grid.hpp"
#include "fsw/planning/workspace.hpp"

namespace rovernav::planning {

struct PlannerConfig {
  double goal_radius_m;          //!< goal reached within this distance
  double flow_margin_m;          //!< the flow sees obstacles grown by this
  double clearance_m;            //!< forward steps keep the centre this far outside them too
  double step_m;                 //!< length of the forward step the guard checks
  double heading_tolerance_rad;  //!< the step choice drives when the error is within this
  double stagnation_ratio;       //!< |V| / U below this is a stagnation point
  double nudge_m;                //!< stagnation: evaluate the flow this far left of the rover
  double guard_step_rad;         //!< guard search increment
  std::size_t guard_steps;       //!< guard search steps each way (<= config::kGuardSearchSteps)
  double release_m;              //!< guard side kept until the goal is this much nearer
  //! While guarded the heading turns back toward the goal by at most return_steps search steps
  //! per return_m moved (<= guard_steps): the boundary follower's memory.
  std::size_t return_steps;
  double return_m;
  //! A goal nearer than this whose straight segment is clear is driven to straight (0: never).
  double final_approach_m;
  //! With a workspace and the goal out of clear line, the flow aims at the farthest point in
  //! clear line of the route (route_grid.hpp), which keeps out of ways narrower than this (0: the
  //! flow always aims at the goal).
  double route_corridor_m;
  //! Leave obstacles wholly behind the rover (along the free stream) out of the flow: their lee
  //! is slow and converges on their axis, and holds the rover there in a limit cycle.
  bool drop_obstacles_behind;
};

//! The defaults from fsw/config.
PlannerConfig default_planner_config();

//! What plan() found.
enum class PlanStatus : std::uint8_t {
  kNoGoal = 0,         //!< no goal set: nothing to plan (reactive mode's turn)
  kGoalReached = 1,    //!< within goal_radius_m of the goal
  kSteer = 2,          //!< steer to heading_rad
  kNoSafeHeading = 3,  //!< every heading's forward step enters an obstacle: turn in place
};

//! One planning iteration's result.
struct PlanResult {
  PlanStatus status = PlanStatus::kNoGoal;
  double streamline_rad = 0.0;   //!< direction of (u, v) at the rover (after a stagnation nudge)
  double heading_rad = 0.0;      //!< heading to steer to: the streamline unless the guard turned it
  double goal_distance_m = 0.0;  //!< from the rover to the goal
  double speed_ratio = 0.0;      //!< |V| / U at the rover, before any nudge
  bool forward_clear = false;    //!< a forward step from the current pose is safe
  bool nudged = false;           //!< the rover was at a stagnation point
  bool guarded = false;          //!< the guard turned the heading away from the streamline
  bool goal_in_obstacle = false;  //!< the goal lies inside an obstacle grown by margin + clearance
  bool final_approach = false;  //!< the goal is near and its segment clear: heading straight at it
  bool routed = false;          //!< the flow aimed at a point of the route, not at the goal
  //! The route from the rover to the goal is closed by the obstacles' growth for the pose's
  //! uncertainty alone: without it the route would reach the rover. The gaps on the way are
  //! narrower than the pose's uncertainty lets the rover pass safely.
  bool uncertainty_closes_route = false;
  //! Where the free stream pointed (eq. (23)): the goal or a route point (the goal, or the pose
  //! without one, when there was nothing to plan).
  double aim_x_m = 0.0;
  double aim_y_m = 0.0;
};

//! Counters for telemetry.
struct PlannerStats {
  std::uint32_t plans;
  std::uint32_t nudges;
  std::uint32_t guarded;
  std::uint32_t guard_engagements;  //!< times the guard chose a new side
  std::uint32_t no_safe_heading;
  std::uint32_t final_approaches;  //!< iterations that headed straight at a near goal
  std::uint32_t routed;            //!< iterations whose flow aimed at a point of the route
  std::uint32_t route_failures;    //!< the goal was out of clear line and no route reached it
};

class Planner {
 public:
  Planner() = default;

  //! Validates and stores, zeroes the counters; false (and unconfigured) on a bad value.
  bool configure(const PlannerConfig& config);
  //! Sets the goal (world frame); false (event) when not finite.
  bool set_goal(double x_m, double y_m);
  //! Forgets the goal.
  void clear_goal();
  //! Bounds forward steps to a workspace; false (unchanged) unless finite with min < max.
  bool set_workspace(const Workspace& workspace);
  //! Removes the bound.
  void clear_workspace();
  //! True while forward steps are bounded to a workspace.
  bool has_workspace() const { return has_workspace_; }
  //! True while a goal is set.
  bool has_goal() const { return has_goal_; }
  //! The goal, world frame.
  double goal_x_m() const { return goal_x_m_; }
  //! The goal, world frame.
  double goal_y_m() const { return goal_y_m_; }

  //! The obstacle list the flow is built from (commands and range maps add to it).
  ObstacleMap& obstacles() { return obstacles_; }
  //! The obstacle list the flow is built from.
  const ObstacleMap& obstacles() const { return obstacles_; }
  //! The route of the last iteration that needed one (valid() false when it could not be built;
  //! a valid route may still not reach the rover: entry() -1).
  const RouteGrid& route() const { return route_; }

  //! Sets how many standard deviations of the pose's uncertainty plan() grows the obstacles by,
  //! and shrinks the workspace by (default config::kPoseUncertaintySigmas; 0: the paper's
  //! planner, which trusts the pose); false (unchanged) unless within 0 ..
  //! config::kMaxPoseUncertaintySigmas. configure() keeps it.
  bool set_pose_margin_sigmas(double sigmas);
  double pose_margin_sigmas() const {
    return margin_commanded_ ? commanded_margin_sigmas_ : config::kPoseUncertaintySigmas;
  }
  //! One planning iteration from the rover's current estimated pose, with every obstacle grown by
  //! how much nearer the pose's `uncertainty` lets it be (ObstacleMap::grow_for_uncertainty).
  PlanResult plan(const geometry::Pose2& pose, const PoseUncertainty& uncertainty = {});
  //! Flow velocity at (x, y) for a free stream of unit speed toward alpha (plots, tests): with
  //! every obstacle, or, given the rover, without those wholly behind it as plan() builds it.
  Velocity velocity_at(double x_m, double y_m, double alpha_rad,
                       const geometry::Pose2* rover = nullptr) const;
  //! True when a forward step of step_m from (x, y) along heading_rad is safe.
  bool step_clear(double x_m, double y_m, double heading_rad) const;

  //! Counters since configure().
  const PlannerStats& stats() const { return stats_; }
  //! The configuration in use.
  const PlannerConfig& config() const { return config_; }

 private:
  //! The flow's terms (into terms_) and their count; with a rover, without the obstacles wholly
  //! behind it.
  std::size_t build_terms(double alpha_rad, const geometry::Pose2* rover) const;
  //! The obstacles a forward step from (x_m, y_m) can reach (indices into the map); a step's tests
  //! skip the rest.
  struct StepReach {
    double x_m;
    double y_m;
    std::size_t count;
    std::array<std::uint8_t, config::kMaxPlanningObstacles> index;
  };
  static_assert(config::kMaxPlanningObstacles <= 256U, "obstacle indices fit a uint8");
  StepReach reach_from(double x_m, double y_m) const;
  //! True when obstacle i (as the guard sees it) blocks the move (x0, y0) -> (x1, y1).
  bool obstacle_blocks(std::size_t i, double x0_m, double y0_m, double x1_m, double y1_m) const;
  bool step_clear(const StepReach& reach, double heading_rad) const;
  bool cone_clear(const StepReach& reach, double heading_rad) const;
  //! True when the straight move (x0, y0) -> (x1, y1) is safe: a step, or the final approach.
  bool segment_clear(double x0_m, double y0_m, double x1_m, double y1_m) const;
  void search_sides(const StepReach& reach, double heading_rad, std::size_t* left_k,
                    std::size_t* right_k) const;
  bool first_clear(const StepReach& reach, double from_rad, int side, std::size_t first_k,
                   std::size_t last_k, std::size_t* k) const;
  double outside_workspace_m(double x_m, double y_m) const;
  //! True when the step (x0, y0) -> (x1, y1) leaves the workspace (or, outside it, goes no nearer).
  bool step_leaves_workspace(double x0_m, double y0_m, double x1_m, double y1_m) const;
  //! True when a forward step along any heading of the step choice's cone leaves the workspace.
  bool workspace_blocks(double x_m, double y_m, double heading_rad) const;
  //! True when the route, rebuilt without the uncertainty growths, reaches the rover.
  bool route_opens_without_growth(const geometry::Pose2& pose);
  //! The farthest point of the route in clear line (route_ built).
  bool route_aim(const geometry::Pose2& pose, double* x_m, double* y_m) const;
  //! The guard of a routed iteration: the safe heading nearest the route's aim.
  PlanResult steer_routed(const geometry::Pose2& pose, const StepReach& reach, double alpha_rad,
                          PlanResult r);
  //! No heading is safe: turn in place toward side (+1 left) and look again.
  PlanResult boxed_in(const geometry::Pose2& pose, int side, PlanResult r);
  void reset_guard();

  PlannerConfig config_{};
  bool configured_ = false;
  // Zero until commanded, so that the planner stays in .bss (route_grid.hpp).
  bool margin_commanded_ = false;
  double commanded_margin_sigmas_ = 0.0;
  double wall_growth_m_ = 0.0;  // the last plan's: the workspace less this (m)
  bool has_goal_ = false;
  double goal_x_m_ = 0.0;
  double goal_y_m_ = 0.0;
  bool has_workspace_ = false;
  Workspace workspace_{};
  ObstacleMap obstacles_;
  RouteGrid route_;
  mutable std::array<ObstacleTerm, config::kMaxPlanningObstacles> terms_{};
  bool guard_engaged_ = false;
  int guard_side_ = 0;                     // +1 left (counter-clockwise), -1 right
  double guard_best_hit_m_ = 0.0;          // nearest goal distance at which the guard engaged
  double guard_release_distance_m_ = 0.0;  // the flow takes over again nearer than this
  bool guard_has_heading_ = false;         // guard_k_ holds the last guarded heading
  bool guard_flipped_ = false;             // the side changed at the workspace's edge
  std::size_t guard_k_ = 0;                // last guarded heading: goal direction + side * k steps
  double guard_from_x_m_ = 0.0;            // where the heading last turned back toward the goal
  double guard_from_y_m_ = 0.0;
  PlannerStats stats_{0, 0, 0, 0, 0, 0, 0, 0};
};

}  // namespace rovernav::planning
