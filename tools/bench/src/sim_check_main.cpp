// bench-sim-check: the simulator's own measurements. `--slip` drives scripted reactive roams and
// reports dead-reckoning error against the truth with the default slip model; `--render DIR`
// renders a stereo pair, writes it with the camera models, and times the renderer.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <chrono>

#include "host_sim/sim/rover.hpp"
#include "host_sim/sim/simulator.hpp"
#include "host_sim/sim/world.hpp"
#include "tools/bench/rig_files.hpp"
#include "tools/bench/scripted_roam.hpp"
#include "tools/common/args.hpp"
#include "tools/common/image_io.hpp"

namespace {

using namespace rovernav;

void usage(FILE* out) {
  std::fprintf(out,
               "usage: bench-sim-check --slip [--seeds N] [--iterations N] [--forward P]\n"
               "                       [--set NAME=V]...\n"
               "       bench-sim-check --render DIR [--seed N] [--pose X,Y,THETA]\n"
               "  --slip          scripted reactive roams (10-degree turns, 20 cm drives) on the\n"
               "                  default pit with the default slip; prints dead-reckoning error\n"
               "                  (eqs. 8-12 from encoder counts) against the truth per seed\n"
               "  --seeds N       number of seeds (default 10)\n"
               "  --iterations N  steps per roam (default 80)\n"
               "  --forward P     probability of a forward step when the way is clear (0.7)\n"
               "  --set NAME=V    override a slip parameter (SlipConfig field name), repeatable\n"
               "  --render DIR    render the pair in the default pit (world seed N, default 1)\n"
               "                  with the rover at X,Y,THETA (m, m, rad; default 1,2.25,0);\n"
               "                  write DIR/left.pgm, right.pgm, left.cahvor, right.cahvor and\n"
               "                  print the mean render time per image over 10 pairs\n");
}

struct SlipParam {
  const char* name;
  double sim::SlipConfig::*field;
};
const SlipParam kSlipParams[] = {
    {"forward_slip_mean", &sim::SlipConfig::forward_slip_mean},
    {"forward_slip_sd", &sim::SlipConfig::forward_slip_sd},
    {"turn_slip_mean", &sim::SlipConfig::turn_slip_mean},
    {"turn_slip_sd", &sim::SlipConfig::turn_slip_sd},
    {"heading_drift_sd_rad_per_m", &sim::SlipConfig::heading_drift_sd_rad_per_m},
    {"heading_drift_bias_rad_per_m", &sim::SlipConfig::heading_drift_bias_rad_per_m},
    {"lateral_drift_sd", &sim::SlipConfig::lateral_drift_sd},
    {"turn_drift_sd_m_per_rad", &sim::SlipConfig::turn_drift_sd_m_per_rad},
    {"uphill_slip_per_grade", &sim::SlipConfig::uphill_slip_per_grade},
    {"side_slope_drift_per_grade", &sim::SlipConfig::side_slope_drift_per_grade},
    {"rock_slip", &sim::SlipConfig::rock_slip},
    {"rock_heading_drift_sd_rad_per_m", &sim::SlipConfig::rock_heading_drift_sd_rad_per_m},
    {"wheel_speed_sd", &sim::SlipConfig::wheel_speed_sd},
};

// Applies "name=value" to the slip model; false when the name or value is bad.
bool set_slip_param(const std::string& assignment, sim::SlipConfig* slip) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos) {
    return false;
  }
  const std::string name = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0') {
    return false;
  }
  for (const SlipParam& p : kSlipParams) {
    if (name == p.name) {
      slip->*(p.field) = v;
      return true;
    }
  }
  return false;
}

int run_slip(int seeds, int iterations, double forward_probability, const sim::SlipConfig& slip) {
  std::printf(
      "seed,iterations,forward,turns,distance_m,dr_mean_m,dr_max_m,dr_final_m,collisions\n");
  double sum_mean = 0.0;
  double sum_max = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    sim::WorldConfig wc;
    wc.seed = static_cast<std::uint64_t>(seed);
    wc.keep_clear.push_back(sim::KeepClear{1.0, 2.25, 0.6});
    const sim::World world(wc);
    sim::RoverConfig rc;
    rc.start = geometry::Pose2{1.0, 2.25, 0.0};
    sim::SlipConfig sc = slip;
    sc.seed = 1000 + static_cast<std::uint64_t>(seed);
    sim::Rover rover(world, rc, sc);
    const bench::RoamResult r = bench::scripted_roam(rover, iterations, forward_probability,
                                                     2000 + static_cast<std::uint64_t>(seed));
    std::printf("%d,%d,%d,%d,%.3f,%.3f,%.3f,%.3f,%u\n", seed, iterations, r.forward_steps,
                r.turn_steps, r.distance_m, r.dr_mean_error_m, r.dr_max_error_m, r.dr_final_error_m,
                r.rock_collisions);
    sum_mean += r.dr_mean_error_m;
    sum_max += r.dr_max_error_m;
  }
  std::printf("# over %d seeds: DR mean error %.3f m, DR max error %.3f m (averages)\n", seeds,
              sum_mean / seeds, sum_max / seeds);
  return 0;
}

