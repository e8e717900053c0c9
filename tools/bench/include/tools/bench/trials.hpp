#pragma once
// The paper's section-5 trials on the bench: the flight software (bsp/host-sim topology) closed in
// a loop with the simulated rover through the host-sim HAL backends, nothing else.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fsw/navigation/executive.hpp"
#include "tools/bench/simulator.hpp"
#include "tools/bench/trial_output.hpp"

namespace rovernav::bench {

//! The three trials of the paper's Table 1.
enum class Scenario : std::uint8_t { kReactive, kUnobstructed, kObstructed };

//! "reactive", "unobstructed", "obstructed".
const char* scenario_name(Scenario scenario);
//! Parses a scenario name; false when unknown.
bool parse_scenario(const std::string& name, Scenario* scenario);

//! What the command line sets.
struct TrialOptions {
  std::uint64_t seed = 1;  //!< world, slip and sensor noise
  //! Range-map level: 2 on the bench, where turns register twice as well as at Level 4 for 3.3
  //! times the range map's instructions (tools/bench/README.md, "Measured").
  std::uint8_t level_px = 2;
  std::uint32_t iterations = 0;  //!< 0: the scenario's own bound
  bool slip = true;              //!< false: the body follows the wheels exactly
};

//! One trial, fully specified.
struct TrialSetup {
  Scenario scenario;
  std::string name;
  SimConfig sim;
  navigation::Mode mode;
  geometry::Pose2 start;
  double goal_x_m;
  double goal_y_m;
  std::uint32_t max_iterations;
  std::uint8_t level_px;
  std::vector<ObstacleEllipse> obstacles;  //!< user-designated (world frame), as in the paper
  estimation::FilterConfig filter;         //!< the operator's tuning (initial pose = start)
};

//! The setup of a scenario for the options.
TrialSetup make_trial(Scenario scenario, const TrialOptions& options);

//! What one trial produced.
struct TrialResult {
  std::vector<TrialRecord> records;  //!< one per navigation iteration
  TableRow row;
  bool goal_declared = false;         //!< the flight software said it reached the goal
  double true_goal_distance_m = 0.0;  //!< from the true final position (goal trials)
  navigation::ExecutiveStats stats{};
  std::uint64_t ticks = 0;
  double sim_time_s = 0.0;
  std::vector<Rock> rocks;
  std::vector<ObstacleEllipse> obstacles;  //!< the user-designated obstacles given to the planner
  std::uint32_t wall_contacts = 0;
};

//! Called after every iteration with the newest record.
using ProgressFn = std::function<void(const TrialRecord& record, std::uint32_t max_iterations)>;

//! Runs a trial; false (with a message) when the flight software refuses its configuration.
bool run_trial(const TrialSetup& setup, const ProgressFn& progress, TrialResult* result,
               std::string* error);

//! Designated rocks closer than this edge to edge (after growing them by the swept radius) are
//! bounded together by one ellipse (merge_crowded).
constexpr double kCrowdedGapM = 0.10;

//! The goal counts as reached when the rover declares it and its TRUE position is this close.
constexpr double kGoalToleranceM = 0.5;
//! The bench's N_ref for the scale on R
//! (navigation::ExecutiveConfig::vision_noise_reference_matches; see the tuning in trials.cpp).
constexpr std::uint32_t kVisionNoiseReferenceMatches = 500;

}  // namespace rovernav::bench
