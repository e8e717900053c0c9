#pragma once
// Fault protection's bounds (fsw/health): each with the physical or operational reason for it.
#include <cstdint>

#include "fsw/config/config.hpp"

namespace rovernav::config {

//! Acquisitions per iteration: the first and two retries. A dropped frame on the link or one
//! exposure spoiled by a transient costs a retry, not the iteration's vision.
constexpr std::uint32_t kCameraAttemptsPerIteration = 3;
//! Consecutive failed acquisitions before safe mode: five iterations' worth, one metre of blind
//! driving at the nominal 20 cm step, about the stereo range the planner relies on.
constexpr std::uint8_t kCameraFailuresToSafeMode = 5 * kCameraAttemptsPerIteration;
//! Consecutive steps with a stuck or failed encoder before safe mode: a second one in a row is
//! a broken sensor, and without it the rover cannot dead-reckon.
constexpr std::uint8_t kEncoderFaultsToSafeMode = 2;
//! Consecutive stalled steps before safe mode: the rover is stuck, driving on digs it in.
constexpr std::uint8_t kWheelStallsToSafeMode = 3;

//! A frame is blank when the standard deviation of its sampled pixels is below this (grey
//! levels): less than a sensor's read noise, so nothing in view has texture to correlate.
constexpr double kBlankFrameMaxStdGrey = 1.0;
//! A pixel at or above this grey level is saturated (8-bit sensor; the top two codes).
constexpr std::uint8_t kSaturatedGrey = 254;
//! A frame is over-exposed when more than this fraction of its sampled pixels is saturated:
//! half the view without texture leaves too little ground to map and register.
constexpr double kSaturatedFrameMaxFraction = 0.5;
//! Pixels are sampled every this many in each direction for the exposure check (a 4 x 4 grid
//! step keeps it under 1 % of a Level-4 range map's cost, and a blank or clipped frame is
//! blank or clipped everywhere).
constexpr std::uint32_t kExposureSampleStepPx = 4;

//! A vision motion beyond what the wheels allow, per step since the reference: half a forward
//! step across or along (the sand's slip spreads the travel by a few centimetres a step) or half
//! a turn step in heading (turns realise half their angle, give or take a few degrees).
constexpr double kSlidePerStepM = 0.5 * kForwardStepM;
constexpr double kSlidePerStepRad = 0.5 * kTurnStepRad;

//! The rover no longer knows where it is when the 3-sigma semi-major axis of its position
//! covariance exceeds the stereo range (m): nothing it can see can be placed in the world.
constexpr double kPoseLost3SigmaM = kMaxRangeM;

//! A command link silent this long after the last accepted command is lost (ticks): six times the
//! ground's 10 s keep-alive, so that a few lost packets do not trip it.
constexpr std::uint32_t kLinkSilenceBoundTicks = 6000;  // 60 s at the 100 Hz tick

}  // namespace rovernav::config
