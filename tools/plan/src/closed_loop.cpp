#include "tools/plan/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fsw/config/config.hpp"

namespace rovernav::tools::plan {

bool move_enters(const planning::Obstacle& o, double x0_m, double y0_m, double x1_m, double y1_m) {
  // Into the obstacle's frame, scaled so that the obstacle is the unit disc; the move stays a
  // straight segment there, and |p(t)|^2 is a quadratic in t whose minimum over [0, 1] decides.
  const double c = std::cos(o.tilt_rad);
  const double s = std::sin(o.tilt_rad);
  auto to_unit = [&](double x, double y, double* u, double* v) {
    const double dx = x - o.x_m;
    const double dy = y - o.y_m;
    *u = (c * dx + s * dy) / o.a_m;
    *v = (-s * dx + c * dy) / o.b_m;
  };
  double u0, v0, u1, v1;
  to_unit(x0_m, y0_m, &u0, &v0);
  to_unit(x1_m, y1_m, &u1, &v1);
  const double du = u1 - u0;
  const double dv = v1 - v0;
  const double dd = du * du + dv * dv;
  const double t = (dd > 0.0) ? std::clamp(-(u0 * du + v0 * dv) / dd, 0.0, 1.0) : 0.0;
  const double u = u0 + t * du;
  const double v = v0 + t * dv;
  return u * u + v * v < 1.0;
}

geometry::Pose2 apply_step(const geometry::Pose2& pose, motion::StepKind step) {
  geometry::Pose2 next = pose;
  switch (step) {
    case motion::StepKind::kTurnLeft:
      next.theta_rad = geometry::wrap_angle_rad(pose.theta_rad + config::kTurnStepRad);
      break;
    case motion::StepKind::kTurnRight:
      next.theta_rad = geometry::wrap_angle_rad(pose.theta_rad - config::kTurnStepRad);
      break;
    case motion::StepKind::kForward:
      next.x_m += config::kForwardStepM * std::cos(pose.theta_rad);
      next.y_m += config::kForwardStepM * std::sin(pose.theta_rad);
      break;
    case motion::StepKind::kNone:
      break;
  }
  return next;
}

LoopResult run_closed_loop(const std::vector<planning::Obstacle>& obstacles,
                           const geometry::Pose2& start, double goal_x_m, double goal_y_m,
                           const LoopOptions& options) {
  LoopResult result;
  result.straight_line_m = std::hypot(goal_x_m - start.x_m, goal_y_m - start.y_m);
  result.rows.push_back(PathRow{0, start, motion::StepKind::kNone});
  // The planner is large only because of its fixed obstacle capacity; static keeps it off the
  // stack of a host tool as on the board.
  static planning::Planner planner;
  if (!planner.configure(options.planner) || !planner.set_goal(goal_x_m, goal_y_m)) {
    result.end = LoopEnd::kRejected;
    result.reason = "the planner rejected its configuration or the goal";
    return result;
  }
  planner.obstacles().clear();
  planner.clear_workspace();
  if (options.bounded && !planner.set_workspace(options.workspace)) {
    result.end = LoopEnd::kRejected;
    result.reason = "the planner rejected the workspace";
    return result;
  }
  for (const planning::Obstacle& o : obstacles) {
    if (planner.obstacles().add_commanded(o, start) != planning::MapStatus::kAdded) {
      result.end = LoopEnd::kRejected;
      result.reason = "the planner rejected an obstacle (invalid, or more than its capacity)";
      return result;
    }
  }

  geometry::Pose2 pose = start;
  result.closest_distance_m = result.straight_line_m;
  for (int step = 1;; ++step) {
    const planning::PlanResult plan = planner.plan(pose);
    result.closest_distance_m = std::min(result.closest_distance_m, plan.goal_distance_m);
    if (plan.status == planning::PlanStatus::kGoalReached) {
      result.end = LoopEnd::kReached;
      char line[160];
      std::snprintf(line, sizeof line, "reached the goal (within %.2f m) after %d steps",
                    options.planner.goal_radius_m, step - 1);
      result.reason = line;
      break;
    }
    if (step > options.max_steps) {
      result.end = LoopEnd::kStepLimit;
      char line[200];
      std::snprintf(line, sizeof line,
                    "step limit of %d reached %.2f m from the goal (closest approach %.2f m)",
                    options.max_steps, plan.goal_distance_m, result.closest_distance_m);
      result.reason = line;
      break;
    }
    const motion::StepKind kind =
        motion::choose_step(pose.theta_rad, plan.heading_rad, plan.forward_clear,
                            options.planner.heading_tolerance_rad);
    const geometry::Pose2 next = apply_step(pose, kind);
    if (kind == motion::StepKind::kForward) {
      ++result.forwards;
      result.path_length_m += config::kForwardStepM;
      for (std::size_t i = 0; i < obstacles.size(); ++i) {
        if (move_enters(obstacles[i], pose.x_m, pose.y_m, next.x_m, next.y_m)) {
          result.entered_obstacle = static_cast<int>(i);
        }
      }
    } else if (kind == motion::StepKind::kTurnLeft) {
      ++result.left_turns;
    } else {
      ++result.right_turns;
    }
    pose = next;
    result.rows.push_back(PathRow{step, pose, kind});
    if (result.entered_obstacle >= 0) {
      result.end = LoopEnd::kEnteredObstacle;
      char line[160];
      std::snprintf(line, sizeof line, "step %d entered obstacle %d (a planner defect)", step,
                    result.entered_obstacle + 1);
      result.reason = line;
      break;
    }
  }
  result.final_distance_m =
      std::hypot(goal_x_m - result.rows.back().pose.x_m, goal_y_m - result.rows.back().pose.y_m);
  result.stats = planner.stats();
  return result;
}

}  // namespace rovernav::tools::plan
