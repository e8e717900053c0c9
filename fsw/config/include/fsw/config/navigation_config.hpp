#pragma once
// Bounds and defaults of the navigation executive (the stop-look-think-move iteration).
#include <cstdint>

namespace rovernav::config {

constexpr std::uint32_t kMaxNavigationIterations = 1000;    //!< hard bound on one mission
constexpr std::uint32_t kDefaultNavigationIterations = 80;  //!< the paper's reactive trial length
constexpr std::uint32_t kMinRegistrationPoints = 30;  //!< a thinner range map is not registered
//! A vision motion that claims more than this over one iteration is a registration failure.
constexpr double kMaxVisionStepM = 0.6;
constexpr double kMaxVisionTurnRad = 0.6;
//! A reference map this many iterations old is replaced after a vision failure.
constexpr std::uint32_t kMaxReferenceAgeIterations = 1;
//! Range-map points farther than this from the rover are not registered.
constexpr double kRegistrationRangeM = 3.0;
//! A registration whose matched pairs lie farther apart than this on average has failed.
constexpr double kMaxRegistrationMuM = 1.0;

}  // namespace rovernav::config
