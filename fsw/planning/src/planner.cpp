#include "fsw/planning/planner.hpp"

#include <cmath>

#include "fsw/planning/obstacle_geometry.hpp"
#include "platform/assert.hpp"

namespace rovernav::planning {

namespace {

bool positive(double value) {
  return std::isfinite(value) && value > 0.0;
}

bool non_negative(double value) {
  return std::isfinite(value) && value >= 0.0;
}

}  // namespace

PlannerConfig default_planner_config() {
  return PlannerConfig{
      config::kGoalRadiusM,      config::kFlowMarginM,         config::kStepClearanceM,
      config::kForwardStepM,     config::kHeadingToleranceRad, config::kStagnationRatio,
      config::kStagnationNudgeM, config::kGuardSearchStepRad,  config::kGuardSearchSteps,
      config::kGuardReleaseM,    config::kGuardReturnSteps,    config::kGuardReturnDistanceM,
      config::kFinalApproachM,   config::kRouteCorridorM,      true};
}

bool Planner::configure(const PlannerConfig& config) {
  configured_ =
      positive(config.goal_radius_m) && non_negative(config.flow_margin_m) &&
      non_negative(config.clearance_m) && positive(config.step_m) &&
      positive(config.heading_tolerance_rad) &&
      config.heading_tolerance_rad <= geometry::kPi / 4.0 && positive(config.stagnation_ratio) &&
      config.stagnation_ratio < 1.0 && positive(config.nudge_m) &&
      positive(config.guard_step_rad) && config.guard_steps >= 1U &&
      config.guard_steps <= config::kGuardSearchSteps &&
      config.guard_step_rad * static_cast<double>(config.guard_steps) <= geometry::kPi + 1e-9 &&
      non_negative(config.release_m) && config.return_steps <= config.guard_steps &&
      non_negative(config.return_m) && non_negative(config.final_approach_m) &&
      non_negative(config.route_corridor_m);
  if (configured_) {
    config_ = config;
  }
  stats_ = PlannerStats{0, 0, 0, 0, 0, 0, 0, 0};
  reset_guard();
  return configured_;
}

bool Planner::set_goal(double x_m, double y_m) {
  if (!std::isfinite(x_m) || !std::isfinite(y_m)) {
    events::raise(kEventGoalRejected, platform::Severity::kWarning);
    return false;
  }
  goal_x_m_ = x_m;
  goal_y_m_ = y_m;
  has_goal_ = true;
  reset_guard();
  return true;
}

bool Planner::set_workspace(const Workspace& w) {
  if (!std::isfinite(w.x_min_m) || !std::isfinite(w.y_min_m) || !std::isfinite(w.x_max_m) ||
      !std::isfinite(w.y_max_m) || !(w.x_min_m < w.x_max_m) || !(w.y_min_m < w.y_max_m)) {
    return false;
  }
  workspace_ = w;
  has_workspace_ = true;
  return true;
}

void Planner::clear_workspace() {
  has_workspace_ = false;
}

double Planner::outside_workspace_m(double x_m, double y_m) const {
  if (!has_workspace_) {
    return 0.0;
  }
  const double c = config_.clearance_m + wall_growth_m_;
  double out = 0.0;
  out = std::fmax(out, workspace_.x_min_m + c - x_m);
  out = std::fmax(out, x_m - (workspace_.x_max_m - c));
  out = std::fmax(out, workspace_.y_min_m + c - y_m);
  out = std::fmax(out, y_m - (workspace_.y_max_m - c));
  return out;
}

void Planner::clear_goal() {
  has_goal_ = false;
  reset_guard();
}

void Planner::reset_guard() {
  guard_engaged_ = false;
  guard_side_ = 0;
  guard_best_hit_m_ = INFINITY;
  guard_release_distance_m_ = 0.0;
  guard_has_heading_ = false;
  guard_flipped_ = false;
  guard_k_ = 0;
}

std::size_t Planner::build_terms(double alpha_rad, const geometry::Pose2* rover) const {
  // With a rover, an obstacle wholly behind it along the free stream (its farthest point ahead is
  // behind the line through the rover across the stream) is left out of the flow: all it adds
  // there is its lee, where the flow is slow and converges on its axis, and the guard still keeps
  // every step out of it.
  const double ex = std::cos(alpha_rad);
  const double ey = std::sin(alpha_rad);
  std::size_t n = 0;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Obstacle o = inflated(obstacles_.grown(i), config_.flow_margin_m);
    const Tilt& tilt = obstacles_.tilt(i);
    if (rover != nullptr && o.x_m * ex + o.y_m * ey + half_extent_along(o, tilt, ex, ey) <
                                rover->x_m * ex + rover->y_m * ey) {
      continue;
    }
    terms_[n] = make_term(o, tilt, 1.0, alpha_rad, Complex(ex, ey));
    ++n;
  }
  return n;
}

