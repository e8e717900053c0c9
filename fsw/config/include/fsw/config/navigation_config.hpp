#pragma once
// Bounds and defaults of the navigation executive (the stop-look-think-move iteration).
#include <cstdint>

namespace rovernav::config {

constexpr std::uint32_t kMaxNavigationIterations = 1000;  //!< hard bound on one mission
constexpr std::uint32_t kDefaultNavigationIterations = 80;  //!< the paper's reactive trial length
constexpr std::uint32_t kMinRegistrationPoints = 30;  //!< a thinner range map is not registered
//! A vision motion that claims more than this over one iteration is a registration failure.
constexpr double kMaxVisionStepM = 0.6;
constexpr double kMaxVisionTurnRad = 0.6;

}  // namespace rovernav::config
