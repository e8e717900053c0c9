#pragma once
// The paper's section-5 trials on the bench: the flight software (bsp/host-sim topology) closed in
// a loop with the simulated rover through the host-sim HAL backends, nothing else.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fsw/localisation/landmarks.hpp"
#include "fsw/localisation/localiser.hpp"
#include "fsw/navigation/mission.hpp"
#include "host_sim/sim/simulator.hpp"
#include "tools/bench/faults.hpp"
#include "tools/bench/trial_output.hpp"
#include "tools/ground/ground_station.hpp"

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
  //! Range-map level: 1 on the bench. Turns register twice as well as at Level 2 (heading rms
  //! 0.0044 against 0.0093 rad, drives 0.0082 against 0.0115 rad) for 3.7 times the range map's
  //! instructions, as Level 2 did against Level 4 (tools/bench/README.md, "Measured").
  std::uint8_t level_px = 1;
  std::uint32_t iterations = 0;  //!< 0: the scenario's own bound
  bool slip = true;              //!< false: the body follows the wheels exactly
  //! Goal trials: the designated rocks are landmarks (those of config::kLandmarkMinFixRadiusM or
  //! more are fused), fused when this many agreeing sightings are in one range map; 0: no
  //! landmarks (the paper's setup). On the bench's 60 goal trials of seeds 1-10 and 21-40 they
  //! cut the filter's error and reach more goals (tools/bench/README.md, "Measured").
  std::uint32_t landmark_sightings = 1;
  //! Goal trials: the standard deviations of the pose's uncertainty the planner grows every
  //! obstacle by (the set_pose_margin command). 0, the bench's default: the paper's planner,
  //! which trusts the pose, with the path guard for what the range map shows. The flight
  //! software's own default is config::kPoseUncertaintySigmas.
  double pose_margin_sigmas = 0.0;
};

//! One trial, fully specified.
struct TrialSetup {
  Scenario scenario;
  std::string name;
  sim::SimConfig sim;
  navigation::Mode mode;
  geometry::Pose2 start;
  double goal_x_m;
  double goal_y_m;
  std::uint32_t max_iterations;
  std::uint8_t level_px;
  std::vector<ObstacleEllipse> obstacles;  //!< user-designated (world frame), as in the paper
  //! Goal trials: where the rover centre may go, the pit less the radius the footprint sweeps
  //! turning in place (the walls stop a rover whose footprint touches them).
  planning::Workspace workspace;
  //! The operator's tuning; run_trial sets its initial pose to start + filter_start_error.
  estimation::FilterConfig filter;
  //! The filter's initial pose less the true start (world frame: m, m, rad); zero on the bench.
  //! Tests set it to start the filter off the truth on purpose, sure of its pose (filter.p0_diag
  //! zero, as after a misled registration: lost) or knowing its error. Dead reckoning starts
  //! there too.
  geometry::Pose2 filter_start_error{0.0, 0.0, 0.0};
  std::uint32_t landmark_sightings;  //!< TrialOptions::landmark_sightings
  double pose_margin_sigmas;         //!< TrialOptions::pose_margin_sigmas
  //! Rows of rocks the operator designates as line landmarks (fused with landmark_sightings > 0).
  std::vector<localisation::LineLandmark> rows;
  //! The pit's wall faces as line landmarks (every trial; fused with landmark_sightings > 0).
  std::vector<localisation::LineLandmark> walls;
  //! Faults to inject (rovernav-bench --faults); inactive by default: no injection and no
  //! recovery (the ground sends the setup and its keep-alives).
  FaultPlan faults;
};

//! Every event that came down, with the iteration offset in force when it came down (the
//! records' iterations restart from 0 after a recovery; the trial's are continuous): from a
//! recovery's commands on, the new mission's.
struct TrialEvent {
  telemetry::EventPacket event;
  std::uint32_t iteration_offset;
  double ground_time_s;  //!< simulated time it reached the ground
};

//! The bench's operator: a keep-alive no_op every kKeepAliveS in every trial (the rover's link
//! monitor, config::kLinkSilenceBoundTicks), except during an injected link silence; with a fault
//! plan, after a safe mode (kEventSafeModeEntered) or a mission stopped for a lost pose or a
//! silent link (kEventFaultDetected with those ids), once the rover is idle and kOperatorWaitS
//! after the event, clear_safe_mode and set_mode with the iterations left.
constexpr double kKeepAliveS = 10.0;
constexpr double kOperatorWaitS = 5.0;

