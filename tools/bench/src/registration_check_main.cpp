// bench-registration: how well range-map registration measures one navigation step, against
// the simulator's truth. At random free stops in a trial's pit the rover takes a stereo pair,
// turns 10 degrees or drives 20 cm with slip of the bench's size (turns lose 30-70 %, drives
// 10-50 % with a little yaw; the terrain terms of the bench's model are left out), and takes
// another; both pairs go through the flight range-map generator and the flight registration
// (the navigation mission's configuration), started from the filter's prediction (the commanded
// motion less the trial's mean slip, as in the closed loop) and from the true motion. Prints the
// rms error of dx, dy, dtheta per motion kind.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fsw/navigation/mission.hpp"
#include "fsw/rangemap/range_map_stage.hpp"
#include "fsw/registration/registration_stage.hpp"
#include "host_sim/sim/simulator.hpp"
#include "tools/bench/trials.hpp"
#include "tools/common/args.hpp"
#include "tools/common/file_io.hpp"

namespace {

using namespace rovernav;

void usage(FILE* out) {
  std::fprintf(
      out,
      "usage: bench-registration [--seed N] [--seeds N] [--stops N] [--scenario S]\n"
      "                          [--surface points|planes] [--range-m M] [--level L]\n"
      "                          [--turn-steps K] [--true-ranges WHAT] [--csv FILE]\n"
      "                          [--guess-yaw-error-rad E] [--guess-slide-m S]\n"
      "                          [--max-iterations N]\n"
      "                          [--source-points N]\n"
      "                          [--stops-on-low-rocks]\n"
      "  --seed N       first world seed (default 1)\n"
      "  --seeds N      number of worlds (default 3)\n"
      "  --stops N      stops per world, half turns, half drives (default 20)\n"
      "  --turn-steps K a turn is K back-to-back 10-degree turn steps, registered once\n"
      "                 (default 1, 1..9)\n"
      "  --scenario S   whose pit: reactive, unobstructed or obstructed (reactive)\n"
      "  --surface P    registration pairing: points or planes (the sequencer's)\n"
      "  --range-m M    register points within M of the rover (default: the sequencer's)\n"
      "  --level L      range-map level: 16, 8, 4 (default), 2 or 1 (rovernav-bench uses 1)\n"
      "  --true-ranges WHAT  replace the range-map points on WHAT (what the left pixel's ray\n"
      "                 hits: sand, other (rocks and walls) or all) by the simulator's true\n"
      "                 point on that ray before registering, to see whose stereo error the\n"
      "                 registration error comes from (default none)\n"
      "  --guess-yaw-error-rad E  add E (-0.5..0.5) to the prediction's heading change,\n"
      "                 + and - on alternate pairs of stops (a turn and a drive), as an\n"
      "                 unmodelled slip (a wheel on a rock) would, to measure\n"
      "                 registration's capture range (default 0)\n"
      "  --guess-slide-m S  move the prediction S m (0..0.5) sideways, left and right on\n"
      "                 alternate pairs of stops, as a slide the wheels did not see would\n"
      "                 (default 0); with --guess-yaw-error-rad, a slip that also turned\n"
      "  --max-iterations N  ICP's iteration bound, 1..200 (default: the sequencer's)\n"
      "  --source-points N  ICP moves at most N points of the second map, every k-th,\n"
      "                 30..16384 (default: the sequencer's)\n"
      "  --stops-on-low-rocks  put a wheel of each stop's second pose on a rock 3-8 cm high\n"
      "                 (lower than those the rover must avoid), so that the two poses differ\n"
      "                 in pitch and roll as on a rock in the loop (default: stops anywhere)\n"
      "  --csv FILE     also write every successful registration's true motion (with\n"
      "                 the change of pitch and roll), the prediction's heading change,\n"
      "                 the errors, iterations, convergence, D and last D_max to FILE\n"
      "prints per motion kind the rms registration error (dx, dy in m, dtheta in rad)\n"
      "from the filter's prediction (the command less the trial's mean slip) and from\n"
      "the true motion, and the prediction's own error (wheels);\n"
      "means mirror dy and dtheta of right turns (negative: short of the turn)\n");
}

//! Which range-map points --true-ranges replaces by the truth.
enum class TrueRanges { kNone, kSand, kOther, kAll };

// The flight pipeline on one pair: range map and the points the sequencer registers.
struct Look {
  rangemap::FlightRangeMap map;
  registration::NearPoints near;
  std::uint16_t near_index[config::kRangeMapCapacityPoints];
};

class Pipeline {
 public:
  bool configure(const navigation::MissionConfig& mission) {
    range_m_ = mission.registration.range_m;
    min_points_ = mission.registration.min_points;
    max_mu_m_ = mission.registration.max_mu_m;
    return stage_.connect(&buffers_, &scratch_owner_) && stage_.configure(mission.range_map) &&
           icp_.configure(mission.registration.icp);
  }
  bool look(const std::vector<std::uint8_t>& left, const std::vector<std::uint8_t>& right,
            Look* out) {
    const imaging::GreyView l{left.data(), hal::kFrameWidthPx, hal::kFrameHeightPx};
    const imaging::GreyView r{right.data(), hal::kFrameWidthPx, hal::kFrameHeightPx};
    if (stage_.generate(l, r, &out->map) != rangemap::GenerateStatus::kOk) {
      return false;
    }
    out->near.select(out->map, range_m_, out->near_index);
    return out->near.size() >= min_points_;
  }
  //! Moves the points of `look` on the chosen surfaces onto the true surface along their left
  //! pixel's ray (the simulator's range image from the same pose), and selects again.
  void use_true_points(const sim::Simulator& sim, TrueRanges which, Look* look) const {
    sim::RangeImage left;
    sim::RangeImage right;
    sim.render_truth(&left, &right);
    for (std::size_t i = 0; i < look->map.size(); ++i) {
      rangemap::RangePoint& p = look->map.mutable_at(i);
      const std::size_t pixel = std::size_t{p.yl_px} * left.width_px + p.xl_px;
      const Eigen::Vector3d truth = left.point_rover[pixel];
      const bool sand = left.surface[pixel] == sim::Surface::kSand;
      const bool chosen = which == TrueRanges::kAll || (which == TrueRanges::kSand && sand) ||
                          (which == TrueRanges::kOther && !sand);
      if (chosen && truth.allFinite() && !p.x.is_nan()) {
        p.x = fixed::MetresQ3_12::from(truth.x());
        p.y = fixed::MetresQ3_12::from(truth.y());
        p.z = fixed::MetresQ3_12::from(truth.z());
      }
    }
    look->near.select(look->map, range_m_, look->near_index);
  }
  registration::Result reg(const Look& current, const Look& reference,
                           const geometry::Pose2& guess) {
    return icp_.register_maps(current.near, reference.near, registration::planar_isometry(guess));
  }
  //! True when the sequencer would use the result: status kOk and pairs within its mean bound.
  bool accepted(const registration::Result& r) const {
    return r.status == registration::Status::kOk && r.mu_m <= max_mu_m_;
  }

