#include "fsw/reactive/reactive.hpp"

#include "fsw/config/planning_config.hpp"

namespace rovernav::reactive {

ReactiveConfig default_reactive_config() {
  return ReactiveConfig{
      planning::GroundFitConfig{config::kGroundFitRangeM, config::kGroundInlierBandM,
                                config::kGroundFitIterations, config::kRangeMapCapacityPoints},
      config::kReactiveCorridorHalfWidthM,
      config::kDangerDistanceM,
      config::kReactiveObstacleHeightM,
      config::kReactiveSideWidthM,
      config::kReactiveTieM,
      config::kReactiveMinBlockingPoints,
      config::kReactiveClearMarginM,
      config::kReactiveCommitForwardSteps};
}

bool reactive_config_valid(const ReactiveConfig& c) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  return planning::ground_fit_config_valid(c.ground) && positive(c.half_width_m) &&
         positive(c.danger_distance_m) && positive(c.obstacle_height_m) &&
         std::isfinite(c.side_width_m) && c.side_width_m >= 0.0 && std::isfinite(c.tie_m) &&
         c.tie_m >= 0.0 && c.min_blocking_points >= 1U && std::isfinite(c.clear_margin_m) &&
         c.clear_margin_m >= 0.0 && c.clear_margin_m <= c.side_width_m;
}

bool ReactiveAvoider::configure(const ReactiveConfig& config) {
  configured_ = reactive_config_valid(config);
  committed_ = motion::StepKind::kNone;
  turning_ = false;
  forward_steps_ = 0;
  if (configured_) {
    config_ = config;
  }
  return configured_;
}

void ReactiveAvoider::choose(ReactiveDecision* d) {
  const std::uint32_t blocking = d->corridor_points + (turning_ ? d->margin_points : 0U);
  if (blocking < config_.min_blocking_points) {
    d->step = motion::StepKind::kForward;
    turning_ = false;
    if (committed_ != motion::StepKind::kNone && ++forward_steps_ >= config_.commit_forward_steps) {
      committed_ = motion::StepKind::kNone;
    }
    return;
  }
  turning_ = true;
  forward_steps_ = 0;
  if (committed_ != motion::StepKind::kNone) {
    d->step = committed_;
    return;
  }
  const double difference_m = d->left_clear_m - d->right_clear_m;
  if (difference_m > config_.tie_m) {
    d->step = motion::StepKind::kTurnLeft;
  } else if (difference_m < -config_.tie_m) {
    d->step = motion::StepKind::kTurnRight;
  } else if (d->left_points != d->right_points) {
    d->step = (d->left_points < d->right_points) ? motion::StepKind::kTurnLeft
                                                 : motion::StepKind::kTurnRight;
  } else {
    d->step = motion::StepKind::kTurnLeft;  // a full tie: deterministic
  }
  committed_ = d->step;
}

}  // namespace rovernav::reactive