Velocity Planner::velocity_at(double x_m, double y_m, double alpha_rad,
                              const geometry::Pose2* rover) const {
  RN_ASSERT(configured_);
  const std::size_t n = build_terms(alpha_rad, config_.drop_obstacles_behind ? rover : nullptr);
  return velocity_of(flow_dwdz(terms_.data(), n, Complex(x_m, y_m), 1.0, alpha_rad));
}

bool Planner::step_clear(double x_m, double y_m, double heading_rad) const {
  RN_ASSERT(configured_);
  return step_clear(reach_from(x_m, y_m), heading_rad);
}

Planner::StepReach Planner::reach_from(double x_m, double y_m) const {
  // A step of step_m ends within step_m of its start, so an obstacle whose bounding circle (its
  // major semi-axis, grown as the step test grows it) is farther than that cannot block it.
  StepReach reach{x_m, y_m, 0U, {}};
  const double grow_m =
      config_.flow_margin_m + config_.clearance_m + config_.step_m + config::kStepReachSlackM;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Obstacle o = obstacles_.grown(i);
    const double dx_m = o.x_m - x_m;
    const double dy_m = o.y_m - y_m;
    const double reach_m = std::fmax(o.a_m, o.b_m) + grow_m;
    if (dx_m * dx_m + dy_m * dy_m <= reach_m * reach_m) {
      reach.index[reach.count] = static_cast<std::uint8_t>(i);
      ++reach.count;
    }
  }
  return reach;
}

bool Planner::obstacle_blocks(std::size_t i, double x0_m, double y0_m, double x1_m,
                              double y1_m) const {
  // The guard works on the obstacles as the flow sees them (grown by the flow margin): inside
  // that margin the flow of a grown obstacle means nothing, so the rover must never get there.
  return step_blocked(inflated(obstacles_.grown(i), config_.flow_margin_m), obstacles_.tilt(i),
                      config_.clearance_m, x0_m, y0_m, x1_m, y1_m);
}

bool Planner::step_clear(const StepReach& reach, double heading_rad) const {
  const double x1_m = reach.x_m + config_.step_m * std::cos(heading_rad);
  const double y1_m = reach.y_m + config_.step_m * std::sin(heading_rad);
  if (step_leaves_workspace(reach.x_m, reach.y_m, x1_m, y1_m)) {
    return false;
  }
  for (std::size_t j = 0; j < reach.count; ++j) {
    if (obstacle_blocks(reach.index[j], reach.x_m, reach.y_m, x1_m, y1_m)) {
      return false;
    }
  }
  return true;
}

bool Planner::segment_clear(double x0_m, double y0_m, double x1_m, double y1_m) const {
  if (step_leaves_workspace(x0_m, y0_m, x1_m, y1_m)) {
    return false;
  }
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    if (obstacle_blocks(i, x0_m, y0_m, x1_m, y1_m)) {
      return false;
    }
  }
  return true;
}

