// rovernav-bench: the paper's trials (section 5, Table 1) with the flight software closed in a
// loop with the simulated rover in the simulated sand pit.

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fsw/config/link_config.hpp"
#include "fsw/config/planning_config.hpp"
#include "fsw/guidance/guidance.hpp"
#include "tools/bench/faults.hpp"
#include "tools/bench/trials.hpp"
#include "tools/common/args.hpp"
#include "tools/common/file_io.hpp"
#include "tools/common/pcap_writer.hpp"

namespace {

using namespace rovernav::bench;

constexpr const char* kUsage =
    "usage: rovernav-bench [--scenario reactive|unobstructed|obstructed|all] [--seed N]\n"
    "                      [--level 16|8|4|2|1] [--iterations N] [--seeds COUNT] [--no-slip]\n"
    "                      [--landmarks N] [--out DIR] [--pcap FILE] [--faults SPEC]\n"
    "                      [--pose-error DX,DY,DTHETA] [--pose-margin SIGMAS]\n"
    "\n"
    "Runs the paper's section-5 trials: the flight software, as built for the host-sim board,\n"
    "drives a simulated six-wheel rover in a simulated 9.1 x 4.5 m sand pit with wheel slip,\n"
    "seeing it only through its stereo cameras and wheel encoders.\n"
    "\n"
    "  --scenario S   reactive (a roam of 80 iterations), unobstructed (a goal reachable almost\n"
    "                 directly), obstructed (a goal behind a row of rocks), or all (default)\n"
    "  --seed N       world, slip and sensor-noise seed (default 1); same seed, same output\n"
    "  --level L      range-map level (default 1)\n"
    "  --iterations N iteration bound per trial (default: 80 reactive, 200 goal trials)\n"
    "  --seeds COUNT  run seeds N .. N+COUNT-1, each into DIR/seed-<n>/, and summarise how the\n"
    "                 figures spread in DIR/spread.csv\n"
    "  --no-slip      the body follows the wheels exactly (dead reckoning is then exact)\n"
    "  --landmarks N  every trial: the rover fixes its pose on the pit's walls as lines; goal\n"
    "                 trials also on the designated rocks of radius 0.2 m or more, when N\n"
    "                 sightings that agree are in one range map, and on the obstructed\n"
    "                 trial's row of rocks as a line (default 1); 0: none, vision motions\n"
    "                 and wheels alone as in the paper\n"
    "  --pose-error DX,DY,DTHETA  the filter (and dead reckoning) start this far off the\n"
    "                 true start, in m, m and rad (world frame, each within +-1), as sure of it\n"
    "                 as of the truth: a test of the safety that must not depend on the pose\n"
    "                 (default 0,0,0)\n"
    "  --pose-margin SIGMAS  goal trials: the planner grows every obstacle by this many\n"
    "                 standard deviations of how much nearer the pose's uncertainty lets it be,\n"
    "                 and the rover stops when that closes its way to the goal (0-5; default 0,\n"
    "                 the paper's planner, which trusts the pose; the flight default is 3)\n"
    "  --out DIR      output folder (default: a new bench-YYYYmmdd-HHMMSS in the current one)\n"
    "  --pcap FILE    also capture the command and telemetry link of every trial, in order, as\n"
    "                 one pcap file (each space packet a UDP datagram: telemetry to port 50000,\n"
    "                 commands to 50001; tshark -r FILE -d udp.port==50000,ccsds\n"
    "                 -d udp.port==50001,ccsds -o ccsds.global_pref_checkword:no), and list\n"
    "                 each trial's packets in <trial>_link.csv\n"
    "  --faults SPEC  inject faults in the simulated devices and world: 'random' (every kind at\n"
    "                 0.05 per iteration, about 4 per kind in 80 iterations), or a comma list\n"
    "                 of KIND@ITER (once, landing in iteration ITER >= 1 of every trial) and\n"
    "                 KIND:RATE (probability per iteration, drawn from the seed and the trial).\n"
    "                 KIND: camera_timeout (2 acquisitions time out), blank_frame,\n"
    "                 saturated_frame (a pair all 0 or all 255, delivered as good),\n"
    "                 encoder_stuck (a side's encoders frozen for the step), encoder_timeout\n"
    "                 (every encoder read of the step times out), wheel_stall (a side blocked\n"
    "                 3 s in the step), motor_fault (the next motor command fails), slide\n"
    "                 (0.25 m sideways and 0.15 rad in the step, unseen by the wheels),\n"
    "                 link_silence (the ground sends nothing for 120 s, its keep-alive no_op\n"
    "                 every 10 s included). After a safe mode or a mission stopped for a lost\n"
    "                 pose or a silent link the ground waits 5 s and sends clear_safe_mode\n"
    "                 and set_mode with the iterations left. Writes\n"
    "                 faults.csv (one row per fault injected: when, whether and when the\n"
    "                 flight software's fault protection reported it, and its response) and\n"
    "                 faults_summary.csv (per trial), and prints a fault summary\n"
    "\n"
    "Writes per trial <trial>.csv (truth, filter, dead reckoning, covariance, step, vision per\n"
    "iteration; the motion since the vision reference that registration measured, the\n"
    "wheels said less the filter's mean slip, and the rover made; registration's pairs and the\n"
    "scale on R), <trial>_trajectory.png, <trial>_error.png and, when registration\n"
    "measured a motion, <trial>_capture.png (its heading error against the prediction's);\n"
    "for goal trials <trial>_obstacles.csv, the designated obstacles as rovernav-plan reads\n"
    "them (the command that replays the planner alone is printed); table.csv; and\n"
    "motion_errors.csv (per trial, rms error of the registrations the filter used against the\n"
    "truth, and of the wheels' prediction over the same steps; the registrations' mean\n"
    "heading error after forward steps, left and right turns; their count and heading rms\n"
    "where the prediction's heading change (wheels less the mean slip) missed the true one\n"
    "by under 0.04, 0.04-0.08 and from 0.08 rad). Prints the table beside the paper's\n"
    "Table 1. Exit status: 0 done, 1 a trial could not run or write, 2 usage.\n";

bool parse_uint(const char* text, unsigned long long max, unsigned long long* value) {
  if (text == nullptr || *text == '\0') {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text, &end, 10);
  if (errno != 0 || *end != '\0' || v > max || text[0] == '-') {
    return false;
  }
  *value = v;
  return true;
}

struct Options {
  std::vector<Scenario> scenarios{Scenario::kReactive, Scenario::kUnobstructed,
                                  Scenario::kObstructed};
  TrialOptions trial;
  unsigned long long seeds = 1;
  std::string out_dir;
  std::string pcap_path;
  FaultSpec faults;
  rovernav::geometry::Pose2 pose_error{0.0, 0.0, 0.0};
};

//! "DX,DY,DTHETA", each within +-1 (m, m, rad).
bool parse_pose_error(const char* text, rovernav::geometry::Pose2* out) {
  double v[3] = {0.0, 0.0, 0.0};
  std::string rest = text;
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = rest.find(',');
    if ((k < 2) != (comma != std::string::npos)) {
      return false;
    }
    const std::string item = rest.substr(0, comma);
    if (!rovernav::tools::parse_double(item.c_str(), -1.0, 1.0, &v[k])) {
      return false;
    }
    rest = comma == std::string::npos ? std::string() : rest.substr(comma + 1);
  }
  *out = rovernav::geometry::Pose2{v[0], v[1], v[2]};
  return true;
}

