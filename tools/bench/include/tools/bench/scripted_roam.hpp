#pragma once
// Scripted motion for the simulator's own checks (slip calibration, dead-reckoning tests): nominal
// bang-bang steps ended by encoder counts, and a reactive-style roam that steers by the TRUE pose
// (a stand-in for perfect obstacle sensing). The flight motion control does the same in trials.
#include <cstdint>
#include <vector>

#include "fsw/geometry/pose2.hpp"
#include "host_sim/sim/rover.hpp"
#include "tools/bench/dead_reckoning.hpp"

namespace rovernav::bench {

//! The paper's nominal motions (section 5.2.3).
enum class StepKind : std::uint8_t { kForward = 0, kTurnLeft = 1, kTurnRight = 2 };

//! Runs one step: 20 cm forward (config::kForwardStepM) or a 10-degree turn in place
//! (config::kTurnStepRad), both sides on until the mean |count change| of the two sides reaches
//! the nominal wheel rotation, checked every board tick; then both off. `dr` (optional) is updated
//! every tick. Returns the ticks used (bounded by 20 x the nominal duration).
int run_step(sim::Rover& rover, StepKind kind, DeadReckoner* dr);

//! One iteration of a roam.
struct RoamSample {
  StepKind step;
  geometry::Pose2 truth;
  geometry::Pose2 dead_reckoned;
};

//! Result of a scripted roam.
struct RoamResult {
  std::vector<RoamSample> samples;  //!< after each iteration
  double dr_mean_error_m;           //!< mean over iterations of |DR - truth| position
  double dr_max_error_m;
  double dr_final_error_m;
  double distance_m;  //!< true path length
  int forward_steps;
  int turn_steps;
  std::uint32_t rock_collisions;
};

//! A roam of `iterations` steps: turns away (10-degree steps, persistent direction) when the wall
//! or a tall rock is within ~0.4 m ahead of the true pose, otherwise drives forward with
//! probability `forward_probability` or turns left/right at random (seeded by `script_seed`).
RoamResult scripted_roam(sim::Rover& rover, int iterations, double forward_probability,
                         std::uint64_t script_seed);

}  // namespace rovernav::bench