bool Planner::step_leaves_workspace(double x0_m, double y0_m, double x1_m, double y1_m) const {
  // The workspace is convex: a step whose end is inside it (less the clearance) stays inside. A
  // rover already outside (its estimate moved) may only step back toward it.
  const double out1_m = outside_workspace_m(x1_m, y1_m);
  return out1_m > 0.0 && !(out1_m < outside_workspace_m(x0_m, y0_m));
}

bool Planner::workspace_blocks(double x_m, double y_m, double heading_rad) const {
  for (int edge = -1; edge <= 1; ++edge) {
    const double h = heading_rad + edge * config_.heading_tolerance_rad;
    if (step_leaves_workspace(x_m, y_m, x_m + config_.step_m * std::cos(h),
                              y_m + config_.step_m * std::sin(h))) {
      return true;
    }
  }
  return false;
}

bool Planner::cone_clear(const StepReach& reach, double heading_rad) const {
  // The step choice drives whenever the heading is within the tolerance, so every heading of
  // that cone must be safe (its edges and centre; the clearance covers the chords between).
  return step_clear(reach, heading_rad) &&
         step_clear(reach, heading_rad - config_.heading_tolerance_rad) &&
         step_clear(reach, heading_rad + config_.heading_tolerance_rad);
}

bool Planner::set_pose_margin_sigmas(double sigmas) {
  if (!(sigmas >= 0.0) || !(sigmas <= config::kMaxPoseUncertaintySigmas)) {
    return false;
  }
  margin_commanded_ = true;
  commanded_margin_sigmas_ = sigmas;
  return true;
}