//! The link capture of a run: one pcap for every trial, each trial's times after the last's.
struct LinkCapture {
  rovernav::tools::PcapWriter pcap;
  std::uint64_t offset_ns = 0;  // where this trial's board time 0 falls in the capture
  std::uint64_t last_ns = 0;
  std::string listing;  // this trial's <trial>_link.csv
  std::string error;    // the first write failure
};

int parse(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const char* value = (i + 1 < argc) ? argv[i + 1] : nullptr;
    unsigned long long v = 0;
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (arg == "--no-slip") {
      o->trial.slip = false;
      continue;
    }
    if (value == nullptr) {
      std::fprintf(stderr, "rovernav-bench: %s needs a value (see --help)\n", arg.c_str());
      return 2;
    }
    ++i;
    if (arg == "--scenario") {
      Scenario s{};
      if (std::strcmp(value, "all") == 0) {
        continue;
      }
      if (!parse_scenario(value, &s)) {
        std::fprintf(stderr, "rovernav-bench: unknown scenario '%s'\n", value);
        return 2;
      }
      o->scenarios = {s};
    } else if (arg == "--seed" && parse_uint(value, 1ULL << 40, &v)) {
      o->trial.seed = v;
    } else if (arg == "--level" && parse_uint(value, 16, &v) &&
               (v == 16 || v == 8 || v == 4 || v == 2 || v == 1)) {
      o->trial.level_px = static_cast<std::uint8_t>(v);
    } else if (arg == "--iterations" && parse_uint(value, 1000, &v) && v > 0) {
      o->trial.iterations = static_cast<std::uint32_t>(v);
    } else if (arg == "--seeds" && parse_uint(value, 1000, &v) && v > 0) {
      o->seeds = v;
    } else if (arg == "--landmarks" &&
               parse_uint(value, rovernav::config::kMaxClustersPerMap, &v)) {
      o->trial.landmark_sightings = static_cast<std::uint32_t>(v);
    } else if (arg == "--pose-error" && parse_pose_error(value, &o->pose_error)) {
      continue;  // parsed into o->pose_error
    } else if (arg == "--pose-margin" &&
               rovernav::tools::parse_double(value, 0.0,
                                             rovernav::config::kMaxCommandPoseMarginSigmas,
                                             &o->trial.pose_margin_sigmas)) {
      continue;  // parsed into o->trial.pose_margin_sigmas
    } else if (arg == "--out") {
      o->out_dir = value;
    } else if (arg == "--pcap") {
      o->pcap_path = value;
    } else if (arg == "--faults") {
      std::string error;
      if (!parse_fault_spec(value, &o->faults, &error) || o->faults.empty()) {
        std::fprintf(stderr, "rovernav-bench: %s (see --help)\n",
                     error.empty() ? "--faults needs at least one item" : error.c_str());
        return 2;
      }
    } else {
      std::fprintf(stderr, "rovernav-bench: bad %s '%s' (see --help)\n", arg.c_str(), value);
      return 2;
    }
  }
  return -1;
}

