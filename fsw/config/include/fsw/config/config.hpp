#pragma once
// Every capacity, bound and rover constant of the flight software, in one place. Components take
// their sizes from here and check them with static_assert; nothing is sized anywhere else.
#include <cstddef>
#include <cstdint>

#include "hal/frame_grabber.hpp"

namespace rovernav::config {

// --- Sequencer and scheduler --------------------------------------------------------------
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

// --- The rover (a six-wheel skid steer like JPL's LSR) -------------------------------------
// Frames: world X, Y on the pit floor, Z up, heading theta counter-clockwise from +X. Rover frame:
// origin on the ground under the rover's centre, x forward, y left, z up. Camera models (CAHVOR)
// are expressed in the rover frame, so range-map points are in the rover frame.
constexpr double kWheelRadiusM = 0.065;   //!< nominal wheel radius R
constexpr double kHalfWheelBaseM = 0.20;  //!< B, half the distance between left and right wheels
constexpr std::int32_t kEncoderCountsPerRev = 2048;  //!< wheel encoder counts per wheel turn
constexpr double kRoverHalfWidthM = 0.25;            //!< half the rover's overall width
constexpr double kRoverHalfLengthM = 0.30;           //!< half the rover's overall length
constexpr double kStereoBaselineM = 0.10;            //!< stereo pair baseline (paper section 4.2)
constexpr double kMinRangeM = 0.4;                   //!< nearest range the stereo search looks for
constexpr double kMaxRangeM = 5.0;                   //!< farthest range the stereo search looks for
constexpr double kDangerDistanceM = 1.0;             //!< refine the range map nearer than this

// --- Motion steps (paper section 5.2.3) ------------------------------------------------------
constexpr double kForwardStepM = 0.20;                        //!< nominal forward step
constexpr double kTurnStepRad = 0.17453292519943295;          //!< nominal turn step, 10 degrees
constexpr double kHeadingToleranceRad = 0.08726646259971647;  //!< turn when off by > 5 degrees

}  // namespace rovernav::config