PlanResult Planner::plan(const geometry::Pose2& pose, const PoseUncertainty& uncertainty) {
  RN_ASSERT(configured_);
  ++stats_.plans;
  obstacles_.grow_for_uncertainty(uncertainty, pose, pose_margin_sigmas());
  // The workspace's walls are fixed in the world, as a designated obstacle.
  wall_growth_m_ = uncertainty_growth_m(
      std::sqrt(major_variance_m2(uncertainty.xx_m2, uncertainty.xy_m2, uncertainty.yy_m2)),
      pose_margin_sigmas());
  PlanResult r{};
  r.streamline_rad = pose.theta_rad;
  r.heading_rad = pose.theta_rad;
  const StepReach reach = reach_from(pose.x_m, pose.y_m);
  r.forward_clear = step_clear(reach, pose.theta_rad);
  r.aim_x_m = has_goal_ ? goal_x_m_ : pose.x_m;
  r.aim_y_m = has_goal_ ? goal_y_m_ : pose.y_m;
  if (!has_goal_) {
    return r;
  }
  const double dx_m = goal_x_m_ - pose.x_m;
  const double dy_m = goal_y_m_ - pose.y_m;
  r.goal_distance_m = std::hypot(dx_m, dy_m);
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    r.goal_in_obstacle =
        r.goal_in_obstacle ||
        contains(inflated(obstacles_.grown(i), config_.flow_margin_m + config_.clearance_m),
                 obstacles_.tilt(i), goal_x_m_, goal_y_m_);
  }
  if (r.goal_distance_m <= config_.goal_radius_m) {
    r.status = PlanStatus::kGoalReached;
    reset_guard();
    return r;
  }

  // eq. (23): the free stream points from the rover's current estimated position to the goal. The
  // flow sees neither the walls nor the gaps superposed obstacles leave too narrow to pass, and
  // can lead into the pockets they close: when the goal is out of clear line and the workspace is
  // known, the free stream points at the route's farthest point in clear line instead.
  if (has_workspace_ && config_.route_corridor_m > 0.0 &&
      !segment_clear(pose.x_m, pose.y_m, goal_x_m_, goal_y_m_)) {
    const double grow_m =
        config_.flow_margin_m + config_.clearance_m + 0.5 * config_.route_corridor_m;
    if (!route_.build(workspace_, config_.clearance_m + wall_growth_m_, obstacles_, grow_m,
                      goal_x_m_, goal_y_m_)) {
      ++stats_.route_failures;
    } else {
      r.routed = route_aim(pose, &r.aim_x_m, &r.aim_y_m);
      ++(r.routed ? stats_.routed : stats_.route_failures);
    }
    r.uncertainty_closes_route = route_.entry(pose.x_m, pose.y_m) < 0 &&
                                 obstacles_.max_growth_m() > 0.0 &&
                                 route_opens_without_growth(pose);
  }
  const double alpha_rad = std::atan2(r.aim_y_m - pose.y_m, r.aim_x_m - pose.x_m);
  const std::size_t terms = build_terms(alpha_rad, config_.drop_obstacles_behind ? &pose : nullptr);
  const Complex z(pose.x_m, pose.y_m);
  Complex dwdz = flow_dwdz(terms_.data(), terms, z, 1.0, alpha_rad);
  r.speed_ratio = std::abs(dwdz);
  // A stagnation point is where the flow has no direction (|V| ~ 0); for a rover that moves in
  // steps it is also any point whose streamline reverses within one step (the step would jump
  // over the stagnation point and the next one come back). Either way, take the flow a little to
  // the left of the goal direction, which leads off the dividing streamline.
  bool stagnant = r.speed_ratio < config_.stagnation_ratio;
  if (!stagnant) {
    const Complex ahead = z + config_.step_m * std::conj(dwdz) / r.speed_ratio;
    const Complex dwdz_ahead = flow_dwdz(terms_.data(), terms, ahead, 1.0, alpha_rad);
    stagnant = (std::conj(dwdz) * dwdz_ahead).real() < 0.0;
  }
  if (stagnant) {
    r.nudged = true;
    ++stats_.nudges;
    const Complex left = std::polar(config_.nudge_m, alpha_rad + 0.5 * geometry::kPi);
    dwdz = flow_dwdz(terms_.data(), terms, z + left, 1.0, alpha_rad);
    if (std::abs(dwdz) < config_.stagnation_ratio) {
      dwdz = std::conj(std::polar(1.0, alpha_rad + 0.5 * geometry::kPi));
    }
  }
  const Velocity v = velocity_of(dwdz);  // eq. (24)
  r.streamline_rad = std::atan2(v.v, v.u);
  r.heading_rad = r.streamline_rad;
  r.status = PlanStatus::kSteer;

  // Final approach: a near goal in clear line is driven to straight. Near the goal eq. (23) swings
  // the free stream by a large angle per step sideways, and an obstacle just behind the rover can
  // then hold it beside the goal in a limit cycle of the flow. The guard stands down (its best
  // hit point, the leave rule's memory, is kept).
  if (r.goal_distance_m <= config_.final_approach_m && cone_clear(reach, alpha_rad) &&
      segment_clear(pose.x_m, pose.y_m, goal_x_m_, goal_y_m_)) {
    r.final_approach = true;
    r.heading_rad = alpha_rad;
    ++stats_.final_approaches;
    guard_engaged_ = false;
    guard_has_heading_ = false;
    return r;
  }

  if (r.routed) {
    return steer_routed(pose, reach, alpha_rad, r);
  }
  if (guard_engaged_ && r.goal_distance_m < guard_release_distance_m_) {
    guard_engaged_ = false;
  }
  if (!guard_engaged_) {
    // Two signs that the superposition has failed here: the streamline's step enters an
    // obstacle, or the streamline leads away from the goal (for a lone cylinder the flow's
    // component along the free stream is U (1 - r^2 cos 2theta / d^2) >= 0 everywhere outside
    // it; superposed neighbours in tandem double-count their blockage and reverse it between).
    const bool blocked = !cone_clear(reach, r.streamline_rad);
    const bool backward = std::cos(r.streamline_rad - alpha_rad) < 0.0;
    if (!blocked && !backward) {
      return r;  // the paper's planner: steer along the streamline
    }
    if (blocked) {
      // The side nearer to the streamline, the side its tangential part points to; a tie (the
      // head-on approach to a front stagnation point) goes left, deterministically.
      std::size_t left_k = 0;
      std::size_t right_k = 0;
      search_sides(reach, r.streamline_rad, &left_k, &right_k);
      guard_side_ = (left_k != 0 && (right_k == 0 || left_k <= right_k)) ? 1 : -1;
    } else {
      // The side the streamline turns to from the goal direction.
      guard_side_ = (std::sin(r.streamline_rad - alpha_rad) >= 0.0) ? 1 : -1;
    }
    guard_engaged_ = true;
    guard_has_heading_ = false;
    guard_flipped_ = false;
    guard_best_hit_m_ =
        (r.goal_distance_m < guard_best_hit_m_) ? r.goal_distance_m : guard_best_hit_m_;
    guard_release_distance_m_ = guard_best_hit_m_ - config_.release_m;
    ++stats_.guard_engagements;
  }

  // Guarded: head for the goal if that is safe, else turn from the goal direction toward the
  // guard side to the first safe heading (sliding along the obstacle, as a Bug algorithm does),
  // until the goal is release_m nearer than at the best hit point so far. The flow near such a
  // spot can lead straight back into it; the goal distance cannot.
  r.guarded = true;
  ++stats_.guarded;
  // The search runs once round the circle on the guard side, from the goal direction; it starts
  // where the last guarded heading was, turned back toward the goal by return_steps for every
  // return_m the rover has moved since the last turn back (none in place).
  const std::size_t full_circle = 2U * config_.guard_steps;
  std::size_t first_k = 0;
  if (guard_has_heading_) {
    const double moved_m = std::hypot(pose.x_m - guard_from_x_m_, pose.y_m - guard_from_y_m_);
    first_k = guard_k_;
    if (config_.return_m <= 0.0 || moved_m >= config_.return_m) {
      first_k = guard_k_ > config_.return_steps ? guard_k_ - config_.return_steps : 0U;
      guard_from_x_m_ = pose.x_m;
      guard_from_y_m_ = pose.y_m;
    }
  } else {
    guard_from_x_m_ = pose.x_m;
    guard_from_y_m_ = pose.y_m;
  }
  // A follower that hugs the workspace's edge instead of an obstacle would go round the whole
  // workspace: once per engagement it changes sides and starts again from the goal direction.
  if (first_k > 0U && !guard_flipped_ &&
      workspace_blocks(
          pose.x_m, pose.y_m,
          alpha_rad + guard_side_ * static_cast<double>(first_k) * config_.guard_step_rad)) {
    guard_flipped_ = true;
    guard_side_ = -guard_side_;
    first_k = 0U;
    ++stats_.guard_engagements;
  }
  std::size_t k = 0;
  if (!first_clear(reach, alpha_rad, guard_side_, first_k, full_circle - 1U, &k) &&
      !(first_k > 0U && first_clear(reach, alpha_rad, guard_side_, 0U, first_k - 1U, &k))) {
    return boxed_in(pose, guard_side_, r);
  }
  guard_k_ = k;
  guard_has_heading_ = true;
  r.heading_rad = geometry::wrap_angle_rad(alpha_rad + guard_side_ * static_cast<double>(k) *
                                                           config_.guard_step_rad);
  return r;
}

