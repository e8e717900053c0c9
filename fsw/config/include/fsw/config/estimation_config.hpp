#pragma once
// Constants and bounds of the state estimator (fsw/estimation, paper section 3).
#include <cstdint>

namespace rovernav::config {

//! Most substeps one propagation call integrates the covariance in (bounds the loop).
constexpr std::uint32_t kEstimationMaxSubsteps = 64;
//! Default longest substep, in wheel rotation psi (0.5 rad is 3.3 cm of travel, <= 0.17 rad turn).
constexpr double kEstimationDefaultSubstepPsiRad = 0.5;

//! Largest wheel rotation one propagation call accepts per side (65 m on 6.5 cm wheels); more is
//! an input fault, not a motion.
constexpr double kEstimationMaxWheelRotationPerCallRad = 1000.0;

//! Default process noise per unit psi (wheel slip): X and Y in m^2/rad, theta in rad^2/rad.
//! 1.6e-4 m^2/rad is a 5 cm standard deviation after 1 m of travel on 6.5 cm wheels; 8e-5
//! rad^2/rad is 2 degrees after 1 m.
constexpr double kEstimationDefaultQxxPerPsi = 1.6e-4;
constexpr double kEstimationDefaultQyyPerPsi = 1.6e-4;
constexpr double kEstimationDefaultQttPerPsi = 8.0e-5;

//! Default gains G = sqrt(R_jj / Q_jj), the paper's first unobstructed run (section 5).
constexpr double kEstimationDefaultGainX = 1.9;
constexpr double kEstimationDefaultGainY = 1.9;
constexpr double kEstimationDefaultGainTheta = 1.2;

//! Default Mahalanobis gate: the chi-square (3 dof) value exceeded with probability 0.001.
constexpr double kEstimationDefaultGateChi2 = 16.266;

}  // namespace rovernav::config
