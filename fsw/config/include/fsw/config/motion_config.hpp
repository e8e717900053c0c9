#pragma once
// Defaults of the bang-bang step executor (paper section 5.2.3). Step sizes, wheel radius, half
// wheel base and encoder resolution are rover constants in config.hpp.
#include <cstdint>

#include "fsw/config/config.hpp"

namespace rovernav::config {

//! A forward step that has not reached its encoder target after this many ticks has stalled.
constexpr std::uint32_t kForwardStepTimeoutTicks = 1000;  // 10 s at the 100 Hz tick
//! A turn step that has not reached its encoder target after this many ticks has stalled.
constexpr std::uint32_t kTurnStepTimeoutTicks = 500;  // 5 s
//! Ticks to wait after both sides are off before the final encoder reading (coasting).
constexpr std::uint32_t kStepSettleTicks = 2;

}  // namespace rovernav::config
