#include "tools/bench/trials.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "fsw/commanding/command.hpp"
#include "fsw/config/health_config.hpp"
#include "fsw/config/navigation_config.hpp"
#include "fsw/config/planning_config.hpp"
#include "fsw/telemetry/packets.hpp"
#include "tools/ground/ground_station.hpp"
#include "topology.hpp"

namespace rovernav::bench {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;
constexpr double kTickS = static_cast<double>(config::kTickPeriodNs) * 1e-9;
//! The operator's keep-alive period (ticks): a no_op every 10 s keeps the rover's link-silence
//! monitor quiet with room for lost packets.
constexpr std::uint64_t kKeepAliveTicks = config::kLinkSilenceBoundTicks / 6U;
static_assert(kKeepAliveTicks * config::kTickPeriodNs ==
                  static_cast<std::uint64_t>(kKeepAliveS) * 1000000000ULL,
              "trials.hpp's kKeepAliveS is the keep-alive period");
std::uint64_t g_sim_time_ns = 0;  // the scheduler's clock on the bench: simulated time
std::uint64_t sim_now_ns() {
  return g_sim_time_ns;
}

//! The radius the footprint sweeps turning in place about its centre.
double swept_radius_m(const sim::RoverConfig& rover) {
  return std::hypot(rover.half_length_m, rover.half_width_m);
}

}  // namespace

const char* scenario_name(Scenario scenario) {
  switch (scenario) {
    case Scenario::kReactive:
      return "reactive";
    case Scenario::kUnobstructed:
      return "unobstructed";
    case Scenario::kObstructed:
      return "obstructed";
  }
  return "?";
}

bool parse_scenario(const std::string& name, Scenario* scenario) {
  for (Scenario s : {Scenario::kReactive, Scenario::kUnobstructed, Scenario::kObstructed}) {
    if (name == scenario_name(s)) {
      *scenario = s;
      return true;
    }
  }
  return false;
}

TrialSetup make_trial(Scenario scenario, const TrialOptions& options) {
  TrialSetup t;
  t.scenario = scenario;
  t.name = scenario_name(scenario);
  t.sim.world.seed = options.seed;
  t.sim.slip.seed = options.seed * 7919U + 13U;
  t.sim.render.noise_seed = options.seed * 104729U + 5U;
  if (!options.slip) {
    t.sim.slip = sim::SlipConfig::none();
  }
  t.level_px = options.level_px;
  switch (scenario) {
    case Scenario::kReactive:
      // A roam of about 80 iterations among rocks (section 5.1's trial).
      t.mode = navigation::Mode::kReactive;
      t.start = {1.2, 2.25, 0.0};
      t.goal_x_m = t.start.x_m;
      t.goal_y_m = t.start.y_m;
      t.max_iterations = 80;
      t.sim.world.random_rock_count = 20;
      t.sim.world.keep_clear = {{t.start.x_m, t.start.y_m, 0.8}};
      break;
    case Scenario::kUnobstructed:
      // A goal reachable almost directly, over soft sand and past medium rocks (Fig. 18).
      t.mode = navigation::Mode::kGoToGoal;
      t.start = {1.0, 1.2, 0.3};
      t.goal_x_m = 7.8;
      t.goal_y_m = 3.2;
      t.max_iterations = 200;
      t.sim.world.random_rock_count = 14;
      t.sim.world.keep_clear = {{t.start.x_m, t.start.y_m, 0.8}, {t.goal_x_m, t.goal_y_m, 0.6}};
      break;
    case Scenario::kObstructed: {
      // A goal behind an obstruction: a row of rocks across the direct line (Fig. 19).
      t.mode = navigation::Mode::kGoToGoal;
      t.start = {1.0, 2.0, 0.0};
      t.goal_x_m = 8.0;
      t.goal_y_m = 2.3;
      t.max_iterations = 200;
      t.sim.world.random_rock_count = 10;
      t.sim.world.keep_clear = {
          {t.start.x_m, t.start.y_m, 0.8}, {t.goal_x_m, t.goal_y_m, 0.6}, {4.5, 2.25, 1.6}};
      for (int i = 0; i < 7; ++i) {
        t.sim.world.placed_rocks.push_back(sim::Rock{4.5, 1.35 + 0.3 * i, 0.2, 0.16});
      }
      // The row is one cluster in a range map (its rocks are closer than the rover's width), which
      // fits no rock: the operator designates it as a line landmark too.
      t.rows.push_back(localisation::LineLandmark{4.5, 1.35, 4.5, 1.35 + 0.3 * 6, 0.2});
      // The operator bounds the row with one ellipse that holds every rock grown by the radius the
      // rover sweeps turning in place (the planner steers the rover's centre), 5 cm longer than
      // the row so grown: a rover that keeps outside it touches none of the row, end rocks too.
      const double grow_m = swept_radius_m(t.sim.rover);
      std::vector<ObstacleEllipse> row;
      for (const sim::Rock& rock : t.sim.world.placed_rocks) {
        row.push_back(ObstacleEllipse{rock.x_m, rock.y_m, rock.radius_m + grow_m,
                                      rock.radius_m + grow_m, 0.0});
      }
      t.obstacles.push_back(ellipse_of_length(row, 4.5, 2.25, kHalfPi, 0.9 + 0.2 + grow_m + 0.05));
      break;
    }
  }
  // The operator's tuning for this terrain (section 3.2). The sand's mean slip, which the filter
  // takes out of its prediction (dead reckoning keeps it): drives realise 68.9 % of the wheels'
  // travel and veer 0.0728 rad per metre, turns in place realise 50.1 % of the wheels' rotation.
  // Q per unit psi is the wheels' error about that mean squared over a step's psi (3.08 rad
  // driving, 0.54 rad turning), turns with their own Q. Both from `bench-calibrate` on the trial
  // CSVs of calibration seeds outside the reported ones (`rovernav-bench --seed 11 --seeds 10`).
  //
  // R: registration's error grows as maps thin out, so R is scaled by (500 / pairs)^2
  // (kVisionNoiseReferenceMatches); at 500 pairs it is 5 cm, 3.5 cm and 0.032 rad, above the rms
  // error `bench-registration` measures there, as the errors have heavy tails and come in runs.
  t.filter = estimation::default_filter_config();
  t.filter.drive_slip = 0.311;
  t.filter.veer_rad_per_m = 0.0728;
  t.filter.turn_slip = 0.499;
  t.filter.q_per_psi = estimation::Vector3(2.3e-4, 1.2e-5, 2.35e-4);
  t.filter.turn_noise_separate = true;
  t.filter.q_turn_per_psi = estimation::Vector3(2.1e-5, 2.0e-5, 1.27e-3);
  t.filter.r_spec = estimation::MeasurementNoiseSpec::kVariances;
  t.filter.r_diag = estimation::Vector3(2.5e-3, 1.2e-3, 1.0e-3);
  if (!options.slip) {  // the body follows the wheels: there is no mean slip to take out
    t.filter.drive_slip = 0.0;
    t.filter.veer_rad_per_m = 0.0;
    t.filter.turn_slip = 0.0;
  }
  const double swept_m = swept_radius_m(t.sim.rover);
  t.workspace = planning::Workspace{swept_m, swept_m, t.sim.world.size_x_m - swept_m,
                                    t.sim.world.size_y_m - swept_m};
  // The pit's walls are surveyed: their faces are line landmarks of radius 0 in every trial. A
  // wall in view is one long cluster, which fixes the pose across it; near a goal at the pit's
  // far end, or where a roam turns back from a wall, it is most of what the range map sees.
  const double sx = t.sim.world.size_x_m;
  const double sy = t.sim.world.size_y_m;
  t.walls = {{0.0, 0.0, sx, 0.0, 0.0},
             {sx, 0.0, sx, sy, 0.0},
             {sx, sy, 0.0, sy, 0.0},
             {0.0, sy, 0.0, 0.0, 0.0}};
  if (t.mode == navigation::Mode::kGoToGoal) {
    // The trial is defined by a goal the rover can reach: a draw of the random rocks whose
    // designated obstacles leave no corridor to it inside the pit is drawn again.
    for (std::uint32_t draw = 0; draw < kMaxRockDraws; ++draw) {
      t.sim.world.rock_draw = draw;
      if (goal_reachable(t, designated_obstacles(t, sim::World(t.sim.world)), kGoalCorridorM)) {
        break;
      }
    }
  }
  if (options.iterations != 0U) {
    t.max_iterations = options.iterations;
  }
  t.sim.rover.start = t.start;
  t.landmark_sightings = options.landmark_sightings;
  t.pose_margin_sigmas = options.pose_margin_sigmas;
  return t;
}

