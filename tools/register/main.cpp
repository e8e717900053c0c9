// rovernav-register: registers two point clouds with the flight software's adaptive ICP (paper
// section 2.2; fsw/registration) and prints the rigid transform T with T * source ~ target.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <Eigen/Geometry>

#include "fsw/config/registration_config.hpp"
#include "fsw/registration/icp.hpp"
#include "tools/common/file_io.hpp"
#include "tools/common/point_cloud_io.hpp"
#include "transform_io.hpp"

namespace {

using namespace rovernav;

constexpr int kExitRegistered = 0;
constexpr int kExitRegistrationFailed = 1;
constexpr int kExitBadInput = 2;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;

registration::StaticIcp<config::kRegistrationCapacityPoints> icp;  // static: too big for the stack

void print_usage(std::FILE* out) {
  std::fprintf(
      out,
      "usage: rovernav-register --source A.(ply|pcd) --target B.(ply|pcd) [--init T.txt]\n"
      "                         [--max-iterations N] [--max-points N] [--out T.txt]\n"
      "\n"
      "Registers the source cloud onto the target cloud with Zhang's adaptive ICP (paper\n"
      "section 2.2, the flight code in fsw/registration) and prints the rigid transform T with\n"
      "T * source ~ target, its rotation angle in degrees, translation in metres, iterations,\n"
      "matched fraction and mean matched distance mu.\n"
      "\n"
      "  --source FILE         cloud to move: PLY (ASCII or binary little endian) or ASCII PCD\n"
      "                        (v0.5 to v0.7); x, y, z in metres\n"
      "  --target FILE         cloud to register onto (same formats)\n"
      "  --init FILE           initial guess, a 4 x 4 row-major rigid transform (default: the\n"
      "                        identity); '#' lines are comments\n"
      "  --max-iterations N    ICP iteration bound, 1 to %u (default %u)\n"
      "  --max-points N        use at most N points of each cloud, 3 to %zu (default %zu, the\n"
      "                        range-map capacity); larger clouds are subsampled evenly\n"
      "  --out FILE            write T there (same format as --init), atomically, on success\n"
      "  --help                this text\n"
      "\n"
      "The data resolution D is estimated from the target (median nearest-neighbour spacing).\n"
      "The registration fails (instead of returning a wrong T) when the motion moves more than\n"
      "90 degrees or one target diagonal away from the guess, when fewer than 30 %% of the\n"
      "source points match, or when the matches are collinear.\n"
      "\n"
      "Exit status: 0 registered (the output says whether it converged); 1 registration failed;\n"
      "2 bad usage or bad input (the message names the file and the problem).\n",
      config::kIcpIterationLimit, config::kIcpDefaultMaxIterations,
      config::kRegistrationCapacityPoints, config::kRegistrationCapacityPoints);
}

int usage_error(const std::string& message) {
  std::fprintf(stderr, "rovernav-register: %s (see --help)\n", message.c_str());
  return kExitBadInput;
}

bool parse_count(const std::string& text, unsigned long low, unsigned long high,
                 unsigned long* value) {
  if (text.empty() || text[0] == '-' || text[0] == '+') {
    return false;
  }
  char* end = nullptr;
  const unsigned long v = std::strtoul(text.c_str(), &end, 10);
  if (*end != '\0' || v < low || v > high) {
    return false;
  }
  *value = v;
  return true;
}

// Reads a cloud and subsamples it to `max_points`, saying so.
bool load(const char* role, const std::string& path, std::size_t max_points,
          tools::PointCloud* cloud) {
  std::string error;
  tools::PointCloud full;
  if (!tools::read_point_cloud(path, &full, &error)) {
    std::fprintf(stderr, "rovernav-register: %s\n", error.c_str());
    return false;
  }
  if (full.size() < 3U) {
    std::fprintf(stderr, "rovernav-register: %s: %zu points, at least 3 needed\n", path.c_str(),
                 full.size());
    return false;
  }
  *cloud = tools::subsample_evenly(full, max_points);
  if (cloud->size() < full.size()) {
    std::printf("%s: %s: %zu points, subsampled evenly to %zu (limit %zu)\n", role, path.c_str(),
                full.size(), cloud->size(), max_points);
  } else {
    std::printf("%s: %s: %zu points\n", role, path.c_str(), full.size());
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string source_path;
  std::string target_path;
  std::string init_path;
  std::string out_path;
  unsigned long max_iterations = config::kIcpDefaultMaxIterations;
  unsigned long max_points = config::kRegistrationCapacityPoints;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      print_usage(stdout);
      return kExitRegistered;
    }
    if (arg != "--source" && arg != "--target" && arg != "--init" && arg != "--out" &&
        arg != "--max-iterations" && arg != "--max-points") {
      return usage_error("unknown argument '" + arg + "'");
    }
    if (i + 1 >= argc) {
      return usage_error(arg + " needs a value");
    }
    const std::string value = argv[++i];
    if (arg == "--source") {
      source_path = value;
    } else if (arg == "--target") {
      target_path = value;
    } else if (arg == "--init") {
      init_path = value;
    } else if (arg == "--out") {
      out_path = value;
    } else if (arg == "--max-iterations") {
      if (!parse_count(value, 1, config::kIcpIterationLimit, &max_iterations)) {
        return usage_error("--max-iterations must be 1 to " +
                           std::to_string(config::kIcpIterationLimit) + ", got '" + value + "'");
      }
    } else if (!parse_count(value, 3, config::kRegistrationCapacityPoints, &max_points)) {
      return usage_error("--max-points must be 3 to " +
                         std::to_string(config::kRegistrationCapacityPoints) +
                         " (the capacity), got '" + value + "'");
    }
  }
  if (source_path.empty() || target_path.empty()) {
    return usage_error("--source and --target are required");
  }