void progress_line(const std::string& name, std::uint64_t seed, const TrialRecord& r,
                   std::uint32_t max_iterations) {
  const double filter_m = std::hypot(r.filter.x_m - r.truth.x_m, r.filter.y_m - r.truth.y_m);
  const double dr_m =
      std::hypot(r.dead_reckoned.x_m - r.truth.x_m, r.dead_reckoned.y_m - r.truth.y_m);
  std::fprintf(stderr,
               "\r[%s seed %llu] iteration %3d/%u  filter error %5.2f m  dead reckoning %5.2f m"
               "  vision %-22s",
               name.c_str(), static_cast<unsigned long long>(seed), r.iteration, max_iterations,
               filter_m, dr_m, r.vision.c_str());
  std::fflush(stderr);
}

// The fault summary after the table: per trial, what was injected and reported, and per kind.
void print_fault_summary(const std::vector<std::pair<std::string, FaultOutcome>>& outcomes) {
  std::printf(
      "faults         injected detected masked max_latency rock_contacts nan unreported_3sigma "
      "safe_modes recoveries not_injected\n");
  for (const auto& t : outcomes) {
    const FaultSummary& s = t.second.summary;
    std::printf(
        "%-13s %9u %8u %6u %11s %13u %3s %17u %10u %10u %12u\n", t.first.c_str(), s.faults_injected,
        s.faults_detected, s.faults_masked,
        s.max_latency_iterations >= 0 ? std::to_string(s.max_latency_iterations).c_str() : "-",
        s.rock_contacts, s.nan_seen ? "yes" : "no", s.unreported_3sigma_iterations,
        s.safe_mode_entries, s.recoveries, t.second.not_injected);
  }
  std::string line = "faults by kind (detected/injected, masked):";
  for (std::size_t k = 0; k < kFaultKindCount; ++k) {
    const auto kind = static_cast<FaultKind>(k);
    unsigned injected = 0;
    unsigned detected = 0;
    unsigned masked = 0;
    for (const auto& t : outcomes) {
      for (const FaultRow& r : t.second.rows) {
        injected += r.kind == kind ? 1U : 0U;
        detected += (r.kind == kind && r.detected) ? 1U : 0U;
        masked += (r.kind == kind && r.masked) ? 1U : 0U;
      }
    }
    if (injected > 0U) {
      line += " " + std::string(fault_kind_name(kind)) + " " + std::to_string(detected) + "/" +
              std::to_string(injected);
      line += masked > 0U ? " (" + std::to_string(masked) + " masked)" : "";
    }
  }
  std::printf("%s\n", line.c_str());
}

