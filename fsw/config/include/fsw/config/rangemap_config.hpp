#pragma once
// Capacities and defaults of the range-map pipeline (paper section 2.1): wavelet texture interest
// points (fsw/imaging), epipolar correlation (fsw/stereo) and adaptive refinement (fsw/rangemap).
#include <cstddef>
#include <cstdint>

#include "fsw/config/camera_config.hpp"
#include "fsw/config/config.hpp"

namespace rovernav::config {

// --- Wavelet and texture (section 2.1.1) ----------------------------------------------------
constexpr std::uint8_t kWaveletDefaultLevels = 3;   //!< levels of the Haar decomposition
constexpr std::uint8_t kWaveletMaxLevels = 6;       //!< largest accepted level count
constexpr std::size_t kMaxGroundWindows = 64;       //!< ground windows averaged into the signature
constexpr std::uint16_t kGroundWindowPx = 16;       //!< side of one ground window (level-0 8x8)
constexpr std::int16_t kWaveletNoiseThreshold = 3;  //!< |W| below this counts as zero in eq. (1)
constexpr float kGroundBandK = 3.0F;  //!< interesting outside mean +- k * spread, per channel

// --- Correlation (section 2.1.2) ------------------------------------------------------------
constexpr double kCorrelationThreshold = 0.8;  //!< accept a match when S exceeds this
//! Rows and columns searched either side of the epipolar curve: a calibrated pair's models place
//! a point's image within a pixel, and the nearest whole pixel is half a pixel further.
constexpr std::uint16_t kEpipolarRowBandPx = 1;
constexpr std::uint16_t kEpipolarColBandPx = 1;
//! Points of the epipolar curve a calibrated rig projects, evenly spaced in inverse range: each
//! of the 4 chords spans a quarter of the disparity range, too short for the lens distortion to
//! bow the curve a tenth of a pixel away from it.
constexpr std::size_t kEpipolarCurveVertices = 5;
constexpr double kUniquenessRatio = 0.9;  //!< reject when the second peak reaches this * best
constexpr std::uint16_t kUniquenessRadiusPx = 2;    //!< peaks nearer than this are the same peak
constexpr std::uint16_t kLeftRightTolerancePx = 1;  //!< back-match must land this near the start
constexpr double kHalfWindowThreshold = 0.7;        //!< each textured half window must score this
constexpr double kMaxRayGapM = 0.05;  //!< rays of a match passing farther apart: no point

// --- Adaptive refinement (section 2.1.4) ----------------------------------------------------
constexpr std::uint8_t kInitialStepPx = 16;  //!< Level 16: the first interest-point grid
constexpr std::uint8_t kFinalStepPx = 4;     //!< the flight default: a Level-4 range map

// --- Build-time sizes of the range-map buffers ----------------------------------------------
//! Host tools: recorded images up to kToolImageMax*, same code, bigger static buffers.
constexpr std::size_t kToolRangeMapCapacityPoints = std::size_t{1} << 20;

//! Sizes of one range-map pipeline instance: the flight build (256 x 243, 16,384 points).
struct FlightRangeMapTraits {
  static constexpr std::uint16_t kMaxWidthPx = kFlightImageWidthPx;
  static constexpr std::uint16_t kMaxHeightPx = kFlightImageHeightPx;
  static constexpr std::size_t kCapacityPoints = kRangeMapCapacityPoints;
};

//! Sizes for the host tools (images up to 1024 x 1024, a Level-1 map of the whole image).
struct ToolRangeMapTraits {
  static constexpr std::uint16_t kMaxWidthPx = kToolImageMaxWidthPx;
  static constexpr std::uint16_t kMaxHeightPx = kToolImageMaxHeightPx;
  static constexpr std::size_t kCapacityPoints = kToolRangeMapCapacityPoints;
};

static_assert(kToolRangeMapCapacityPoints >=
                  std::size_t{kToolImageMaxWidthPx} * kToolImageMaxHeightPx,
              "a tool range map holds a Level-1 map of the largest image");
static_assert(kInitialStepPx == 16 && kFinalStepPx >= 1, "levels are 16, 8, 4, 2, 1");

// --- Stored formats of a range-map point (fixed::Scaled, fsw/geometry/fixed_point.hpp) -------
// x, y, z: fixed::MetresQ3_12, +-7.9998 m at 1/4096 m. Points lie within kMaxRangeM of the left
// camera, which is within kCameraMountReachM of the rover origin. Stereo's range noise is
// z^2 / (f b) times the disparity noise (a tenth of a pixel): 2 mm at kMinRangeM and 0.3 m at
// kMaxRangeM for the flight pair, so the 0.12 mm rounding is an order below it or more. A tool's
// point outside the format is rejected as out of range, not saturated.
// xr, yr: fixed::PixelsQ10_6, 0 .. 1023.98 px at 1/64 px: the widest tool image is 1024 px, and
// the 1/128 px rounding is a tenth of the subpixel estimate's own error.
//! Farthest a camera centre is from the rover origin (m): the mount, plus the baseline.
constexpr double kCameraMountReachM = 0.54 + kStereoBaselineM;
static_assert(kCameraMountReachM * kCameraMountReachM >=
                  kCameraMountForwardM * kCameraMountForwardM +
                      kCameraMountHeightM * kCameraMountHeightM,
              "the reach covers the mount");
static_assert(kMaxRangeM + kCameraMountReachM < 7.99, "flight points fit Q3.12 metres");
static_assert(kToolImageMaxWidthPx <= 1024 && kToolImageMaxHeightPx <= 1024,
              "right-image pixels fit unsigned Q10.6");

}  // namespace rovernav::config