std::vector<ObstacleEllipse> designated_obstacles(const TrialSetup& setup,
                                                  const sim::World& world) {
  // User-designated obstacles, as in the paper: the rocks the rover must not touch, bounded by
  // circles grown by the radius the rover sweeps turning in place, plus any the scenario adds.
  std::vector<ObstacleEllipse> obstacles = setup.obstacles;
  std::vector<ObstacleEllipse> rocks;
  for (const ObstacleEllipse& rock : rock_obstacles(world, swept_radius_m(setup.sim.rover))) {
    bool covered = false;  // rocks inside an operator's ellipse are not designated again
    for (const ObstacleEllipse& e : setup.obstacles) {
      covered = covered || ellipse_contains(e, rock.x_m, rock.y_m);
    }
    if (!covered) {
      rocks.push_back(rock);
    }
  }
  // Rocks that crowd together are bounded by one ellipse, as the paper's operator drew them.
  const std::vector<FreePoint> free{{setup.start.x_m, setup.start.y_m},
                                    {setup.goal_x_m, setup.goal_y_m}};
  for (const ObstacleEllipse& e : merge_crowded(rocks, kCrowdedGapM, free)) {
    obstacles.push_back(e);
  }
  return obstacles;
}

bool goal_reachable(const TrialSetup& setup, const std::vector<ObstacleEllipse>& obstacles,
                    double corridor_m) {
  // Breadth-first search over a grid of the workspace: a cell is free when its centre is inside
  // the workspace less the planner's step clearance and outside every obstacle grown by what the
  // planner keeps from it plus half the corridor on each side.
  constexpr double kCellM = 0.05;
  const planning::Workspace& w = setup.workspace;
  const double clear_m = config::kStepClearanceM;
  const double grow_m = config::kFlowMarginM + config::kStepClearanceM + 0.5 * corridor_m;
  const double x0 = w.x_min_m + clear_m;
  const double y0 = w.y_min_m + clear_m;
  const int nx = static_cast<int>(std::floor((w.x_max_m - clear_m - x0) / kCellM)) + 1;
  const int ny = static_cast<int>(std::floor((w.y_max_m - clear_m - y0) / kCellM)) + 1;
  if (nx <= 0 || ny <= 0) {
    return false;
  }
  std::vector<ObstacleEllipse> grown;
  for (const ObstacleEllipse& e : obstacles) {
    grown.push_back(ObstacleEllipse{e.x_m, e.y_m, e.a_m + grow_m, e.b_m + grow_m, e.tilt_rad});
  }
  std::vector<std::uint8_t> state(static_cast<std::size_t>(nx * ny), 0);  // 1 blocked, 2 seen
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const double x = x0 + ix * kCellM;
      const double y = y0 + iy * kCellM;
      for (const ObstacleEllipse& e : grown) {
        if (ellipse_contains(e, x, y)) {
          state[static_cast<std::size_t>(iy * nx + ix)] = 1;
          break;
        }
      }
    }
  }
  const auto cell_of = [&](double x, double y) {
    const int ix = static_cast<int>(std::lround((x - x0) / kCellM));
    const int iy = static_cast<int>(std::lround((y - y0) / kCellM));
    return (ix < 0 || iy < 0 || ix >= nx || iy >= ny) ? -1 : iy * nx + ix;
  };
  const int start = cell_of(setup.start.x_m, setup.start.y_m);
  const int goal = cell_of(setup.goal_x_m, setup.goal_y_m);
  if (start < 0 || goal < 0 || state[static_cast<std::size_t>(start)] != 0 ||
      state[static_cast<std::size_t>(goal)] != 0) {
    return false;
  }
  std::vector<int> queue{start};
  state[static_cast<std::size_t>(start)] = 2;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int c = queue[head];
    if (c == goal) {
      return true;
    }
    const int cx = c % nx;
    const int cy = c / nx;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = cx + dx;
        const int y = cy + dy;
        if (x >= 0 && y >= 0 && x < nx && y < ny &&
            state[static_cast<std::size_t>(y * nx + x)] == 0) {
          state[static_cast<std::size_t>(y * nx + x)] = 2;
          queue.push_back(y * nx + x);
        }
      }
    }
  }
  return false;
}