 private:
  double range_m_ = 3.0;
  std::uint32_t min_points_ = 3;
  double max_mu_m_ = 1.0;
  rangemap::FlightGeneratorBuffers buffers_;
  platform::ScratchOwner scratch_owner_;
  rangemap::RangeMapStage stage_;
  registration::StaticIcp<config::kRangeMapCapacityPoints> icp_;
};

struct Errors {
  int n = 0;
  int failed = 0;
  double sum_sq[3] = {0.0, 0.0, 0.0};
  double sum[3] = {0.0, 0.0, 0.0};
  // `side` is +1 or -1: mirrors dy and dtheta so that a bias toward or away from the turn shows.
  void add(const geometry::Pose2& measured, const geometry::Pose2& truth, double side) {
    const double e[3] = {measured.x_m - truth.x_m, side * (measured.y_m - truth.y_m),
                         side * geometry::wrap_angle_rad(measured.theta_rad - truth.theta_rad)};
    for (int k = 0; k < 3; ++k) {
      sum_sq[k] += e[k] * e[k];
      sum[k] += e[k];
    }
    ++n;
  }
  void print(const char* kind, const char* from) const {
    if (n == 0) {
      std::printf("%-6s %-9s    0 registrations, %d failed\n", kind, from, failed);
      return;
    }
    std::printf("%-6s %-9s %4d  %8.4f %8.4f %9.4f   %8.4f %8.4f %9.4f  %3d\n", kind, from, n,
                std::sqrt(sum_sq[0] / n), std::sqrt(sum_sq[1] / n), std::sqrt(sum_sq[2] / n),
                sum[0] / n, sum[1] / n, sum[2] / n, failed);
  }
};

}  // namespace

