#pragma once
// Every capacity, bound and rover constant of the flight software, in one place. Components take
// their sizes from here and check them with static_assert; nothing is sized anywhere else.
#include <cstddef>
#include <cstdint>

#include "hal/frame_grabber.hpp"

namespace rovernav::config {

// --- Executive and scheduler ---------------------------------------------------------------
constexpr std::uint32_t kTickPeriodNs = 10'000'000;  //!< 100 Hz board tick
constexpr std::size_t kMaxScheduledTasks = 16;       //!< rows in a board's schedule table
constexpr std::size_t kEventLogCapacity = 128;  //!< events held before the oldest is overwritten

// --- Images ----------------------------------------------------------------------------------
constexpr std::uint16_t kFlightImageWidthPx = hal::kFrameWidthPx;
constexpr std::uint16_t kFlightImageHeightPx = hal::kFrameHeightPx;
//! Host tools run the same code on recorded images up to this size (static buffers, no heap).
constexpr std::uint16_t kToolImageMaxWidthPx = 1024;
constexpr std::uint16_t kToolImageMaxHeightPx = 1024;

// --- Range map -------------------------------------------------------------------------------
constexpr std::size_t kRangeMapCapacityPoints = 16'384;  //!< enough for a Level-1 map
static_assert(kRangeMapCapacityPoints >= 16'384, "a Level-1 range map needs 16,384 points");

}  // namespace rovernav::config