planning::Obstacle planner_obstacle(const ObstacleEllipse& e) {
  return planning::Obstacle{std::fabs(e.a_m - e.b_m) < 1e-9 ? planning::ObstacleKind::kCylinder
                                                            : planning::ObstacleKind::kEllipse,
                            e.x_m,
                            e.y_m,
                            e.a_m,
                            e.b_m,
                            e.tilt_rad};
}

namespace {

//! The ground's end of the host-sim board's link, as a byte link for the ground station.
class GroundEnd final : public hal::SerialLink {
 public:
  std::size_t write(const std::uint8_t* data, std::size_t length) override {
    return topology::link.ground_write(data, length);
  }
  std::size_t read(std::uint8_t* data, std::size_t capacity) override {
    return topology::link.ground_read(data, capacity);
  }
};

commanding::Command filter_command(const estimation::FilterConfig& f,
                                   std::uint32_t noise_reference_matches) {
  commanding::Command c = commanding::make_command(commanding::Function::kSetFilter);
  commanding::FilterArgs& a = c.filter;
  for (int i = 0; i < 3; ++i) {
    a.q_per_psi[i] = f.q_per_psi[i];
    a.q_turn_per_psi[i] = f.q_turn_per_psi[i];
    a.r_diag[i] = f.r_diag[i];
    a.gains[i] = f.gains[i];
  }
  a.turn_noise_separate = f.turn_noise_separate;
  a.r_from_gains = f.r_spec == estimation::MeasurementNoiseSpec::kGains;
  a.drive_slip = f.drive_slip;
  a.turn_slip = f.turn_slip;
  a.veer_rad_per_m = f.veer_rad_per_m;
  a.gate_enabled = f.gate_enabled;
  a.gate_chi2 = f.gate_chi2;
  a.noise_reference_matches = noise_reference_matches;
  return c;
}

commanding::Command values_command(commanding::Function function,
                                   std::initializer_list<double> values) {
  commanding::Command c = commanding::make_command(function);
  int i = 0;
  for (double v : values) {
    c.values[i++] = v;
  }
  return c;
}

//! The commands that set a trial up, in the order an operator sends them, the mode last.
std::vector<commanding::Command> trial_commands(const TrialSetup& setup, const sim::World& world,
                                                const std::vector<ObstacleEllipse>& obstacles) {
  using commanding::Function;
  std::vector<commanding::Command> out;
  out.push_back(filter_command(setup.filter, kVisionNoiseReferenceMatches));
  const geometry::Pose2 start{setup.start.x_m + setup.filter_start_error.x_m,
                              setup.start.y_m + setup.filter_start_error.y_m,
                              setup.start.theta_rad + setup.filter_start_error.theta_rad};
  out.push_back(values_command(Function::kSetPose,
                               {start.x_m, start.y_m, start.theta_rad, setup.filter.p0_diag[0],
                                setup.filter.p0_diag[1], setup.filter.p0_diag[2]}));
  commanding::Command level = values_command(Function::kSetRangeMap, {config::kRefineDistanceM});
  level.level_px = setup.level_px;
  out.push_back(level);
  if (setup.landmark_sightings > 0U) {
    commanding::Command sightings = commanding::make_command(Function::kSetLandmarks);
    sightings.count = setup.landmark_sightings;
    out.push_back(sightings);
  }
  out.push_back(values_command(Function::kSetPoseMargin, {setup.pose_margin_sigmas}));
  if (setup.mode == navigation::Mode::kGoToGoal) {
    out.push_back(values_command(Function::kSetGoal, {setup.goal_x_m, setup.goal_y_m}));
    const planning::Workspace& w = setup.workspace;
    out.push_back(
        values_command(Function::kSetWorkspace, {w.x_min_m, w.y_min_m, w.x_max_m, w.y_max_m}));
    for (const ObstacleEllipse& e : obstacles) {
      const planning::Obstacle o = planner_obstacle(e);
      commanding::Command add =
          values_command(Function::kAddObstacle, {o.x_m, o.y_m, o.a_m, o.b_m, o.tilt_rad});
      add.obstacle_kind = o.kind == planning::ObstacleKind::kCylinder ? 0U : 1U;
      out.push_back(add);
    }
    if (setup.landmark_sightings > 0U) {
      // The operator's designated rocks, at their true place (as surveyed from above); the
      // localiser fuses only the large ones, the rest keep their clusters from being taken for
      // a large one.
      for (const sim::Rock& rock : world.rocks()) {
        if (rock.height_m > world.config().rock_clearance_m) {
          out.push_back(
              values_command(Function::kAddLandmark, {rock.x_m, rock.y_m, rock.radius_m}));
        }
      }
      for (const localisation::LineLandmark& row : setup.rows) {
        out.push_back(values_command(Function::kAddLineLandmark,
                                     {row.x0_m, row.y0_m, row.x1_m, row.y1_m, row.radius_m}));
      }
    }
  }
  if (setup.landmark_sightings > 0U) {
    for (const localisation::LineLandmark& wall : setup.walls) {
      out.push_back(values_command(Function::kAddLineLandmark,
                                   {wall.x0_m, wall.y0_m, wall.x1_m, wall.y1_m, wall.radius_m}));
    }
  }
  commanding::Command mode = commanding::make_command(Function::kSetMode);
  mode.mode = static_cast<std::uint8_t>(setup.mode);
  mode.count = setup.max_iterations;
  out.push_back(mode);
  return out;
}

TrialRecord to_trial_record(const telemetry::NavigationRecord& r, const sim::Simulator& sim,
                            const std::vector<geometry::Pose2>& truth_by_iteration) {
  TrialRecord rec;
  rec.iteration = static_cast<int>(r.iteration);
  rec.truth = sim.rover().true_pose2();
  rec.filter = {r.filtered_x_m, r.filtered_y_m, r.filtered_theta_rad};
  rec.dead_reckoned = {r.dead_reckoned_x_m, r.dead_reckoned_y_m, r.dead_reckoned_theta_rad};
  rec.p_xx_m2 = r.p_xx_m2;
  rec.p_yy_m2 = r.p_yy_m2;
  rec.p_tt_rad2 = r.p_tt_rad2;
  rec.step = motion::step_name(static_cast<motion::StepKind>(r.step));
  const auto vision = static_cast<navigation::VisionStatus>(r.vision);
  rec.vision = vision == navigation::VisionStatus::kFailed
                   ? std::string("failed_") + navigation::vision_failure_name(
                                                  static_cast<navigation::VisionFailure>(r.failure))
                   : std::string(navigation::vision_status_name(vision));
  if (r.motion_measured != 0U && r.reference_iteration < truth_by_iteration.size()) {
    rec.motion_measured = true;
    rec.vision_motion = {r.vision_dx_m, r.vision_dy_m, r.vision_dtheta_rad};
    rec.wheel_motion = {r.wheel_dx_m, r.wheel_dy_m, r.wheel_dtheta_rad};
    rec.true_motion = geometry::relative_pose(truth_by_iteration[r.reference_iteration], rec.truth);
    rec.registration_matches = r.icp_matches;
    rec.vision_noise_scale = r.vision_noise_scale;
  }
  rec.landmark_fixes = r.landmark_fixes;
  rec.relocalised = r.relocalised != 0U;
  return rec;
}

void take_final_counts(const telemetry::Housekeeping& h, TrialResult* result) {
  navigation::NavigationStats& n = result->stats;
  n.iterations = h.records;
  n.vision_used = h.vision_used;
  n.vision_rejected = h.vision_rejected;
  using F = navigation::VisionFailure;
  n.vision_failed[static_cast<std::size_t>(F::kAcquire)] = h.vision_failed_acquire;
  n.vision_failed[static_cast<std::size_t>(F::kRangeMap)] = h.vision_failed_range_map;
  n.vision_failed[static_cast<std::size_t>(F::kThinMap)] = h.vision_failed_thin_map;
  n.vision_failed[static_cast<std::size_t>(F::kRegistration)] = h.vision_failed_registration;
  n.vision_failed[static_cast<std::size_t>(F::kImplausible)] = h.vision_failed_implausible;
  n.turns_left = h.turns_left;
  n.turns_right = h.turns_right;
  n.forwards = h.forwards;
  n.steps_stalled = h.steps_stalled;
  localisation::LocaliserStats& l = result->localisation;
  l.landmark_fixes = h.landmark_fixes;
  l.landmark_rejected = h.landmark_rejected;
  l.landmark_inconsistent = h.landmark_inconsistent;
  l.landmark_lone_far = h.landmark_lone_far;
  l.landmark_lone_unseen = h.landmark_lone_unseen;
  l.line_fixes = h.line_fixes;
  l.line_rejected = h.line_rejected;
  l.lost_wall_maps = h.lost_wall_maps;
  l.relocalisations = h.relocalisations;
  result->goal_declared = h.goal_reached != 0U;
}

constexpr commanding::Function kClearSafeMode = commanding::Function::kClearSafeMode;

constexpr std::uint64_t kNsPerS = 1000000000ULL;
constexpr std::uint32_t kUntilCleared = 0xFFFFFFFFU;
constexpr std::uint64_t kTicksPerS = kNsPerS / config::kTickPeriodNs;
constexpr std::uint32_t kNoRange = 0xFFFFFFFFU;

enum class IdleAction : std::uint8_t { kFinish, kRecover, kWait };

//! The bench's hand on the simulated hardware and the operator at the ground station, for a
//! trial's fault plan (setup.faults). Inactive without one: it only collects the events.
//!
//! Where a fault lands: when the ground sees iteration k's record (the tick after it was taken;
//! step k has begun), the faults planned for iteration k + 1 are armed. The camera's (timeouts,
//! blank and saturated frames) are injected at once and hit the next acquisition: iteration
//! k + 1's, or k + 2's when k + 1's was made in this very tick (step k failed on its first
//! command), which the row then says. The step's wait for that acquisition (the grabber's count
//! of attempts rises: step k is over, step k + 1 not begun) and are armed then: a motor fault
//! fails the next command (its row made then; dropped when the next acquisition comes first),
//! stuck or timed-out encoders last until the next acquisition; a stall
//! or a slide waits until a side is driven (step k + 1 has begun) and is dropped when the next
//! acquisition comes first (the step never moved).
class FaultInjector {
 public:
  FaultInjector(const TrialSetup& setup, sim::Simulator* sim, FaultOutcome* out)
      : setup_(setup), sim_(sim), out_(out), active_(setup.faults.active) {}

