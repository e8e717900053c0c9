#pragma once
// Built-in test of the registration at boot: two small synthetic terrain patches related by a
// known motion, registered by the flight instance itself.
#include "fsw/config/registration_config.hpp"
#include "fsw/registration/icp.hpp"

namespace rovernav::registration {

//! The flight instance: clouds up to one range map.
using RangeMapIcp = Icp<config::kRegistrationCapacityPoints>;

//! The built-in test's configuration: the defaults, pairing with points (the two patches are the
//! same points, so the motion comes back to rounding) and converging to 1e-7.
Config self_check_config();

//! Registers a 24 x 24 point rocky terrain patch moved by 2 deg, 3 cm, -1 cm (computed on the fly,
//! no buffers) with `config`; true when that motion comes back within 0.1 mm and 1e-4 rad without
//! a warning. Leaves `icp` configured with default_config().
bool self_check(RangeMapIcp& icp, const Config& config = self_check_config());

}  // namespace rovernav::registration