int main(int argc, char** argv) {
  int seed = 1;
  int seeds = 3;
  int stops = 20;
  int turn_steps = 1;
  bench::Scenario scenario = bench::Scenario::kReactive;
  bool surface_set = false;  // otherwise the sequencer's
  registration::Surface surface = registration::Surface::kTangentPlanes;
  double range_m = 0.0;
  int level = 4;
  std::string csv_path;
  double guess_yaw_error_rad = 0.0;
  double guess_slide_m = 0.0;
  int max_iterations = 0;  // otherwise the sequencer's
  int source_points = 0;   // otherwise the sequencer's
  bool stops_on_low_rocks = false;
  TrueRanges true_ranges = TrueRanges::kNone;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    } else if (a == "--stops-on-low-rocks") {
      stops_on_low_rocks = true;
    } else if (a == "--seed" && has_value) {
      if (!tools::parse_int(argv[++i], 0, 1000000, &seed)) {
        std::fprintf(stderr, "bench-registration: --seed wants a whole number 0..1000000\n");
        return 2;
      }
    } else if (a == "--seeds" && has_value) {
      if (!tools::parse_int(argv[++i], 1, 1000, &seeds)) {
        std::fprintf(stderr, "bench-registration: --seeds wants a whole number 1..1000\n");
        return 2;
      }
    } else if (a == "--turn-steps" && has_value) {
      if (!tools::parse_int(argv[++i], 1, 9, &turn_steps)) {
        std::fprintf(stderr, "bench-registration: --turn-steps wants a whole number 1..9\n");
        return 2;
      }
    } else if (a == "--stops" && has_value) {
      if (!tools::parse_int(argv[++i], 2, 10000, &stops)) {
        std::fprintf(stderr, "bench-registration: --stops wants a whole number 2..10000\n");
        return 2;
      }
    } else if (a == "--scenario" && has_value) {
      if (!bench::parse_scenario(argv[++i], &scenario)) {
        std::fprintf(stderr, "bench-registration: unknown scenario '%s'\n", argv[i]);
        return 2;
      }
    } else if (a == "--surface" && has_value) {
      const std::string s = argv[++i];
      surface_set = true;
      if (s == "points") {
        surface = registration::Surface::kPoints;
      } else if (s == "planes") {
        surface = registration::Surface::kTangentPlanes;
      } else {
        std::fprintf(stderr, "bench-registration: --surface wants points or planes\n");
        return 2;
      }
    } else if (a == "--range-m" && has_value) {
      if (!tools::parse_double(argv[++i], 0.5, 10.0, &range_m)) {
        std::fprintf(stderr, "bench-registration: --range-m wants metres 0.5..10\n");
        return 2;
      }
    } else if (a == "--level" && has_value) {
      if (!tools::parse_int(argv[++i], 1, 16, &level) || (level & (level - 1)) != 0) {
        std::fprintf(stderr, "bench-registration: --level wants 16, 8, 4, 2 or 1\n");
        return 2;
      }
    } else if (a == "--true-ranges" && has_value) {
      const std::string w = argv[++i];
      if (w == "none") {
        true_ranges = TrueRanges::kNone;
      } else if (w == "sand") {
        true_ranges = TrueRanges::kSand;
      } else if (w == "other") {
        true_ranges = TrueRanges::kOther;
      } else if (w == "all") {
        true_ranges = TrueRanges::kAll;
      } else {
        std::fprintf(stderr, "bench-registration: --true-ranges wants none, sand, other or all\n");
        return 2;
      }
    } else if (a == "--guess-yaw-error-rad" && has_value) {
      if (!tools::parse_double(argv[++i], -0.5, 0.5, &guess_yaw_error_rad)) {
        std::fprintf(stderr, "bench-registration: --guess-yaw-error-rad wants radians -0.5..0.5\n");
        return 2;
      }
    } else if (a == "--guess-slide-m" && has_value) {
      if (!tools::parse_double(argv[++i], 0.0, 0.5, &guess_slide_m)) {
        std::fprintf(stderr, "bench-registration: --guess-slide-m wants metres 0..0.5\n");
        return 2;
      }
    } else if (a == "--max-iterations" && has_value) {
      if (!tools::parse_int(argv[++i], 1, static_cast<int>(config::kIcpIterationLimit),
                            &max_iterations)) {
        std::fprintf(stderr, "bench-registration: --max-iterations wants a whole number 1..%u\n",
                     config::kIcpIterationLimit);
        return 2;
      }
    } else if (a == "--source-points" && has_value) {
      if (!tools::parse_int(argv[++i], static_cast<int>(config::kIcpMinMatches),
                            static_cast<int>(config::kRangeMapCapacityPoints), &source_points)) {
        std::fprintf(stderr, "bench-registration: --source-points wants a whole number %u..%zu\n",
                     config::kIcpMinMatches, config::kRangeMapCapacityPoints);
        return 2;
      }
    } else if (a == "--csv" && has_value) {
      csv_path = argv[++i];
    } else if (!has_value && a.size() > 2 && a[0] == '-' && a != "--help") {
      std::fprintf(stderr, "bench-registration: %s needs a value (or is unknown)\n", a.c_str());
      usage(stderr);
      return 2;
    } else {
      std::fprintf(stderr, "bench-registration: unknown argument '%s'\n", argv[i]);
      usage(stderr);
      return 2;
    }
  }

  // Turns lose 30-70 % (mean 50 %), drives 10-50 % (mean 30 %), the bench slip model's means.
  constexpr double kTurnRad = 10.0 * geometry::kPi / 180.0;
  constexpr double kDriveM = 0.20;
  constexpr double kLowRockMinM = 0.03;  // --stops-on-low-rocks: lower rocks hardly tilt the rover
  Errors errors[2][3];  // [turn, drive][from the prediction, from the truth, the prediction]
  // Every registration's errors, written in one piece at the end (and tried at the start, so a
  // bad path fails before the run).
  std::string csv = csv_path.empty() ? std::string()
                                     : std::string(
                                           "seed,motion,start,reference_points,"
                                           "current_points,matches,mu_m,true_dx_m,"
                                           "true_dy_m,true_dtheta_rad,predicted_dtheta_rad,"
                                           "true_dpitch_rad,true_droll_rad,error_dx_m,"
                                           "error_dy_m,error_dtheta_rad,iterations,"
                                           "converged,resolution_m,max_distance_m\n");
  std::string io_error;
  if (!csv_path.empty() && !tools::write_file_atomically(csv_path, csv, &io_error)) {
    std::fprintf(stderr, "bench-registration: %s\n", io_error.c_str());
    return 1;
  }
  auto pipeline = std::make_unique<Pipeline>();
  auto before = std::make_unique<Look>();
  auto after = std::make_unique<Look>();
  std::vector<std::uint8_t> left(hal::kFrameBytes);
  std::vector<std::uint8_t> right(hal::kFrameBytes);
  // One configuration for every stop: the rig is the trials' nominal pair whatever the seed.
  const auto rig = std::make_shared<const sim::StereoRig>(bench::make_trial(scenario, {}).sim.rig);
  navigation::MissionConfig mission = navigation::default_mission_config(
      rig->left_model(), rig->right_model(), navigation::Mode::kReactive, geometry::Pose2{0, 0, 0});
  if (surface_set) {
    mission.registration.icp.surface = surface;
  }
  if (max_iterations > 0) {
    mission.registration.icp.max_iterations = static_cast<std::uint32_t>(max_iterations);
  }
  mission.range_map.level_px = static_cast<std::uint8_t>(level);
  if (source_points > 0) {
    mission.registration.icp.max_source_points = static_cast<std::uint32_t>(source_points);
  }
  if (range_m > 0.0) {
    mission.registration.range_m = range_m;
  }
  if (!pipeline->configure(mission)) {
    std::fprintf(stderr, "bench-registration: the flight pipeline refused its config\n");
    return 1;
  }
  for (int s = 0; s < seeds; ++s) {
    bench::TrialOptions options;
    options.seed = static_cast<std::uint64_t>(seed + s);
    const bench::TrialSetup setup = bench::make_trial(scenario, options);
    std::mt19937_64 rng(options.seed * 7919U + 17U);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    sim::SimConfig sim_config = setup.sim;
    // The rocks a wheel can stand on: lower than the rover's clearance, high enough to tilt it.
    std::vector<sim::Rock> low_rocks;
    if (stops_on_low_rocks) {
      const sim::Simulator probe(sim_config, rig);
      for (const sim::Rock& rock : probe.world().rocks()) {
        if (rock.height_m >= kLowRockMinM && rock.height_m <= sim_config.world.rock_clearance_m) {
          low_rocks.push_back(rock);
        }
      }
      if (low_rocks.empty()) {
        std::fprintf(stderr, "bench-registration: seed %d has no rock 3-8 cm high, skipped\n",
                     seed + s);
        continue;
      }
    }
    int done = 0;
    for (int attempt = 0; done < stops && attempt < 50 * stops; ++attempt) {
      const bool turn = (done % 2) == 0;
      const double w = sim_config.world.size_x_m;
      const double h = sim_config.world.size_y_m;
      const geometry::Pose2 a{0.8 + unit(rng) * (w - 1.6), 0.8 + unit(rng) * (h - 1.6),
                              -geometry::kPi + 2.0 * geometry::kPi * unit(rng)};
      geometry::Pose2 command{0.0, 0.0, 0.0};
      double side = 1.0;
      geometry::Pose2 motion{0.0, 0.0, 0.0};
      if (turn) {
        side = unit(rng) < 0.5 ? -1.0 : 1.0;
        command.theta_rad = side * kTurnRad * turn_steps;
        double realised = 0.0;  // each step slips on its own
        for (int k = 0; k < turn_steps; ++k) {
          realised += (1.0 - (0.3 + 0.4 * unit(rng))) / turn_steps;
        }
        motion.theta_rad = command.theta_rad * realised;
        motion.x_m = 0.01 * (unit(rng) - 0.5);
        motion.y_m = 0.01 * (unit(rng) - 0.5);
      } else {
        command.x_m = kDriveM;
        motion.x_m = kDriveM * (1.0 - (0.1 + 0.4 * unit(rng)));
        motion.theta_rad = 0.02 * (unit(rng) - 0.5);
        motion.y_m = 0.5 * motion.x_m * motion.theta_rad;
      }
      geometry::Pose2 b = geometry::compose_pose(a, motion);
      geometry::Pose2 start = a;
      if (stops_on_low_rocks) {
        // b puts one of its four corner wheels on the rock's top; a is b before the motion.
        const sim::Rock& rock =
            low_rocks[static_cast<std::size_t>(unit(rng) * static_cast<double>(low_rocks.size())) %
                      low_rocks.size()];
        const double wheel_x_m =
            (unit(rng) < 0.5 ? -1.0 : 1.0) * sim_config.rover.half_wheel_span_m;
        const double wheel_y_m =
            (unit(rng) < 0.5 ? -1.0 : 1.0) * sim_config.rover.half_wheel_base_m;
        const double c = std::cos(a.theta_rad);
        const double sn = std::sin(a.theta_rad);
        b = geometry::Pose2{rock.x_m - (c * wheel_x_m - sn * wheel_y_m),
                            rock.y_m - (sn * wheel_x_m + c * wheel_y_m), a.theta_rad};
        start = geometry::compose_pose(b, geometry::relative_pose(motion, geometry::Pose2{}));
        const auto in_pit = [w, h](const geometry::Pose2& p) {
          return p.x_m >= 0.8 && p.x_m <= w - 0.8 && p.y_m >= 0.8 && p.y_m <= h - 0.8;
        };
        if (!in_pit(start) || !in_pit(b)) {
          continue;
        }
      }
      sim_config.rover.start = start;
      sim::Simulator sim_a(sim_config, rig);
      sim_config.rover.start = b;
      sim::Simulator sim_b(sim_config, rig);
      if (sim_a.rover().colliding() || sim_b.rover().colliding()) {
        continue;
      }
      sim_a.render_pair(left.data(), right.data());
      if (!pipeline->look(left, right, before.get())) {
        continue;
      }
      if (true_ranges != TrueRanges::kNone) {
        pipeline->use_true_points(sim_a, true_ranges, before.get());
      }
      // The second exposure of the stop: its own sensor noise, as in the closed loop.
      sim_b.render_pair(left.data(), right.data());
      sim_b.render_pair(left.data(), right.data());
      if (!pipeline->look(left, right, after.get())) {
        continue;
      }
      if (true_ranges != TrueRanges::kNone) {
        pipeline->use_true_points(sim_b, true_ranges, after.get());
      }
      const geometry::Pose2 truth =
          geometry::relative_pose(sim_a.rover().true_pose2(), sim_b.rover().true_pose2());
      const sim::Pose3& tilt_a = sim_a.rover().true_pose();
      const sim::Pose3& tilt_b = sim_b.rover().true_pose();
      Errors* row = errors[turn ? 0 : 1];
      // The filter's prediction, ICP's first guess: the command less the trial's mean slip.
      geometry::Pose2 predicted = command;
      if (turn) {
        predicted.theta_rad *= 1.0 - setup.filter.turn_slip;
      } else {
        predicted.x_m *= 1.0 - setup.filter.drive_slip;
        predicted.theta_rad = setup.filter.veer_rad_per_m * predicted.x_m;
        predicted.y_m = 0.5 * predicted.x_m * predicted.theta_rad;
      }
      // An unmodelled slip of the prediction's heading, its sign alternating every two stops
      // (one turn, one drive) so that both kinds see both signs.
      predicted.theta_rad += ((done / 2) % 2 == 0 ? 1.0 : -1.0) * guess_yaw_error_rad;
      // A slide the wheels did not see: the prediction misses it sideways, alternating likewise.
      predicted.y_m += ((done / 2) % 2 == 0 ? 1.0 : -1.0) * guess_slide_m;
      const geometry::Pose2 starts[2] = {predicted, truth};
      for (int k = 0; k < 2; ++k) {
        const registration::Result r = pipeline->reg(*after, *before, starts[k]);
        if (!pipeline->accepted(r)) {
          ++row[k].failed;
          continue;
        }
        row[k].add({r.dx_m, r.dy_m, r.dtheta_rad}, truth, side);
        if (!csv_path.empty()) {
          char line[320];
          std::snprintf(
              line, sizeof(line),
              "%d,%s,%s,%zu,%zu,%u,%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%u,%s,%.4f,"
              "%.4f\n",
              seed + s, turn ? "turn" : "drive", k == 0 ? "predicted" : "truth",
              before->near.size(), after->near.size(), r.matches, r.mu_m, truth.x_m, truth.y_m,
              truth.theta_rad, predicted.theta_rad, tilt_b.pitch_rad - tilt_a.pitch_rad,
              tilt_b.roll_rad - tilt_a.roll_rad, r.dx_m - truth.x_m, side * (r.dy_m - truth.y_m),
              side * geometry::wrap_angle_rad(r.dtheta_rad - truth.theta_rad), r.iterations,
              r.converged ? "yes" : "no", r.resolution_m, r.max_distance_m);
          csv += line;
        }
      }
      row[2].add(predicted, truth, side);
      ++done;
      std::fprintf(stderr, "\rseed %d stop %d/%d", seed + s, done, stops);
    }
  }
  std::fprintf(stderr, "\n");
  if (!csv_path.empty() && !tools::write_file_atomically(csv_path, csv, &io_error)) {
    std::fprintf(stderr, "bench-registration: %s\n", io_error.c_str());
    return 1;
  }
  std::printf(
      "# %s pit, seeds %d..%d, pairing %s, ", bench::scenario_name(scenario), seed,
      seed + seeds - 1,
      mission.registration.icp.surface == registration::Surface::kPoints ? "points" : "planes");
  const char* const truth_names[] = {"none", "sand", "other", "all"};
  std::printf(
      "range %.2f m, source points %u, level %d, true ranges %s, guess yaw error %.3f rad, "
      "guess slide %.3f m%s\n",
      mission.registration.range_m, mission.registration.icp.max_source_points, level,
      truth_names[static_cast<int>(true_ranges)], guess_yaw_error_rad, guess_slide_m,
      stops_on_low_rocks ? ", stops on low rocks" : "");
  std::printf("%-6s %-9s %4s  %8s %8s %9s   %8s %8s %9s  %3s\n", "motion", "start", "n", "rms_dx_m",
              "rms_dy_m", "rms_dth_rad", "mean_dx_m", "mean_dy_m", "mean_dth_rad", "failed");
  const char* from[3] = {"predicted", "truth", "wheels"};
  for (int k = 0; k < 3; ++k) {
    errors[0][k].print("turn", from[k]);
  }
  for (int k = 0; k < 3; ++k) {
    errors[1][k].print("drive", from[k]);
  }
  return 0;
}