  std::uint32_t iteration_offset() const { return offset_; }
  bool is_recovery_command(int sequence) const {
    return std::find(recovery_sequences_.begin(), recovery_sequences_.end(), sequence) !=
           recovery_sequences_.end();
  }

  //! True while an injected link silence lasts: the ground sends nothing.
  bool silent(std::uint64_t now_ns) const { return now_ns < silent_until_ns_; }

  void before_background() { attempts_at_tick_start_ = topology::cameras.attempts(); }

  void after_background(std::uint64_t now_ns) {
    const std::uint32_t attempts = topology::cameras.attempts();
    if (!active_ || attempts == attempts_at_tick_start_) {
      return;
    }
    // An acquisition: what was armed for the step before it ends, what waits for it is armed.
    if (encoders_until_attempts_ != 0U && attempts > encoders_until_attempts_) {
      topology::encoders.inject_timeouts(0);
      topology::encoders.inject_stuck_side(hal::Side::kLeft, 0);
      encoders_until_attempts_ = 0;
      close_encoder_rows();
    }
    if (motor_pending_ && attempts > motor_waiting_.armed_attempts) {
      topology::motors.inject_faults(0);  // no command came in its step
      motor_pending_ = false;
      ++out_->not_injected;
    }
    std::vector<Waiting> still_waiting;
    for (const Waiting& w : wait_motion_) {
      if (attempts > w.armed_attempts) {
        ++out_->not_injected;  // the step never moved
      } else {
        still_waiting.push_back(w);
      }
    }
    wait_motion_ = still_waiting;
    for (const Waiting& w : wait_acquire_) {
      arm_step_fault(w.fault, w.iteration, now_ns);
    }
    wait_acquire_.clear();
  }

