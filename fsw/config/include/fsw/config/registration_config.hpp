#pragma once
// Capacities, bounds and defaults of range-map registration (paper section 2.2). Components take
// their sizes from here; nothing is sized anywhere else.
#include <cstddef>
#include <cstdint>

#include "fsw/config/config.hpp"

namespace rovernav::config {

// --- Capacities and hard bounds --------------------------------------------------------------
//! Points per cloud the registration holds (source and target): one range map.
constexpr std::size_t kRegistrationCapacityPoints = kRangeMapCapacityPoints;
static_assert(kRegistrationCapacityPoints >= kRangeMapCapacityPoints,
              "registration must hold a full range map");
//! Points per k-d tree leaf, scanned linearly.
constexpr std::size_t kKdTreeLeafPoints = 8;
//! The hard bound on ICP iterations; a configuration may ask for fewer.
constexpr std::uint32_t kIcpIterationLimit = 200;
//! Bins of the matched-distance histogram whose valley gives Zhang's xi.
constexpr std::size_t kIcpHistogramBins = 64;
//! Neighbours (the point included) whose spread gives a target point's tangent plane.
constexpr std::size_t kIcpNormalNeighbours = 12;
//! A neighbourhood is planar enough for a tangent plane when its middle spread (eigenvalue) is at
//! least this fraction of its largest; points along a single scan row are not.
constexpr float kIcpMinPlanarity = 0.01F;
//! Accelerated ICP: the most steps one extrapolation adds (Besl and McKay capped theirs at 25).
constexpr double kIcpMaxExtrapolationSteps = 10.0;
//! Accelerated ICP: successive steps count as aligned within this angle (cosine of 10 degrees).
constexpr double kIcpAlignedStepsCosine = 0.98480775301220802;
//! Kept matches: the slack of a match is reduced by this (m) against float rounding. A moved
//! source point carries about 4 ulp of error per coordinate (below 5 um within the Q3.12 range of
//! +-8 m), and the moved points of two iterations are compared: 30 um is well above both.
constexpr double kIcpKeptMatchMarginM = 3.0e-5;
//! Target points sampled to estimate the data resolution D (median nearest-neighbour spacing).
constexpr std::size_t kIcpResolutionSamples = 255;

// --- Defaults of the navigation sequencer ----------------------------------------------------
constexpr std::uint32_t kIcpDefaultMaxIterations = 60;  //!< iterations per registration
//! ICP moves every k-th source point, k the least that leaves at most this many; 0: every point.
//! Neighbouring stereo points share most of their correlation window and so their range error,
//! but a bound is the default only once the closed-loop trials hold with it, not just one
//! registration's error (`bench-registration --source-points`).
constexpr std::uint32_t kIcpDefaultSourcePoints = 0;
//! Zhang (1994): the first distance threshold D_max^0 is 20 data resolutions.
constexpr double kIcpInitialMaxDistanceResolutions = 20.0;
//! D_max never falls below this many data resolutions (noise-free data would drive it to 0).
constexpr double kIcpMinMaxDistanceResolutions = 1.0;
constexpr double kIcpConvergenceTranslationM = 1.0e-4;   //!< converged: |change of T| below
constexpr double kIcpConvergenceRotationRad = 1.0e-4;    //!< converged: change of R below
constexpr double kIcpMaxCorrectionTranslationM = 0.5;    //!< diverged: |T - T_initial| above
constexpr double kIcpMaxCorrectionRotationRad = 0.5236;  //!< diverged: angle(R R_init^T) > 30 deg
constexpr std::uint32_t kIcpMinMatches = 30;             //!< too few matches below this count
constexpr double kIcpMinMatchedFraction = 0.30;          //!< too few: matched / source below

}  // namespace rovernav::config
