#pragma once
// Built-in test of the registration at boot: two small synthetic terrain patches related by a
// known motion, registered with the instance's own configuration at flight capacity.
#include "fsw/config/registration_config.hpp"
#include "fsw/registration/icp.hpp"

namespace rovernav::registration {

//! The flight instance: clouds up to one range map.
using RangeMapIcp = Icp<config::kRegistrationCapacityPoints>;

//! Registers a 24 x 24 point rocky terrain patch moved by 2 deg, 3 cm, -1 cm (computed on the fly,
//! no buffers) with the configured `icp`; true when that motion comes back within 3 mm and 0.11
//! deg.
bool self_check(RangeMapIcp& icp);

}  // namespace rovernav::registration
