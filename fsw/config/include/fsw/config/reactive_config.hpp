#pragma once
// Defaults of reactive avoidance (the paper's lost section 5.1, designed in DESIGN.md).
#include <cstdint>

#include "fsw/config/config.hpp"

namespace rovernav::config {

constexpr double kReactiveObstacleHeightM = 0.08;  //!< higher above the ground fit: obstacle
//! Half the corridor's width: the rover's half width plus a margin, so that a rock passed beside
//! the corridor stays clear of the corners when the rover later turns in place (they sweep
//! hypot(kRoverHalfLengthM, kRoverHalfWidthM) = 0.39 m). Bench, reactive trial, seeds 1-10, one
//! simulator slip setting: 15 rock contacts with the bare half width (0.25 m), none with 0.35 m.
constexpr double kReactiveCorridorHalfWidthM = 0.35;
static_assert(kReactiveCorridorHalfWidthM >= kRoverHalfWidthM, "the corridor holds the rover");
constexpr double kReactiveSideWidthM = 0.50;  //!< width of each side window beside the corridor
constexpr double kReactiveTieM = 0.05;        //!< side clearances closer than this count as equal
//! Fewer obstacle points than this in the corridor are noise: the corridor counts as free.
constexpr std::uint32_t kReactiveMinBlockingPoints = 2;

}  // namespace rovernav::config