bool Planner::route_opens_without_growth(const geometry::Pose2& pose) {
  // The grid is rebuilt with the obstacles and walls as believed, and the next build with growths
  // rebuilds it again: once when the mission ends on it, but every iteration while the goal is
  // cut off whatever the pose.
  const double grow_m =
      config_.flow_margin_m + config_.clearance_m + 0.5 * config_.route_corridor_m;
  return route_.build(workspace_, config_.clearance_m, obstacles_, grow_m, goal_x_m_, goal_y_m_,
                      false) &&
         route_.entry(pose.x_m, pose.y_m) >= 0;
}

bool Planner::route_aim(const geometry::Pose2& pose, double* x_m, double* y_m) const {
  // Down the route from the rover to the last cell before the first one out of clear line (a
  // route never has more cells than the grid).
  std::int32_t cell = route_.entry(pose.x_m, pose.y_m);
  bool found = false;
  const std::size_t cells = route_.cells_x() * route_.cells_y();
  for (std::size_t i = 0; i < cells && cell >= 0; ++i) {
    const double cx_m = route_.x_m(cell);
    const double cy_m = route_.y_m(cell);
    if (!segment_clear(pose.x_m, pose.y_m, cx_m, cy_m)) {
      break;
    }
    *x_m = cx_m;
    *y_m = cy_m;
    found = true;
    cell = route_.next(cell);
  }
  // An aim within a step of the rover gives the free stream no reliable direction: the goal then.
  if (found && std::hypot(*x_m - pose.x_m, *y_m - pose.y_m) < config_.step_m) {
    *x_m = goal_x_m_;
    *y_m = goal_y_m_;
    found = false;
  }
  return found;
}

