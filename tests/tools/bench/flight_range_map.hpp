#pragma once
// Test support: the simulator's stereo pair, rendered from the rover's pose, through the FLIGHT
// range-map code with the simulator's own camera models.
#include <cstdint>
#include <vector>

#include "fsw/imaging/image.hpp"
#include "fsw/rangemap/camera_rig.hpp"
#include "fsw/rangemap/generator.hpp"
#include "fsw/rangemap/range_map.hpp"
#include "host_sim/sim/simulator.hpp"

namespace rovernav::bench_test {

//! Renders a pair from `sim` and generates `map` with `generator` configured by `config`; true
//! when the rig and generator take their configurations and the generation succeeds.
inline bool flight_range_map(sim::Simulator& sim, const rangemap::GeneratorConfig& config,
                             rangemap::FlightRangeMapGenerator* generator,
                             rangemap::FlightRangeMap* map) {
  std::vector<std::uint8_t> left(hal::kFrameBytes);
  std::vector<std::uint8_t> right(hal::kFrameBytes);
  sim.render_pair(left.data(), right.data());
  rangemap::CameraRig rig;
  if (!rig.configure(
          rangemap::default_camera_rig_config(sim.rig().left_model(), sim.rig().right_model())) ||
      !generator->configure(config)) {
    return false;
  }
  const imaging::GreyView lv{left.data(), hal::kFrameWidthPx, hal::kFrameHeightPx};
  const imaging::GreyView rv{right.data(), hal::kFrameWidthPx, hal::kFrameHeightPx};
  return generator->generate(lv, rv, rig, &rig, map) == rangemap::GenerateStatus::kOk;
}

}  // namespace rovernav::bench_test