// Runs every scenario for one seed into dir; appends the table rows.
bool run_seed(const Options& o, std::uint64_t seed, const std::string& dir,
              std::vector<TableRow>* rows, LinkCapture* capture, std::string* error) {
  if (!rovernav::tools::make_output_dir(dir, error)) {
    return false;
  }
  TrialOptions trial = o.trial;
  trial.seed = seed;
  std::vector<TableRow> seed_rows;
  std::vector<std::pair<std::string, MotionErrorStats>> motion_rows;
  std::string fault_csv = fault_csv_header();
  std::string fault_summary_csv = fault_summary_csv_header();
  std::vector<std::pair<std::string, FaultOutcome>> fault_outcomes;
  for (Scenario scenario : o.scenarios) {
    TrialSetup setup = make_trial(scenario, trial);
    setup.filter_start_error = o.pose_error;
    if (!o.faults.empty()) {
      setup.faults = make_fault_plan(o.faults, seed, static_cast<std::uint32_t>(scenario),
                                     setup.max_iterations);
    }
    TrialResult result;
    const auto progress = [&](const TrialRecord& r, std::uint32_t max_iterations) {
      progress_line(setup.name, seed, r, max_iterations);
    };
    TrialLink link;
    if (capture->pcap.is_open()) {
      capture->listing = "board_time_s,direction,apid,sequence_count,packet_bytes\n";
      link.tap = [capture](rovernav::ground::Direction d, std::uint64_t now_ns,
                           const std::uint8_t* packet, std::size_t size) {
        const std::uint64_t t_ns = capture->offset_ns + now_ns;
        capture->last_ns = std::max(capture->last_ns, t_ns);
        const bool up = d == rovernav::ground::Direction::kUplink;
        if (capture->error.empty() &&
            !capture->pcap.write_packet(up ? rovernav::tools::LinkDirection::kTelecommand
                                           : rovernav::tools::LinkDirection::kTelemetry,
                                        t_ns, packet, size, &capture->error)) {
          return;
        }
        if (size >= 6) {
          char line[96];
          std::snprintf(line, sizeof line, "%llu.%09llu,%s,%u,%u,%zu\n",
                        static_cast<unsigned long long>(t_ns / 1000000000ULL),
                        static_cast<unsigned long long>(t_ns % 1000000000ULL), up ? "tc" : "tm",
                        ((packet[0] & 0x07U) << 8U) | packet[1],
                        ((packet[2] & 0x3FU) << 8U) | packet[3], size);
          capture->listing += line;
        }
      };
    }
    if (!run_trial(setup, progress, link, &result, error)) {
      return false;
    }
    if (capture->pcap.is_open()) {
      if (!capture->error.empty()) {
        *error = capture->error;
        return false;
      }
      // The next trial's link starts a second after this one's last packet.
      capture->offset_ns = capture->last_ns + 1000000000ULL;
      if (!rovernav::tools::write_file_atomically(dir + "/" + setup.name + "_link.csv",
                                                  capture->listing, error)) {
        return false;
      }
    }
    std::fprintf(stderr, "\n");
    const std::string base = dir + "/" + setup.name;
    TrajectoryPlot plot;
    plot.title = setup.name + " trial, seed " + std::to_string(seed);
    plot.rocks = result.rocks;
    plot.obstacles = result.obstacles;
    plot.has_goal = setup.mode == rovernav::navigation::Mode::kGoToGoal;
    plot.goal_x_m = setup.goal_x_m;
    plot.goal_y_m = setup.goal_y_m;
    if (!write_trial_csv(base + ".csv", result.records, error) ||
        !plot_trajectories(base + "_trajectory.png", result.records, plot, error) ||
        !plot_errors(base + "_error.png", result.records, plot.title, error)) {
      return false;
    }
    const bool measured = std::any_of(result.records.begin(), result.records.end(),
                                      [](const TrialRecord& r) { return r.motion_measured; });
    if (measured && !plot_capture(base + "_capture.png", result.records, plot.title, error)) {
      return false;
    }
    if (plot.has_goal) {
      if (!write_obstacle_csv(base + "_obstacles.csv", result.obstacles, error)) {
        return false;
      }
      const unsigned long long s = static_cast<unsigned long long>(seed);
      std::fprintf(stderr, "[%s seed %llu] goal %s: true final distance %.2f m\n",
                   setup.name.c_str(), s, result.row.goal_reached.c_str(),
                   result.true_goal_distance_m);
      // The path guard's refusals and whether guidance gave up (fsw/guidance events).
      const auto count = [&result](std::uint16_t id) {
        return std::count_if(result.faults.events.begin(), result.faults.events.end(),
                             [id](const TrialEvent& e) { return e.event.id == id; });
      };
      const long blocks = static_cast<long>(count(rovernav::guidance::kEventPathBlocked));
      const bool no_way = count(rovernav::guidance::kEventNoWayThrough) > 0;
      std::fprintf(
          stderr, "[%s seed %llu] path guard: %ld forward step(s) refused%s\n", setup.name.c_str(),
          s, blocks,
          no_way ? "; stopped: no way through (refused, and the goal came no nearer)" : "");
      for (const TrialEvent& e : result.faults.events) {
        if (e.event.id == rovernav::guidance::kEventPoseTooUncertain) {
          std::fprintf(stderr,
                       "[%s seed %llu] stopped: the obstacles grown by %.1f sigma of the pose's "
                       "uncertainty (up to %.2f m) close the way to the goal, %.2f m off\n",
                       setup.name.c_str(), s, setup.pose_margin_sigmas, 1e-3 * e.event.arg0,
                       1e-3 * e.event.arg1);
        }
      }
      if (setup.sim.world.rock_draw > 0U) {
        std::fprintf(stderr,
                     "[%s seed %llu] rocks drawn %u more time(s): the first draw left no corridor "
                     "to the goal\n",
                     setup.name.c_str(), s, setup.sim.world.rock_draw);
      }
      const rovernav::planning::Workspace& w = setup.workspace;
      std::fprintf(stderr,
                   "[%s seed %llu] the planner alone: rovernav-plan --obstacles %s_obstacles.csv "
                   "--start %.3f,%.3f,%.3f --goal %.3f,%.3f --workspace %.4f,%.4f,%.4f,%.4f "
                   "--max-steps %u\n",
                   setup.name.c_str(), s, base.c_str(), setup.start.x_m, setup.start.y_m,
                   setup.start.theta_rad, setup.goal_x_m, setup.goal_y_m, w.x_min_m, w.y_min_m,
                   w.x_max_m, w.y_max_m, setup.max_iterations);
    }
    const rovernav::localisation::LocaliserStats& st = result.localisation;
    std::fprintf(stderr,
                 "[%s seed %llu] landmark fixes: %u rock, %u line; relocalisations on a wall: %u "
                 "(maps that showed the filter lost on one: %u)\n",
                 setup.name.c_str(), static_cast<unsigned long long>(seed), st.landmark_fixes,
                 st.line_fixes, st.relocalisations, st.lost_wall_maps);
    seed_rows.push_back(result.row);
    motion_rows.emplace_back(setup.name, summarize_motion_errors(result.records));
    if (setup.faults.active) {
      fault_csv += fault_csv_rows(setup.name, seed, result.faults.rows);
      fault_summary_csv += fault_summary_csv_row(setup.name, seed, result.faults.summary);
      if (!result.faults.recovery_error.empty()) {
        std::fprintf(stderr, "[%s seed %llu] the trial ended at a recovery: %s\n",
                     setup.name.c_str(), static_cast<unsigned long long>(seed),
                     result.faults.recovery_error.c_str());
      }
      fault_outcomes.emplace_back(setup.name, result.faults);
    }
  }
  if (!write_table_csv(dir + "/table.csv", seed_rows, error) ||
      !write_motion_error_csv(dir + "/motion_errors.csv", motion_rows, error)) {
    return false;
  }
  if (!o.faults.empty() &&
      (!rovernav::tools::write_file_atomically(dir + "/faults.csv", fault_csv, error) ||
       !rovernav::tools::write_file_atomically(dir + "/faults_summary.csv", fault_summary_csv,
                                               error))) {
    return false;
  }
  std::printf("== seed %llu (%s)\n", static_cast<unsigned long long>(seed), dir.c_str());
  print_table(stdout, seed_rows);
  for (const auto& m : motion_rows) {
    std::printf(
        "%-13s per-step rms error, %3d registrations used: vision %.3f/%.3f m %.4f rad, "
        "wheels %.3f/%.3f m %.4f rad (dx/dy dtheta)\n",
        m.first.c_str(), m.second.steps, m.second.vision_dx_rms_m, m.second.vision_dy_rms_m,
        m.second.vision_dtheta_rms_rad, m.second.wheel_dx_rms_m, m.second.wheel_dy_rms_m,
        m.second.wheel_dtheta_rms_rad);
    // Registration's capture range: its heading rms by how far the prediction missed.
    const MotionErrorStats& s = m.second;
    char rms[MotionErrorStats::kMissBins][16];
    for (int k = 0; k < MotionErrorStats::kMissBins; ++k) {
      if (s.miss_steps[k] > 0) {
        std::snprintf(rms[k], sizeof(rms[k]), "%.4f", s.miss_vision_dtheta_rms_rad[k]);
      } else {
        std::snprintf(rms[k], sizeof(rms[k]), "-");
      }
    }
    const double* edge = MotionErrorStats::kMissEdgesRad;
    std::printf(
        "%-13s registration's heading rms where the prediction's heading change missed by under "
        "%.2f rad: %s (%d steps), %.2f-%.2f rad: %s (%d steps), from %.2f rad: %s (%d steps)\n",
        m.first.c_str(), edge[0], rms[0], s.miss_steps[0], edge[0], edge[1], rms[1],
        s.miss_steps[1], edge[1], rms[2], s.miss_steps[2]);
  }
  if (!fault_outcomes.empty()) {
    print_fault_summary(fault_outcomes);
  }
  rows->insert(rows->end(), seed_rows.begin(), seed_rows.end());
  return true;
}