  void on_record(std::uint32_t iteration, std::uint64_t now_ns) {
    records_seen_ = iteration + 1U;
    if (!active_) {
      return;
    }
    const bool acquired = topology::cameras.attempts() > attempts_at_tick_start_;
    const std::vector<PlannedFault>& plan = setup_.faults.faults;
    for (; next_ < plan.size() && plan[next_].iteration <= iteration + 1U; ++next_) {
      const PlannedFault& f = plan[next_];
      if (f.iteration < iteration + 1U) {
        ++out_->not_injected;
        continue;
      }
      switch (f.kind) {
        case FaultKind::kCameraTimeout:
        case FaultKind::kBlankFrame:
        case FaultKind::kSaturatedFrame:
          if (f.kind == FaultKind::kCameraTimeout) {
            topology::cameras.inject_timeouts(kCameraTimeoutAcquisitions);
          } else if (f.kind == FaultKind::kBlankFrame) {
            topology::cameras.inject_blank_frames(1);
          } else {
            topology::cameras.inject_saturated_frames(1);
          }
          add_row(f.kind, acquired ? iteration + 2U : iteration + 1U, now_ns);
          break;
        case FaultKind::kLinkSilence:
          silent_until_ns_ = now_ns + static_cast<std::uint64_t>(kLinkSilenceS) * kNsPerS;
          extra_ticks_ += static_cast<std::uint64_t>(kLinkSilenceS) * kTicksPerS;
          add_row(f.kind, iteration + 1U, now_ns);
          break;
        default:
          if (acquired) {
            arm_step_fault(f, iteration + 1U, now_ns);
          } else {
            wait_acquire_.push_back(Waiting{f, iteration + 1U, 0});
          }
          break;
      }
    }
  }

  void on_event(const telemetry::EventPacket& e, std::uint64_t now_ns) {
    out_->events.push_back(TrialEvent{e, offset_, static_cast<double>(now_ns) * 1e-9});
    if (!active_ || (e.id != kEventSafeModeEntered && e.id != kEventFaultDetected &&
                     e.id != kEventSafeModeLeft)) {
      return;
    }
    const std::uint32_t iteration = static_cast<std::uint32_t>(std::max(0, e.arg1)) + offset_;
    if (e.id == kEventSafeModeLeft) {
      in_safe_mode_ = false;
      // Raised as clear_safe_mode is executed, its iteration the stopped mission's: the pose was
      // reported lost until the last record.
      close_pose_lost(records_seen_ == 0U ? 0U : records_seen_ - 1U);
      return;
    }
    match_fault_event(e.id, e.arg0, iteration, &out_->rows);
    const bool lost = e.arg0 == static_cast<std::int32_t>(FaultId::kPoseLost);
    if (lost && (pose_lost_.empty() || pose_lost_.back().second != kNoRange)) {
      pose_lost_.emplace_back(iteration, kNoRange);
    }
    if (e.id == kEventSafeModeEntered) {
      ++out_->safe_mode_entries;
      in_safe_mode_ = true;
    }
    if (e.id == kEventSafeModeEntered || lost ||
        e.arg0 == static_cast<std::int32_t>(FaultId::kLinkSilent)) {
      stop_pending_ = true;
      recover_at_ns_ = now_ns + static_cast<std::uint64_t>(kOperatorWaitS) * kNsPerS;
    }
  }