PlanResult Planner::steer_routed(const geometry::Pose2& pose, const StepReach& reach,
                                 double alpha_rad, PlanResult r) {
  // The route has chosen the way round, walls included, and its aim is in clear line: the guard's
  // side, memory and leave rule are for a flow that may lead into a pocket, and stand down. Where
  // the streamline is blocked or leads away from the aim, the heading is the safe one nearest the
  // aim's direction (a tie goes left).
  guard_engaged_ = false;
  guard_has_heading_ = false;
  const bool blocked = !cone_clear(reach, r.streamline_rad);
  const bool backward = std::cos(r.streamline_rad - alpha_rad) < 0.0;
  if (!blocked && !backward) {
    return r;  // the paper's planner, aimed at the route
  }
  r.guarded = true;
  ++stats_.guarded;
  if (cone_clear(reach, alpha_rad)) {
    r.heading_rad = alpha_rad;
    return r;
  }
  std::size_t left_k = 0;
  std::size_t right_k = 0;
  search_sides(reach, alpha_rad, &left_k, &right_k);
  if (left_k == 0U && right_k == 0U) {
    return boxed_in(pose, 1, r);
  }
  const bool left = left_k != 0U && (right_k == 0U || left_k <= right_k);
  r.heading_rad = geometry::wrap_angle_rad(
      alpha_rad + (left ? static_cast<double>(left_k) : -static_cast<double>(right_k)) *
                      config_.guard_step_rad);
  return r;
}

PlanResult Planner::boxed_in(const geometry::Pose2& pose, int side, PlanResult r) {
  // Boxed in (only when the map changed under the rover): turn in place and look again.
  ++stats_.no_safe_heading;
  events::raise(kEventNoSafeHeading, platform::Severity::kWarning,
                static_cast<std::int32_t>(std::lround(pose.x_m * 1000.0)),
                static_cast<std::int32_t>(std::lround(pose.y_m * 1000.0)));
  r.status = PlanStatus::kNoSafeHeading;
  r.heading_rad = geometry::wrap_angle_rad(pose.theta_rad + side * 0.5 * geometry::kPi);
  return r;
}

void Planner::search_sides(const StepReach& reach, double heading_rad, std::size_t* left_k,
                           std::size_t* right_k) const {
  *left_k = 0;
  *right_k = 0;
  for (std::size_t k = 1; k <= config_.guard_steps && (*left_k == 0 || *right_k == 0); ++k) {
    const double turn_rad = static_cast<double>(k) * config_.guard_step_rad;
    if (*left_k == 0 && cone_clear(reach, heading_rad + turn_rad)) {
      *left_k = k;
    }
    if (*right_k == 0 && cone_clear(reach, heading_rad - turn_rad)) {
      *right_k = k;
    }
  }
}

bool Planner::first_clear(const StepReach& reach, double from_rad, int side, std::size_t first_k,
                          std::size_t last_k, std::size_t* k) const {
  for (std::size_t i = first_k; i <= last_k; ++i) {
    const double heading_rad = from_rad + side * static_cast<double>(i) * config_.guard_step_rad;
    if (cone_clear(reach, heading_rad)) {
      *k = i;
      return true;
    }
  }
  return false;
}

}  // namespace rovernav::planning
