#pragma once
// Camera model (CAHVOR) constants: solver bounds, validity tolerances and the rover's nominal
// stereo pair. The nominal pair stands in for calibrated models until those are loaded.
#include <cstddef>
#include <cstdint>

#include "fsw/config/config.hpp"

namespace rovernav::config {

// --- Solvers and tolerances ------------------------------------------------------------------
constexpr std::uint32_t kUnprojectMaxIterations = 64;  //!< safeguarded Newton steps (undistortion)
constexpr double kUnprojectTolerance = 1e-14;          //!< converged when |step| <= tol * (1 + tan)
//! Rays whose angle has a sine below this are parallel for triangulation (1 urad).
constexpr double kTriangulateMinSinAngle = 1e-6;
constexpr double kCahvorUnitTolerance = 1e-4;  //!< allowed | |A| - 1 | and | |O| - 1 | of a model
//! H, V and A are degenerate when |A . (H x V)| / (|H| |V|) is below this.
constexpr double kCahvorMinIndependence = 1e-6;
constexpr std::size_t kCahvorTextCapacity = 1024;  //!< bytes of a model written by write_cahvor

// --- The rover's nominal stereo pair (paper section 4.2: 10 cm baseline, 120-degree lenses) -----
// Assumed mount, in the rover frame: centred on y = 0 at the front, pitched down so that the
// image bottom sees the ground between the front wheels.
constexpr double kCameraMountForwardM = 0.20;               //!< x of both camera centres
constexpr double kCameraMountHeightM = 0.50;                //!< z of both camera centres
constexpr double kCameraPitchDownRad = 0.5235987755982988;  //!< 30 degrees below horizontal
constexpr double kCameraFocalPx = 73.90083445627212;  //!< 128 px / tan(60 deg): 120-degree HFOV
constexpr double kCameraRadialR0 = 0.0;               //!< CAHVOR R, constant term
constexpr double kCameraRadialR1 = -0.05;  //!< barrel distortion (tau = tan^2 of the ray angle)
constexpr double kCameraRadialR2 = 0.003;  //!< keeps the distortion monotonic over the image

}  // namespace rovernav::config