  //! The rover is idle after `records` records: true when the operator will recover it.
  //! What the bench does when the rover reports itself idle: with a fault plan, it waits for the
  //! next housekeeping (a second) before it ends the trial, so that the events raised as the
  //! mission stopped (they may come down after the idle report) are seen; a safe mode or a stop
  //! for a fault among them is recovered.
  IdleAction on_idle(std::uint32_t records, bool goal_declared, std::uint64_t now_ns) {
    if (!active_) {
      return IdleAction::kFinish;
    }
    if (stop_pending_ && !goal_declared && records < setup_.max_iterations) {
      idle_for_recovery_ = true;
      idle_since_ns_ = 0;
      return IdleAction::kRecover;
    }
    if (idle_since_ns_ == 0U) {
      idle_since_ns_ = now_ns;
      extra_ticks_ += 2U * kTicksPerS;
      return IdleAction::kWait;
    }
    return now_ns - idle_since_ns_ < kNsPerS ? IdleAction::kWait : IdleAction::kFinish;
  }

  //! Sends the operator's recovery when it is due: the set_mode's sequence, -1 for
  //! nothing of note, -2 when a recovery could not go up (out_->recovery_error says why).
  int operator_commands(ground::GroundStation* station, std::uint64_t now_ns,
                        std::uint64_t* max_ticks) {
    if (!active_) {
      return -1;
    }
    *max_ticks += extra_ticks_;
    extra_ticks_ = 0;
    if (silent(now_ns) || !idle_for_recovery_ || now_ns < recover_at_ns_) {
      return -1;
    }
    // A stop for a lost pose is no safe mode: the mission is only started again.
    const int clear =
        in_safe_mode_ ? station->send(commanding::make_command(kClearSafeMode), now_ns) : 0;
    if (clear < 0) {
      out_->recovery_error = "the uplink could not take the clear_safe_mode command";
      return -2;
    }
    commanding::Command mode = commanding::make_command(commanding::Function::kSetMode);
    mode.mode = static_cast<std::uint8_t>(setup_.mode);
    mode.count = setup_.max_iterations - records_seen_;
    const int sequence = station->send(mode, now_ns);
    if (sequence < 0) {
      out_->recovery_error = "the uplink could not take the recovery's set_mode command";
      return -2;
    }
    if (in_safe_mode_) {
      recovery_sequences_.push_back(clear);
    }
    recovery_sequences_.push_back(sequence);
    close_pose_lost(records_seen_ == 0U ? 0U : records_seen_ - 1U);
    offset_ = records_seen_;  // the new mission's iteration 0 is the trial's next
    stop_pending_ = false;
    idle_for_recovery_ = false;
    ++out_->recoveries;
    *max_ticks += (static_cast<std::uint64_t>(kOperatorWaitS) + 5U) * kTicksPerS;
    return sequence;
  }

  //! Before the world moves: a stall or slide waiting for its step lands once a side is driven.
  void before_advance(std::uint64_t now_ns) {
    if (motor_pending_ && topology::motors.faults() > motor_faults_at_arm_) {
      motor_pending_ = false;
      add_row(FaultKind::kMotorFault, motor_waiting_.iteration, now_ns);
    }
    if (wait_motion_.empty() || (sim_->rover().drive(hal::Side::kLeft) == hal::Drive::kOff &&
                                 sim_->rover().drive(hal::Side::kRight) == hal::Drive::kOff)) {
      return;
    }
    for (const Waiting& w : wait_motion_) {
      if (w.fault.kind == FaultKind::kWheelStall) {
        sim_->stall_side(w.fault.side, kWheelStallS);
      } else {
        const double sign = w.fault.side == hal::Side::kLeft ? 1.0 : -1.0;
        sim_->slide(0.0, sign * kSlideSidewaysM, sign * kSlideTurnRad);
      }
      add_row(w.fault.kind, w.iteration, now_ns);
    }
    wait_motion_.clear();
  }

  void finish(TrialResult* result, std::uint32_t rock_contacts) {
    FaultOutcome& o = *out_;
    o.camera_attempts = topology::cameras.attempts();
    o.camera_timeouts = topology::cameras.timeouts();
    o.encoder_timeouts = topology::encoders.timeouts();
    o.motor_faults = topology::motors.faults();
    if (!active_) {
      return;
    }
    close_encoder_rows();  // armed when the trial ended: masked unless a step followed
    o.not_injected +=
        static_cast<std::uint32_t>(setup_.faults.faults.size() - next_ + wait_acquire_.size() +
                                   wait_motion_.size() + (motor_pending_ ? 1U : 0U));
    o.summary = summarize_faults(o.rows, result->records, pose_lost_, rock_contacts,
                                 o.safe_mode_entries, o.recoveries);
  }

 private:
  struct Waiting {
    PlannedFault fault;
    std::uint32_t iteration;       // the iteration it lands in
    std::uint32_t armed_attempts;  // the grabber's attempts when armed
  };

  void add_row(FaultKind kind, std::uint32_t iteration, std::uint64_t now_ns) {
    FaultRow row{};
    row.kind = kind;
    row.injected_iteration = iteration;
    row.injected_time_s = static_cast<double>(now_ns) * 1e-9;
    out_->rows.push_back(row);
  }