//! What the injection and the operator did in a trial.
struct FaultOutcome {
  std::vector<FaultRow> rows;  //!< one per fault injected, in order of injection
  FaultSummary summary;
  std::vector<TrialEvent> events;
  std::uint32_t not_injected = 0;  //!< planned faults whose iteration or step never came
  std::uint32_t keep_alives = 0;   //!< no_op commands sent (every trial)
  std::uint32_t recoveries = 0;
  std::uint32_t safe_mode_entries = 0;
  std::string recovery_error;  //!< why a recovery could not be made (the trial ended there)
  // The devices' own counts at the trial's end.
  std::uint32_t camera_attempts = 0;
  std::uint32_t camera_timeouts = 0;
  std::uint32_t encoder_timeouts = 0;
  std::uint32_t motor_faults = 0;
};

//! The setup of a scenario for the options.
TrialSetup make_trial(Scenario scenario, const TrialOptions& options);

//! The obstacles the operator designates for a goal trial (world frame): the scenario's own, then
//! every rock too high to drive over, grown by the radius the rover sweeps turning in place, with
//! crowded rocks bounded together (merge_crowded, kCrowdedGapM).
std::vector<ObstacleEllipse> designated_obstacles(const TrialSetup& setup, const sim::World& world);

//! True when a corridor corridor_m wide leads from the setup's start to its goal inside its
//! workspace, clear of the obstacles as the planner keeps from them (grown by its flow margin and
//! step clearance): a grid search, independent of the planner.
bool goal_reachable(const TrialSetup& setup, const std::vector<ObstacleEllipse>& obstacles,
                    double corridor_m);

//! The planner's form of a designated obstacle (a cylinder when its semi-axes are equal).
planning::Obstacle planner_obstacle(const ObstacleEllipse& e);

//! What one trial produced.
struct TrialResult {
  std::vector<TrialRecord> records;  //!< one per navigation iteration
  TableRow row;
  bool goal_declared = false;         //!< the flight software said it reached the goal
  double true_goal_distance_m = 0.0;  //!< from the true final position (goal trials)
  navigation::NavigationStats stats{};
  localisation::LocaliserStats localisation{};
  std::uint64_t ticks = 0;
  double sim_time_s = 0.0;
  std::vector<sim::Rock> rocks;
  std::vector<ObstacleEllipse> obstacles;  //!< the user-designated obstacles given to the planner
  std::uint32_t wall_contacts = 0;
  FaultOutcome faults;  //!< events are collected in every trial; the rest with a fault plan
};

//! Called after every iteration with the newest record.
using ProgressFn = std::function<void(const TrialRecord& record, std::uint32_t max_iterations)>;

//! How the bench's ground talks to the board: the command key and a tap on every packet.
struct TrialLink {
  std::string key_path;  //!< empty: the build's test key (ground::default_test_key_path())
  ground::WireTap tap;   //!< may be empty
};

//! The key id the bench signs its commands with.
constexpr std::uint16_t kKeyId = 0;

//! Runs a trial through the board's command and telemetry link: the setup goes up as commands,
//! the records come down as telemetry. False (with a message) when the flight software refuses
//! a command, or the key cannot be read.
bool run_trial(const TrialSetup& setup, const ProgressFn& progress, const TrialLink& link,
               TrialResult* result, std::string* error);
//! run_trial with the build's test key and no tap.
bool run_trial(const TrialSetup& setup, const ProgressFn& progress, TrialResult* result,
               std::string* error);

//! Designated rocks closer than this edge to edge (after growing them by the swept radius) are
//! bounded together by one ellipse (merge_crowded).
constexpr double kCrowdedGapM = 0.10;

//! Goal trials: the random rocks are drawn again (WorldConfig::rock_draw) while their designated
//! obstacles leave no corridor this wide to the goal (goal_reachable), at most kMaxRockDraws times.
constexpr double kGoalCorridorM = 0.10;
constexpr std::uint32_t kMaxRockDraws = 20;

//! The goal counts as reached when the rover declares it and its TRUE position is this close.
constexpr double kGoalToleranceM = 0.5;
//! The bench's N_ref for the scale on R
//! (registration::RegistrationStageConfig::noise_reference_matches; see the tuning in trials.cpp).
constexpr std::uint32_t kVisionNoiseReferenceMatches = 500;

}  // namespace rovernav::bench
