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
//! A side whose wheels count nothing while the other side has turned this far, both motors on,
//! has a stuck encoder (or a blocked side): 40 counts are 7 degrees of wheel, far beyond backlash
//! and the encoder's quantisation, and 8 ticks of a turn step at the nominal wheel speed.
constexpr std::int32_t kStuckEncoderEvidenceCounts = 40;
//! The fastest a wheel can turn (rad per tick): the drive's top rim speed of 0.35 m/s (the
//! paper's LSR) over the wheel radius. It bounds a rotation the encoders did not measure.
constexpr double kMaxWheelRadPerTick =
    0.35 / kWheelRadiusM * (static_cast<double>(kTickPeriodNs) * 1e-9);

}  // namespace rovernav::config
