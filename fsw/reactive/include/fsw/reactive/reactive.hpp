#pragma once
// Reactive obstacle avoidance, for driving with no goal (the paper's section 5.1 was lost from
// its text; this is the design of DESIGN.md). From one range map in the rover frame: fit the
// local ground (least-squares plane, fsw/planning/ground_fit.hpp), call points higher than a
// threshold above it obstacle points, and look at a corridor one rover width wide straight ahead
// up to the danger distance. A free corridor means drive 20 cm; a blocked one means turn 10
// degrees toward the freer side: the side whose nearest obstacle point is farther (within a tie
// band, the side with fewer obstacle points; a full tie turns left).
//
// COMMITMENT. Once it turns, the avoider keeps that direction until the corridor, widened by a
// clear margin on each side, is free: each turn step shows the same rock from a new angle, and
// choosing afresh would swing back toward it (left, right, left ... in place). Boxed in, it keeps
// turning until a way out lies ahead. It keeps the direction for its next block too, until it
// has driven the danger distance: a rock met sooner belongs to the field the turn was leaving,
// and turning back would sweep that field again (a turn each way between two rocks, a drive
// between them).
//
// The range map is read through an adaptor (see ground_fit.hpp): points in the ROVER frame.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fsw/config/config.hpp"
#include "fsw/config/reactive_config.hpp"
#include "fsw/motion/step.hpp"
#include "fsw/planning/ground_fit.hpp"
#include "platform/assert.hpp"

namespace rovernav::reactive {

struct ReactiveConfig {
  planning::GroundFitConfig ground;
  double half_width_m;                 //!< half the corridor width (rover half width + margin)
  double danger_distance_m;            //!< corridor length ahead of the rover
  double obstacle_height_m;            //!< above the ground fit by more than this: obstacle point
  double side_width_m;                 //!< each side window reaches this far beyond the corridor
  double tie_m;                        //!< side clearances closer than this count as equal
  std::uint32_t min_blocking_points;   //!< fewer corridor points than this are noise
  double clear_margin_m;               //!< turning, drive on only when this much wider is free
  std::uint32_t commit_forward_steps;  //!< a turn's direction is kept for this many drives after
};

//! The defaults from fsw/config.
ReactiveConfig default_reactive_config();

//! True when the configuration is usable.
bool reactive_config_valid(const ReactiveConfig& config);

//! One decision and what it was based on.
struct ReactiveDecision {
  motion::StepKind step;
  std::uint32_t points_read;
  std::uint32_t corridor_points;  //!< obstacle points in the corridor
  std::uint32_t margin_points;    //!< obstacle points within the clear margin beside it
  std::uint32_t left_points;      //!< obstacle points ahead with y >= 0 (corridor and window)
  std::uint32_t right_points;     //!< obstacle points ahead with y < 0
  double nearest_m;      //!< nearest corridor obstacle point ahead (danger distance if none)
  double left_clear_m;   //!< nearest obstacle point ahead on the left (danger distance if none)
  double right_clear_m;  //!< nearest obstacle point ahead on the right
  planning::GroundPlane ground;
};

class ReactiveAvoider {
 public:
  ReactiveAvoider() = default;

  //! Validates and stores; false (and unconfigured) on a bad value. Forgets any turn.
  bool configure(const ReactiveConfig& config);
  //! The step for this range map (at most config::kRangeMapCapacityPoints points are read); a
  //! turn commits to its direction until the way ahead is clear (see COMMITMENT).
  template <class RangeMap>
  ReactiveDecision decide(const RangeMap& map) {
    return decide_within(map, config_.danger_distance_m, config_.half_width_m);
  }
  //! As decide(), with the corridor `reach_m` long and `half_width_m` wide instead: go-to-goal's
  //! guard of the next step's own path.
  template <class RangeMap>
  ReactiveDecision decide_within(const RangeMap& map, double reach_m, double half_width_m);
  //! The turn direction it keeps, or kNone (see COMMITMENT).
  motion::StepKind committed_turn() const { return committed_; }

 private:
  void choose(ReactiveDecision* d);

  ReactiveConfig config_{};
  bool configured_ = false;
  motion::StepKind committed_ = motion::StepKind::kNone;
  bool turning_ = false;             // the last step was a turn
  std::uint32_t forward_steps_ = 0;  // drives since the last turn
};

template <class RangeMap>
ReactiveDecision ReactiveAvoider::decide_within(const RangeMap& map, double reach_m,
                                                double half_width_m) {
  RN_ASSERT(configured_ && reach_m > 0.0 && half_width_m > 0.0);
  ReactiveDecision d{};
  const std::size_t n =
      (map.size() < config::kRangeMapCapacityPoints) ? map.size() : config::kRangeMapCapacityPoints;
  d.points_read = static_cast<std::uint32_t>(n);
  planning::GroundFitConfig ground = config_.ground;
  ground.max_points = n;
  d.ground = planning::fit_ground_plane(map, ground);
  d.nearest_m = reach_m;
  d.left_clear_m = reach_m;
  d.right_clear_m = reach_m;
  const double window_m = half_width_m + config_.side_width_m;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f p = map.point(i);
    const double x = static_cast<double>(p.x());
    const double y = static_cast<double>(p.y());
    if (!(x > 0.0) || !(x <= reach_m) || !(std::fabs(y) <= window_m) ||
        !(planning::height_above_m(d.ground, p) > config_.obstacle_height_m)) {
      continue;  // also drops non-finite points
    }
    if (y >= 0.0) {
      ++d.left_points;
      d.left_clear_m = (x < d.left_clear_m) ? x : d.left_clear_m;
    } else {
      ++d.right_points;
      d.right_clear_m = (x < d.right_clear_m) ? x : d.right_clear_m;
    }
    if (std::fabs(y) <= half_width_m) {
      ++d.corridor_points;
      d.nearest_m = (x < d.nearest_m) ? x : d.nearest_m;
    } else if (std::fabs(y) <= half_width_m + config_.clear_margin_m) {
      ++d.margin_points;
    }
  }
  choose(&d);
  return d;
}

}  // namespace rovernav::reactive