  void arm_step_fault(const PlannedFault& f, std::uint32_t iteration, std::uint64_t now_ns) {
    const std::uint32_t attempts = topology::cameras.attempts();
    switch (f.kind) {
      case FaultKind::kEncoderTimeout:
        topology::encoders.inject_timeouts(kUntilCleared);
        encoders_until_attempts_ = attempts;
        add_encoder_row(f.kind, iteration, now_ns);
        break;
      case FaultKind::kEncoderStuck:
        topology::encoders.inject_stuck_side(f.side, kUntilCleared);
        encoders_until_attempts_ = attempts;
        add_encoder_row(f.kind, iteration, now_ns);
        break;
      case FaultKind::kMotorFault:
        // Its row is made when a command fails (before_advance): a step that never commands the
        // motors leaves it not injected.
        topology::motors.inject_faults(1);
        motor_pending_ = true;
        motor_waiting_ = Waiting{f, iteration, attempts};
        motor_faults_at_arm_ = topology::motors.faults();
        break;
      case FaultKind::kWheelStall:
      case FaultKind::kSlide:
        wait_motion_.push_back(Waiting{f, iteration, attempts});
        break;
      default:
        break;
    }
  }

  // Encoder faults land in whatever steps run until they are cleared: the row remembers the
  // reads then, as only a step reads the encoders.
  void add_encoder_row(FaultKind kind, std::uint32_t iteration, std::uint64_t now_ns) {
    if (encoder_rows_.empty()) {
      encoder_reads_at_arm_ = topology::encoders.reads();
    }
    encoder_rows_.push_back(out_->rows.size());
    add_row(kind, iteration, now_ns);
  }

  // Cleared (or the trial over): with no read since they were armed no detector could see them.
  void close_encoder_rows() {
    const bool no_step = topology::encoders.reads() == encoder_reads_at_arm_;
    for (const std::size_t row : encoder_rows_) {
      out_->rows[row].masked = no_step;
    }
    encoder_rows_.clear();
  }

  void close_pose_lost(std::uint32_t iteration) {
    if (!pose_lost_.empty() && pose_lost_.back().second == kNoRange) {
      pose_lost_.back().second = std::max(iteration, pose_lost_.back().first);
    }
  }

  const TrialSetup& setup_;
  sim::Simulator* sim_;
  FaultOutcome* out_;
  bool active_;
  std::size_t next_ = 0;  // the plan's next fault
  std::uint32_t attempts_at_tick_start_ = 0;
  std::uint32_t records_seen_ = 0;
  std::uint32_t offset_ = 0;
  std::vector<Waiting> wait_acquire_;
  std::vector<Waiting> wait_motion_;
  bool motor_pending_ = false;  // a motor fault armed, no command failed yet
  Waiting motor_waiting_{};
  std::uint32_t motor_faults_at_arm_ = 0;
  std::uint32_t encoders_until_attempts_ = 0;  // stuck or timed-out encoders: cleared after
  std::vector<std::size_t> encoder_rows_;      // the rows of the encoder faults armed now
  std::uint32_t encoder_reads_at_arm_ = 0;
  std::uint64_t silent_until_ns_ = 0;
  std::uint64_t extra_ticks_ = 0;
  bool stop_pending_ = false;
  bool idle_for_recovery_ = false;
  bool in_safe_mode_ = false;  // entered, not yet left: a recovery clears it first
  std::uint64_t recover_at_ns_ = 0;
  std::uint64_t idle_since_ns_ = 0;  // the first idle report not followed by a recovery
  std::vector<int> recovery_sequences_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pose_lost_;
};

}  // namespace

bool run_trial(const TrialSetup& setup, const ProgressFn& progress, TrialResult* result,
               std::string* error) {
  return run_trial(setup, progress, TrialLink{}, result, error);
}