// Per trial, the minimum, median and maximum of each figure over the seeds.
bool write_spread(const std::string& dir, std::uint64_t first_seed,
                  const std::vector<TableRow>& rows, std::string* error) {
  std::vector<std::string> trials;
  for (const TableRow& r : rows) {
    if (std::find(trials.begin(), trials.end(), r.trial) == trials.end()) {
      trials.push_back(r.trial);
    }
  }
  std::string csv =
      "trial,statistic,seeds,iterations,distance_m,filter_max_m,filter_mean_m,dr_max_m,dr_mean_m,"
      "final_filter_m,final_dr_m,goals_reached,collisions\n";
  std::printf("== spread over seeds %llu.. (min / median / max)\n",
              static_cast<unsigned long long>(first_seed));
  std::printf("%-13s %-20s %-20s %-20s %-20s %s\n", "trial", "filter_mean_m", "filter_max_m",
              "dr_mean_m", "dr_max_m", "goals/collisions");
  for (const std::string& trial : trials) {
    std::vector<const TableRow*> of;
    for (const TableRow& r : rows) {
      if (r.trial == trial) {
        of.push_back(&r);
      }
    }
    const auto stat = [&](auto field, int which) {
      std::vector<double> v;
      for (const TableRow* r : of) {
        v.push_back(static_cast<double>(field(*r)));
      }
      std::sort(v.begin(), v.end());
      if (which == 0) {
        return v.front();
      }
      if (which == 2) {
        return v.back();
      }
      const std::size_t n = v.size();
      return (n % 2U == 1U) ? v[n / 2U] : 0.5 * (v[n / 2U - 1U] + v[n / 2U]);
    };
    int goals = 0;
    int collisions = 0;
    for (const TableRow* r : of) {
      goals += (r->goal_reached == "yes") ? 1 : 0;
      collisions += r->collisions;
    }
    const char* names[3] = {"min", "median", "max"};
    for (int w = 0; w < 3; ++w) {
      char line[512];
      std::snprintf(line, sizeof(line), "%s,%s,%zu,%.0f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%d,%d\n",
                    trial.c_str(), names[w], of.size(),
                    stat([](const TableRow& r) { return r.iterations; }, w),
                    stat([](const TableRow& r) { return r.distance_m; }, w),
                    stat([](const TableRow& r) { return r.filter_max_m; }, w),
                    stat([](const TableRow& r) { return r.filter_mean_m; }, w),
                    stat([](const TableRow& r) { return r.dr_max_m; }, w),
                    stat([](const TableRow& r) { return r.dr_mean_m; }, w),
                    stat([](const TableRow& r) { return r.final_filter_m; }, w),
                    stat([](const TableRow& r) { return r.final_dr_m; }, w), goals, collisions);
      csv += line;
    }
    const auto triple = [&](auto field) {
      char text[64];
      std::snprintf(text, sizeof(text), "%.2f/%.2f/%.2f", stat(field, 0), stat(field, 1),
                    stat(field, 2));
      return std::string(text);
    };
    std::printf("%-13s %-20s %-20s %-20s %-20s %d of %zu / %d\n", trial.c_str(),
                triple([](const TableRow& r) { return r.filter_mean_m; }).c_str(),
                triple([](const TableRow& r) { return r.filter_max_m; }).c_str(),
                triple([](const TableRow& r) { return r.dr_mean_m; }).c_str(),
                triple([](const TableRow& r) { return r.dr_max_m; }).c_str(), goals, of.size(),
                collisions);
  }
  return rovernav::tools::write_file_atomically(dir + "/spread.csv", csv, error);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const int parsed = parse(argc, argv, &o);
  if (parsed >= 0) {
    return parsed;
  }
  if (o.out_dir.empty()) {
    o.out_dir = rovernav::tools::timestamped_dir_name("bench");
  }
  std::string error;
  if (!rovernav::tools::make_output_dir(o.out_dir, &error)) {
    std::fprintf(stderr, "rovernav-bench: %s\n", error.c_str());
    return 1;
  }
  LinkCapture capture;
  if (!o.pcap_path.empty() && !capture.pcap.open(o.pcap_path, &error)) {
    std::fprintf(stderr, "rovernav-bench: %s\n", error.c_str());
    return 1;
  }
  std::vector<TableRow> rows;
  for (unsigned long long k = 0; k < o.seeds; ++k) {
    const std::uint64_t seed = o.trial.seed + k;
    const std::string dir =
        (o.seeds == 1) ? o.out_dir : o.out_dir + "/seed-" + std::to_string(seed);
    if (!run_seed(o, seed, dir, &rows, &capture, &error)) {
      std::fprintf(stderr, "\nrovernav-bench: %s\n", error.c_str());
      return 1;
    }
  }
  if ((o.seeds > 1 && !write_spread(o.out_dir, o.trial.seed, rows, &error)) ||
      (capture.pcap.is_open() && !capture.pcap.close(&error))) {
    std::fprintf(stderr, "rovernav-bench: %s\n", error.c_str());
    return 1;
  }
  std::printf("outputs in %s\n", o.out_dir.c_str());
  return 0;
}
