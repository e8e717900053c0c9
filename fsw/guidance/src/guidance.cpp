#include "fsw/guidance/guidance.hpp"

#include <limits>

#include "fsw/config/reactive_config.hpp"

#include "fsw/planning/range_map_adaptor.hpp"
#include "platform/assert.hpp"

namespace rovernav::guidance {

const char* mode_name(Mode mode) {
  switch (mode) {
    case Mode::kIdle:
      return "idle";
    case Mode::kReactive:
      return "reactive";
    case Mode::kGoToGoal:
      return "go_to_goal";
  }
  return "?";
}

GuidanceConfig default_guidance_config(Mode mode, double goal_x_m, double goal_y_m) {
  GuidanceConfig c{};
  c.mode = mode;
  c.goal_x_m = goal_x_m;
  c.goal_y_m = goal_y_m;
  c.map_obstacles = false;
  c.planner = planning::default_planner_config();
  c.extractor = planning::default_extractor_config();
  c.reactive = reactive::default_reactive_config();
  return c;
}

bool Guidance::connect(const GuidancePorts& ports) {
  if (ports.planner == nullptr || ports.extractor == nullptr || ports.reactive == nullptr) {
    return false;
  }
  ports_ = ports;
  return true;
}

bool Guidance::configure(const GuidanceConfig& config) {
  configured_ = false;
  if (ports_.planner == nullptr || !ports_.planner->configure(config.planner) ||
      !ports_.extractor->configure(config.extractor) ||
      !ports_.reactive->configure(config.reactive)) {
    return false;
  }
  ports_.planner->obstacles().clear();
  ports_.planner->clear_goal();
  ports_.planner->clear_workspace();
  if (config.mode == Mode::kGoToGoal &&
      !ports_.planner->set_goal(config.goal_x_m, config.goal_y_m)) {
    return false;
  }
  config_ = config;
  configured_ = true;
  path_blocks_ = 0;
  uncertainty_stops_ = 0;
  reset_progress();
  return true;
}

void Guidance::reset_progress() {
  best_goal_m_ = std::numeric_limits<double>::infinity();
  decisions_since_progress_ = 0;
  blocks_since_progress_ = 0;
}

bool Guidance::set_pose_margin(double sigmas) {
  return ports_.planner != nullptr && ports_.planner->set_pose_margin_sigmas(sigmas);
}

bool Guidance::set_goal(double x_m, double y_m) {
  if (!configured_ || !ports_.planner->set_goal(x_m, y_m)) {
    return false;
  }
  config_.goal_x_m = x_m;
  config_.goal_y_m = y_m;
  reset_progress();
  return true;
}

bool Guidance::set_mode(Mode mode) {
  if (!configured_ || (mode == Mode::kGoToGoal && !ports_.planner->has_goal())) {
    return false;
  }
  config_.mode = mode;
  reset_progress();
  return true;
}

void Guidance::clear_obstacles() {
  if (configured_) {
    ports_.planner->obstacles().clear();
  }
}

bool Guidance::add_obstacle(const planning::Obstacle& obstacle, const geometry::Pose2& rover) {
  // A command may arrive before any mission configured guidance: refused, not fatal.
  if (!configured_) {
    return false;
  }
  return ports_.planner->obstacles().add_commanded(obstacle, rover) == planning::MapStatus::kAdded;
}

bool Guidance::set_workspace(const planning::Workspace& workspace) {
  if (!configured_) {
    return false;
  }
  return ports_.planner->set_workspace(workspace);
}

void Guidance::perceive(const rangemap::RangeMap& map, const geometry::Pose2& pose,
                        const planning::PoseUncertainty& uncertainty) {
  RN_ASSERT(configured_);
  (void)ports_.extractor->extract(
      map, pose, maps_obstacles() ? &ports_.planner->obstacles() : nullptr, uncertainty);
}

Decision Guidance::decide(const geometry::Pose2& pose, const rangemap::RangeMap* map,
                          const planning::PoseUncertainty& uncertainty) {
  RN_ASSERT(configured_);
  switch (config_.mode) {
    case Mode::kGoToGoal:
      return goal_step(pose, map, uncertainty);
    case Mode::kReactive:
      // Blind, turning in place is the safe move.
      return Decision{
          map != nullptr ? ports_.reactive->decide(*map).step : motion::StepKind::kTurnLeft, false,
          0.0};
    case Mode::kIdle:
      break;
  }
  return Decision{motion::StepKind::kNone, false, 0.0};
}

Decision Guidance::goal_step(const geometry::Pose2& pose, const rangemap::RangeMap* map,
                             const planning::PoseUncertainty& uncertainty) {
  const planning::PlanResult plan = ports_.planner->plan(pose, uncertainty);
  Decision d{motion::StepKind::kNone, false, plan.goal_distance_m};
  if (plan.uncertainty_closes_route && plan.status != planning::PlanStatus::kGoalReached) {
    // The rover no longer knows its pose well enough for the gaps on its way: stop, and the
    // ground decides (a new goal, or a fix of the pose).
    events::raise(kEventPoseTooUncertain, platform::Severity::kWarning,
                  static_cast<std::int32_t>(ports_.planner->obstacles().max_growth_m() * 1000.0),
                  static_cast<std::int32_t>(plan.goal_distance_m * 1000.0));
    ++uncertainty_stops_;
    reset_progress();
    return d;
  }
  switch (plan.status) {
    case planning::PlanStatus::kGoalReached:
      d.goal_reached = true;
      break;
    case planning::PlanStatus::kSteer:
      d.step = motion::choose_step(pose.theta_rad, plan.heading_rad, plan.forward_clear,
                                   config_.planner.heading_tolerance_rad);
      break;
    case planning::PlanStatus::kNoSafeHeading:
      d.step = motion::StepKind::kTurnLeft;  // every forward step is blocked: turn in place
      break;
    case planning::PlanStatus::kNoGoal:
      break;
  }
  if (plan.goal_distance_m < best_goal_m_ - config::kNoWayProgressM) {
    best_goal_m_ = plan.goal_distance_m;
    decisions_since_progress_ = 0;
    blocks_since_progress_ = 0;
  } else if (blocks_since_progress_ > 0U) {
    ++decisions_since_progress_;  // counted from the guard's first block
  }
  if (decisions_since_progress_ >= config::kNoWayDecisions && !d.goal_reached) {
    events::raise(kEventNoWayThrough, platform::Severity::kWarning,
                  static_cast<std::int32_t>(blocks_since_progress_),
                  static_cast<std::int32_t>(plan.goal_distance_m * 1000.0));
    reset_progress();
    d.step = motion::StepKind::kNone;  // stop: the mission ends, and the ground decides
    return d;
  }
  reactive::ReactiveAvoider& guard = *ports_.reactive;
  const bool turning = guard.committed_turn() != motion::StepKind::kNone;
  if (map == nullptr || d.goal_reached || d.step == motion::StepKind::kNone ||
      !(d.step == motion::StepKind::kForward || turning)) {
    return d;
  }
  const reactive::ReactiveDecision path =
      guard.decide_within(*map, config::kPathGuardReachM, config::kPathGuardHalfWidthM);
  if (path.step != motion::StepKind::kForward) {
    d.step = path.step;
    ++path_blocks_;
    ++blocks_since_progress_;
    events::raise(kEventPathBlocked, platform::Severity::kInfo, static_cast<std::int32_t>(d.step),
                  static_cast<std::int32_t>(path.corridor_points));
  } else if (turning && plan.forward_clear) {
    d.step = motion::StepKind::kForward;  // the way it turned to is clear: keep to it
  }
  return d;
}

bool Guidance::self_check() {
  configured_ = false;
  if (ports_.planner == nullptr || !ports_.planner->configure(planning::default_planner_config()) ||
      !ports_.extractor->configure(planning::default_extractor_config()) ||
      !ports_.reactive->configure(reactive::default_reactive_config())) {
    return false;
  }
  const planning::EmptyRangeMap none;
  const geometry::Pose2 origin{0.0, 0.0, 0.0};
  ports_.planner->obstacles().clear();
  (void)ports_.extractor->extract(none, origin, &ports_.planner->obstacles());
  const bool ok = ports_.planner->set_goal(1.0, 0.0) &&
                  ports_.planner->plan(origin).status == planning::PlanStatus::kSteer &&
                  ports_.reactive->decide(none).step == motion::StepKind::kForward;
  ports_.planner->clear_goal();
  return ok;
}

}  // namespace rovernav::guidance
