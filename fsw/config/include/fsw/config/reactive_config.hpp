#pragma once
// Defaults of reactive avoidance (the paper's lost section 5.1, designed in DESIGN.md).
#include <cstdint>

#include "fsw/config/config.hpp"

namespace rovernav::config {

constexpr double kReactiveObstacleHeightM = 0.08;  //!< higher above the ground fit: obstacle
//! Half the corridor's width (m): the rover's half width plus a margin, so that a rock passed
//! beside the corridor clears the corners, which sweep hypot(kRoverHalfLengthM, kRoverHalfWidthM)
//! = 0.39 m turning in place, and a rock's outline reaches beyond its points higher than
//! kReactiveObstacleHeightM (chosen with `rovernav-bench --scenario reactive`: no rock contact).
constexpr double kReactiveCorridorHalfWidthM = 0.45;
static_assert(kReactiveCorridorHalfWidthM >= kRoverHalfWidthM, "the corridor holds the rover");
constexpr double kReactiveSideWidthM = 0.50;  //!< width of each side window beside the corridor
constexpr double kReactiveTieM = 0.05;        //!< side clearances closer than this count as equal
//! A rock's outline reaches beyond its obstacle points (those kReactiveObstacleHeightM above the
//! ground): its flank below that height, up to about a third of the radius of a rock 0.3 m in
//! radius, among the larger the rover must avoid.
constexpr double kRockFlankM = 0.10;
//! Go-to-goal's guard of the next forward step, whatever the pose: a corridor from the rover's
//! centre to its front after the step (half length plus the step), as wide as the rover, both
//! grown by a rock's flank. Narrower than the planner's clearances, so that the guard acts only
//! where the step itself would touch a rock.
constexpr double kPathGuardReachM = kRoverHalfLengthM + kForwardStepM + kRockFlankM;
constexpr double kPathGuardHalfWidthM = kRoverHalfWidthM + kRockFlankM;
//! Go-to-goal gives up, stops and says so, when from the path guard's first block the goal has
//! come no nearer by a forward step for this many decisions: two full turns in place in
//! ten-degree steps. The planner's way then runs where the range map shows rock: the pose is too
//! uncertain for the gaps the planner counts on.
constexpr std::uint32_t kNoWayDecisions = 72;
constexpr double kNoWayProgressM = kForwardStepM;  //!< nearer by this much is progress
//! Fewer obstacle points than this in the corridor are noise: the corridor counts as free.
constexpr std::uint32_t kReactiveMinBlockingPoints = 2;
//! Hysteresis (m): once turning away, the rover drives on only when the corridor widened by this
//! on each side is free. A 10-degree turn step moves a point at half the danger distance by
//! 0.5 m * sin(10 deg) = 0.09 m across the corridor's edge: less would let the same rock block
//! again one step later.
constexpr double kReactiveClearMarginM = 0.10;
//! Drives after a turn during which a new block keeps the turn's direction: until the rover has
//! driven the danger distance, the rocks it meets are the field the turn was leaving.
constexpr std::uint32_t kReactiveCommitForwardSteps = 5;
static_assert(kReactiveCommitForwardSteps * kForwardStepM >= kDangerDistanceM - 1e-9,
              "the direction is kept over the danger distance");

}  // namespace rovernav::config