bool run_trial(const TrialSetup& setup, const ProgressFn& progress, const TrialLink& link,
               TrialResult* result, std::string* error) {
  std::uint8_t key[config::kAuthKeyBytes];
  if (!ground::read_key_file(
          link.key_path.empty() ? ground::default_test_key_path() : link.key_path, key, error)) {
    return false;
  }
  sim::Simulator sim(setup.sim);
  // The board's devices are attached to this world for the trial, and detached before it goes.
  struct Detach {
    ~Detach() { topology::detach(); }
  } const detach_at_exit;
  g_sim_time_ns = 0;
  if (!topology::configure(&sim, sim_now_ns) || !topology::command_keys.load(kKeyId, key)) {
    *error = "the host-sim topology refused its configuration";
    return false;
  }
  // The board boots idle with its calibration (the rig's camera models) and flight defaults;
  // everything the trial sets goes up as commands.
  const navigation::MissionConfig boot = navigation::default_mission_config(
      sim.rig().left_model(), sim.rig().right_model(), navigation::Mode::kIdle, setup.start);
  if (!topology::sequencer.configure(boot)) {
    *error = "the navigation sequencer refused its boot configuration";
    return false;
  }
  const std::vector<ObstacleEllipse> obstacles = designated_obstacles(setup, sim.world());
  result->rocks = sim.world().rocks();
  if (setup.mode == navigation::Mode::kGoToGoal) {
    result->obstacles = obstacles;
  }
  GroundEnd ground_end;
  ground::GroundStation station(&ground_end, key, kKeyId);
  if (link.tap) {
    station.set_tap(link.tap);
  }
  const std::vector<commanding::Command> commands = trial_commands(setup, sim.world(), obstacles);
  int mode_sequence = -1;
  for (const commanding::Command& c : commands) {
    mode_sequence = station.send(c, g_sim_time_ns);
    if (mode_sequence < 0) {
      *error = std::string("the uplink could not take the ") +
               commanding::function_name(c.function) + " command";
      return false;
    }
  }

  // Setup commands take a few ticks to go up; the mission is bounded as before from there (an
  // injected link silence or a recovery extends the bound by its own time).
  std::uint64_t max_ticks = std::uint64_t{setup.max_iterations} * 2000U + 1000U;
  bool started = false;
  bool finished = false;
  std::uint64_t tick = 0;
  std::vector<geometry::Pose2> truth_by_iteration;  // the true pose each record was taken at
  FaultInjector faults(setup, &sim, &result->faults);
  for (; tick < max_ticks && !finished; ++tick) {
    topology::scheduler.on_tick();
    faults.before_background();
    // The background job runs until it waits for the step executor (each call is one stage).
    for (int slice = 0; slice < 64; ++slice) {
      if (!topology::scheduler.run_background()) {
        break;
      }
    }
    faults.after_background(g_sim_time_ns);
    for (const ground::Telemetry& t : station.poll(g_sim_time_ns)) {
      if (finished && t.kind != ground::Telemetry::Kind::kEvent) {
        continue;  // the trial is over; the events in the same batch are still its findings
      }
      switch (t.kind) {
        case ground::Telemetry::Kind::kAck: {
          const auto outcome = static_cast<telemetry::AckOutcome>(t.ack.outcome);
          if (outcome == telemetry::AckOutcome::kRejected ||
              outcome == telemetry::AckOutcome::kFailed) {
            const std::string what =
                std::string("the flight software ") + telemetry::ack_outcome_name(outcome) +
                " the " +
                commanding::function_name(static_cast<commanding::Function>(t.ack.function_code)) +
                " command (packet " + std::to_string(t.ack.command_sequence) +
                "): " + commanding::reason_name(static_cast<commanding::Reason>(t.ack.reason));
            if (faults.is_recovery_command(t.ack.command_sequence)) {
              // A refused recovery ends the trial, not the run: it is the finding.
              result->faults.recovery_error = what;
              finished = true;
              break;
            }
            *error = what;
            return false;
          }
          started = started || (outcome == telemetry::AckOutcome::kCompleted &&
                                t.ack.command_sequence == mode_sequence);
          break;
        }
        case ground::Telemetry::Kind::kNavigation: {
          // A record reaches the ground the tick after it was taken, before the rover has moved
          // (its step starts at that tick and the world advances after it): the pose now is the
          // pose it was taken at.
          telemetry::NavigationRecord r = t.navigation;
          r.iteration += faults.iteration_offset();
          r.reference_iteration += faults.iteration_offset();
          truth_by_iteration.resize(r.iteration + 1U, sim.rover().true_pose2());
          truth_by_iteration[r.iteration] = sim.rover().true_pose2();
          result->records.push_back(to_trial_record(r, sim, truth_by_iteration));
          if (progress) {
            progress(result->records.back(), setup.max_iterations);
          }
          faults.on_record(r.iteration, g_sim_time_ns);
          break;
        }
        case ground::Telemetry::Kind::kHousekeeping:
          if (started &&
              t.housekeeping.phase == static_cast<std::uint8_t>(navigation::Phase::kIdle)) {
            take_final_counts(t.housekeeping, result);
            // A mission the flight software stopped for a fault goes on after the operator's
            // recovery; any other idle is the trial's end.
            switch (faults.on_idle(static_cast<std::uint32_t>(result->records.size()),
                                   result->goal_declared, g_sim_time_ns)) {
              case IdleAction::kRecover:
                started = false;
                break;
              case IdleAction::kWait:
                break;
              case IdleAction::kFinish:
                finished = true;
                break;
            }
          }
          break;
        case ground::Telemetry::Kind::kEvent:
          faults.on_event(t.event, g_sim_time_ns);
          break;
        case ground::Telemetry::Kind::kObstacle:
        case ground::Telemetry::Kind::kRangeMap:
          break;
      }
    }
    if (finished) {
      break;
    }
    // The operator's keep-alive, except while an injected link silence lasts.
    if (tick % kKeepAliveTicks == kKeepAliveTicks - 1U && !faults.silent(g_sim_time_ns)) {
      if (station.send(commanding::make_command(commanding::Function::kNoOp), g_sim_time_ns) < 0) {
        *error = "the uplink could not take a keep-alive no_op command";
        return false;
      }
      ++result->faults.keep_alives;
    }
    // The operator's recovery, when one is due.
    const int sent = faults.operator_commands(&station, g_sim_time_ns, &max_ticks);
    if (sent == -2) {
      finished = true;  // the recovery could not go up: recovery_error says why
      break;
    }
    if (sent >= 0) {
      mode_sequence = sent;
    }
    faults.before_advance(g_sim_time_ns);
    sim.advance(kTickS);
    g_sim_time_ns += config::kTickPeriodNs;
  }
  faults.finish(result, static_cast<std::uint32_t>(sim.rover().rock_collisions()));
  result->ticks = tick;
  result->sim_time_s = static_cast<double>(tick) * kTickS;
  result->wall_contacts = sim.rover().wall_contacts();
  const geometry::Pose2 truth = sim.rover().true_pose2();
  result->true_goal_distance_m = std::hypot(truth.x_m - setup.goal_x_m, truth.y_m - setup.goal_y_m);
  std::string goal = "n/a";
  if (setup.mode == navigation::Mode::kGoToGoal) {
    goal =
        (result->goal_declared && result->true_goal_distance_m <= kGoalToleranceM) ? "yes" : "no";
  }
  result->row = summarize_trial(setup.name, result->records, goal,
                                static_cast<int>(sim.rover().rock_collisions()));
  return true;
}

}  // namespace rovernav::bench
