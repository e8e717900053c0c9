#pragma once
// The whole simulator in one object: the pit, the rover on it, the stereo rig on the rover and
// the renderer. bsp/host-sim's HAL backends drive it; trials read the ground truth from it.
#include <cstdint>
#include <memory>

#include "host_sim/sim/renderer.hpp"
#include "host_sim/sim/rover.hpp"
#include "host_sim/sim/stereo_rig.hpp"
#include "host_sim/sim/world.hpp"

namespace rovernav::sim {

//! Everything that defines a simulation run (all seeded: same config, same run).
struct SimConfig {
  WorldConfig world;
  RoverConfig rover;
  SlipConfig slip;
  StereoRigConfig rig = StereoRigConfig::nominal();
  RenderConfig render;
};

//! World + rover + cameras.
class Simulator {
 public:
  //! Builds the world, places the rover at config.rover.start and prepares the cameras' rays;
  //! `rig` (optional) is a rig built from the same config.rig to share, which saves unprojecting
  //! every pixel again (about 1 s in a debug build).
  explicit Simulator(const SimConfig& config, std::shared_ptr<const StereoRig> rig = nullptr);

  //! The configuration.
  const SimConfig& config() const { return config_; }
  //! The pit.
  const World& world() const { return world_; }
  //! The rover (commands, encoders, true pose).
  Rover& rover() { return rover_; }
  const Rover& rover() const { return rover_; }
  //! The stereo pair's models and rays.
  const StereoRig& rig() const { return *rig_; }
  //! The rig, to share with another simulator.
  std::shared_ptr<const StereoRig> shared_rig() const { return rig_; }
  //! The renderer.
  const Renderer& renderer() const { return renderer_; }

  //! Moves simulated time on by dt_s (the rover integrates in steps of at most 10 ms).
  void advance(double dt_s) { rover_.advance(dt_s); }
  //! Fault injection on the rover (Rover::stall_side, Rover::slide).
  void stall_side(hal::Side side, double seconds) { rover_.stall_side(side, seconds); }
  double slide(double dx_m, double dy_m, double dtheta_rad) {
    return rover_.slide(dx_m, dy_m, dtheta_rad);
  }
  //! Renders left and right images (width x height bytes each) from the rover's current true
  //! pose; each call is a new exposure with its own noise. Returns the exposure's index (0, 1..).
  std::uint32_t render_pair(std::uint8_t* left, std::uint8_t* right);
  //! Exposures rendered so far.
  std::uint32_t frames_rendered() const { return frames_; }
  //! Ground-truth range images of both cameras from the current true pose.
  void render_truth(RangeImage* left, RangeImage* right) const;

 private:
  SimConfig config_;
  World world_;
  Rover rover_;
  std::shared_ptr<const StereoRig> rig_;
  Renderer renderer_;
  std::uint32_t frames_ = 0;
};

}  // namespace rovernav::sim
