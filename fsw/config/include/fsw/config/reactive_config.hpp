#pragma once
// Defaults of reactive avoidance (the paper's lost section 5.1, designed in DESIGN.md).
#include <cstdint>

#include "fsw/config/config.hpp"

namespace rovernav::config {

constexpr double kReactiveObstacleHeightM = 0.08;  //!< higher above the ground fit: obstacle
//! Half the corridor's width: the rover's half width plus a margin, so that a rock passed beside
//! the corridor stays clear of the corners when the rover later turns in place. They sweep
//! hypot(kRoverHalfLengthM, kRoverHalfWidthM) = 0.39 m, and a rock's outline reaches 0.03-0.13 m
//! beyond its points higher than kReactiveObstacleHeightM (the bench's rocks, 5th to 95th
//! percentile). Bench, reactive trial: 15 rock contacts on seeds 1-10 with the bare half width
//! (0.25 m, an earlier slip setting); 4 on seeds 1-10 and 21-40 with 0.35 m, two of them rear
//! corners swung, turning in place, into a rock passed beside the corridor; none with 0.45 m
//! (fsw/reactive/README.md).
constexpr double kReactiveCorridorHalfWidthM = 0.45;
static_assert(kReactiveCorridorHalfWidthM >= kRoverHalfWidthM, "the corridor holds the rover");
constexpr double kReactiveSideWidthM = 0.50;  //!< width of each side window beside the corridor
constexpr double kReactiveTieM = 0.05;        //!< side clearances closer than this count as equal
//! Fewer obstacle points than this in the corridor are noise: the corridor counts as free.
constexpr std::uint32_t kReactiveMinBlockingPoints = 2;

}  // namespace rovernav::config