  Eigen::Isometry3d initial = Eigen::Isometry3d::Identity();
  if (!init_path.empty()) {
    std::string error;
    if (!tools::read_rigid_transform(init_path, &initial, &error)) {
      std::fprintf(stderr, "rovernav-register: %s\n", error.c_str());
      return kExitBadInput;
    }
  }
  tools::PointCloud source;
  tools::PointCloud target;
  if (!load("source", source_path, max_points, &source) ||
      !load("target", target_path, max_points, &target)) {
    return kExitBadInput;
  }

  Eigen::Vector3f low = target.points[0];
  Eigen::Vector3f high = low;
  for (const Eigen::Vector3f& p : target.points) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  registration::Config config = registration::default_config();
  config.max_iterations = static_cast<std::uint32_t>(max_iterations);
  config.max_correction_translation_m = std::fmax(1e-3, static_cast<double>((high - low).norm()));
  config.max_correction_rotation_rad = 0.5 * kPi;
  if (!icp.configure(config)) {
    std::fprintf(stderr, "rovernav-register: internal error: configuration rejected\n");
    return kExitBadInput;
  }
  const registration::Result r = icp.register_maps(source, target, initial);
  if (r.status == registration::Status::kBadInput) {
    std::fprintf(stderr,
                 "rovernav-register: %s / %s: the clouds cannot be registered (no spacing between "
                 "target points to estimate a resolution from)\n",
                 source_path.c_str(), target_path.c_str());
    return kExitBadInput;
  }
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r.rotation;
  t.translation() = r.translation;
  const Eigen::AngleAxisd rotation(r.rotation);
  std::printf("status: %s\n", registration::status_name(r.status));
  std::printf("converged: %s\n", r.converged ? "yes" : "no (iteration bound reached)");
  std::printf("transform T (T * source ~ target, row major; translation in m):\n%s",
              tools::format_transform(t).c_str());
  std::printf("rotation_deg: %.4f about axis (%.4f, %.4f, %.4f)\n", kDegPerRad * rotation.angle(),
              rotation.axis().x(), rotation.axis().y(), rotation.axis().z());
  std::printf("translation_m: %.6f %.6f %.6f (norm %.6f)\n", r.translation.x(), r.translation.y(),
              r.translation.z(), r.translation.norm());
  std::printf("iterations: %u (%u extrapolated)\n", r.iterations, r.extrapolations);
  std::printf("matched_fraction: %.4f (%u pairs)\n", r.matched_fraction, r.matches);
  std::printf("mu_m: %.6f\nsigma_m: %.6f\nresolution_D_m: %.6f\nmax_distance_m: %.6f\n", r.mu_m,
              r.sigma_m, r.resolution_m, r.max_distance_m);
  std::printf("in_plane: dx_m %.6f dy_m %.6f dtheta_deg %.4f\n", r.dx_m, r.dy_m,
              kDegPerRad * r.dtheta_rad);
  if (r.status != registration::Status::kOk) {
    std::fprintf(stderr, "rovernav-register: registration of %s onto %s failed: %s\n",
                 source_path.c_str(), target_path.c_str(), registration::status_name(r.status));
    return kExitRegistrationFailed;
  }
  if (!out_path.empty()) {
    std::string error;
    if (!tools::write_file_atomically(out_path, tools::format_transform(t), &error)) {
      std::fprintf(stderr, "rovernav-register: %s\n", error.c_str());
      return kExitBadInput;
    }
    std::printf("wrote %s\n", out_path.c_str());
  }
  return kExitRegistered;
}