int run_render(const std::string& dir, std::uint64_t seed, const geometry::Pose2& pose) {
  sim::SimConfig config;
  config.world.seed = seed;
  config.rover.start = pose;
  const auto t0 = std::chrono::steady_clock::now();
  sim::Simulator sim(config);
  const auto t1 = std::chrono::steady_clock::now();
  std::vector<std::uint8_t> left(hal::kFrameBytes);
  std::vector<std::uint8_t> right(hal::kFrameBytes);
  constexpr int kPairs = 10;
  for (int i = 0; i < kPairs; ++i) {
    sim.render_pair(left.data(), right.data());
  }
  const auto t2 = std::chrono::steady_clock::now();
  std::string error;
  tools::GreyImage image{hal::kFrameWidthPx, hal::kFrameHeightPx, left};
  bool ok = tools::write_pgm(dir + "/left.pgm", image, &error);
  image.pixels = right;
  ok = ok && tools::write_pgm(dir + "/right.pgm", image, &error);
  if (!ok) {
    std::fprintf(stderr, "bench-sim-check: %s\n", error.c_str());
    return 1;
  }
  if (!bench::write_cahvor_files(sim.rig(), dir + "/left.cahvor", dir + "/right.cahvor", &error)) {
    std::fprintf(stderr, "bench-sim-check: %s\n", error.c_str());
    return 1;
  }
  const double setup_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double image_ms =
      std::chrono::duration<double, std::milli>(t2 - t1).count() / (2.0 * kPairs);
  std::printf("world + rig setup %.1f ms; render %.1f ms per 256x243 image (mean of %d)\n",
              setup_ms, image_ms, 2 * kPairs);
  std::printf("wrote %s/left.pgm right.pgm left.cahvor right.cahvor\n", dir.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bool slip = false;
  std::string render_dir;
  int world_seed = 1;
  geometry::Pose2 pose{1.0, 2.25, 0.0};
  int seeds = 10;
  int iterations = 80;
  double forward_probability = 0.7;
  sim::SlipConfig slip_config;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    } else if (a == "--slip") {
      slip = true;
    } else if (a == "--render" && i + 1 < argc) {
      render_dir = argv[++i];
    } else if (a == "--seed" && i + 1 < argc) {
      if (!tools::parse_int(argv[++i], 0, 1000000, &world_seed)) {
        std::fprintf(stderr, "bench-sim-check: --seed wants a whole number 0..1000000\n");
        return 2;
      }
    } else if (a == "--pose" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%lf,%lf,%lf", &pose.x_m, &pose.y_m, &pose.theta_rad) != 3) {
        std::fprintf(stderr, "bench-sim-check: --pose wants X,Y,THETA (m, m, rad)\n");
        return 2;
      }
    } else if (a == "--seeds" && i + 1 < argc) {
      if (!tools::parse_int(argv[++i], 1, 1000, &seeds)) {
        std::fprintf(stderr, "bench-sim-check: --seeds wants a whole number 1..1000\n");
        return 2;
      }
    } else if (a == "--iterations" && i + 1 < argc) {
      if (!tools::parse_int(argv[++i], 1, 100000, &iterations)) {
        std::fprintf(stderr, "bench-sim-check: --iterations wants a whole number 1..100000\n");
        return 2;
      }
    } else if (a == "--forward" && i + 1 < argc) {
      char* end = nullptr;
      forward_probability = std::strtod(argv[++i], &end);
      if (*end != '\0' || forward_probability < 0.0 || forward_probability > 1.0) {
        std::fprintf(stderr, "bench-sim-check: --forward wants a probability 0..1\n");
        return 2;
      }
    } else if (a == "--set" && i + 1 < argc) {
      if (!set_slip_param(argv[++i], &slip_config)) {
        std::fprintf(stderr, "bench-sim-check: --set wants NAME=VALUE with a slip parameter\n");
        return 2;
      }
    } else {
      std::fprintf(stderr, "bench-sim-check: unknown argument '%s'\n", argv[i]);
      usage(stderr);
      return 2;
    }
  }
  if (!render_dir.empty()) {
    return run_render(render_dir, static_cast<std::uint64_t>(world_seed), pose);
  }
  if (!slip) {
    usage(stderr);
    return 2;
  }
  return run_slip(seeds, iterations, forward_probability, slip_config);
}
