// The flight ICP (fsw/registration) against PCL's IterativeClosestPoint on the Stanford bunny:
// bun045.ply registered onto bun000.ply from the same initial guess, both errors taken against
// the scanner's registration (bun.conf), and PCL's iteration count and correspondence bound set
// so that its error reaches ours before the two are timed.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "fsw/config/registration_config.hpp"
#include "fsw/registration/icp.hpp"
#include "fsw/registration/rigid_motion.hpp"
#include "pcl_icp.hpp"
#include "peers.hpp"
#include "tools/common/point_cloud_io.hpp"

namespace rovernav::bench_peers {

namespace {

constexpr double kPi = 3.14159265358979323846;  // rad: half a turn
constexpr double kDegPerRad = 180.0 / kPi;      // degrees per radian
// PCL's max correspondence distances tried, in data resolutions D (ours estimates D from the
// target): from near the point spacing to beyond Zhang's first bound (20 D); 0 is PCL's
// default, no bound.
constexpr double kPclDistancesD[] = {1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 7.0, 10.0, 20.0, 50.0, 0.0};
// Iterations without a nearer error after which a bound is given up: at a fixed bound ICP
// settles towards one transform, and past its nearest approach the error does not come back.
constexpr int kPclPatienceIterations = 50;
// Iterations PCL may take per distance while its setting is sought: ours' hard bound.
constexpr int kPclMaxIterations = static_cast<int>(config::kIcpIterationLimit);
// PCL's defaults: setMaximumIterations(10) and no correspondence bound.
constexpr int kPclDefaultIterations = 10;

// A registration's error against the ground truth.
struct Error {
  double rotation_deg;
  double translation_m;
};

Error error_of(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
               const Eigen::Isometry3d& truth) {
  return Error{kDegPerRad * registration::rotation_angle_rad(rotation * truth.linear().transpose()),
               (translation - truth.translation()).norm()};
}

Error error_of(const Eigen::Matrix4d& transform, const Eigen::Isometry3d& truth) {
  // Float transforms come back from PCL; their rotation is orthonormal to float precision.
  const Eigen::Matrix3d rotation =
      Eigen::Quaterniond(transform.topLeftCorner<3, 3>()).normalized().toRotationMatrix();
  return error_of(rotation, transform.topRightCorner<3, 1>(), truth);
}

// How far an error is from ours: the larger of its two ratios (at most 1: reaches ours).
double ratio_to(const Error& e, const Error& ours) {
  constexpr double kTinyDeg = 1e-12;  // deg: a floor against an exact zero of ours
  constexpr double kTinyM = 1e-15;    // m: the same for the translation
  const double r = e.rotation_deg / std::fmax(ours.rotation_deg, kTinyDeg);
  const double t = e.translation_m / std::fmax(ours.translation_m, kTinyM);
  return r > t ? r : t;
}

// What the search for PCL's setting found at one correspondence bound.
struct Sought {
  double max_correspondence_m;  // 0: none
  int iterations;               // the fewest that reach ours, or those of the nearest error
  Error error;
  bool reached;
  int tried;  // iterations run
};

void print_distance(const Sought& s, double resolution_m) {
  char bound[64];
  if (s.max_correspondence_m > 0.0) {
    std::snprintf(bound, sizeof(bound), "%4.1f D = %6.3f mm", s.max_correspondence_m / resolution_m,
                  1e3 * s.max_correspondence_m);
  } else {
    std::snprintf(bound, sizeof(bound), "none (PCL's default)");
  }
  if (s.reached) {
    std::printf("    %-20s reaches ours at %3d iterations: %.4f deg, %.4f mm\n", bound,
                s.iterations, s.error.rotation_deg, 1e3 * s.error.translation_m);
  } else {
    std::printf("    %-20s does not reach ours in %3d; nearest at %3d: %.4f deg, %.4f mm\n", bound,
                s.tried, s.iterations, s.error.rotation_deg, 1e3 * s.error.translation_m);
  }
}

}  // namespace

Outcome run_icp(const Options& options) {
  constexpr std::size_t kPoints = config::kRegistrationCapacityPoints;
  const std::string dir = options.data_dir + "/icp/stanford-bunny/";
  tools::PointCloud target;
  tools::PointCloud source;
  Eigen::Isometry3d target_pose;
  Eigen::Isometry3d source_pose;
  std::string error;
  if (!tools::read_point_cloud(dir + "bun000.ply", &target, &error) ||
      !tools::read_point_cloud(dir + "bun045.ply", &source, &error) ||
      !tools::read_stanford_pose(dir + "bun.conf", "bun000.ply", &target_pose, &error) ||
      !tools::read_stanford_pose(dir + "bun.conf", "bun045.ply", &source_pose, &error)) {
    std::fprintf(stderr, "bench-peers: %s\n", error.c_str());
    return Outcome::kFailed;
  }
  target = tools::subsample_evenly(target, kPoints);
  source = tools::subsample_evenly(source, kPoints);
  const Eigen::Isometry3d truth = target_pose.inverse() * source_pose;  // source -> target
  const Eigen::Isometry3d initial = tools::half_of(truth);
  const Error start = error_of(initial.linear(), initial.translation(), truth);

  // Ours: the flight defaults.
  static registration::StaticIcp<kPoints> ours;  // static: too big for the stack
  if (!ours.configure(registration::default_config())) {
    std::fprintf(stderr, "bench-peers: the ICP's default configuration was refused\n");
    return Outcome::kFailed;
  }
  registration::Result result{};
  const double ours_s =
      best_seconds(options.repeats, [&] { result = ours.register_maps(source, target, initial); });
  const Error ours_error = error_of(result.rotation, result.translation, truth);
  std::printf(
      "ICP, Stanford bunny bun045 onto bun000, %zu and %zu points, from the ground truth less half "
      "its\n  motion (%.2f deg, %.2f mm off), errors against bun.conf, best of %d (seconds, ours / "
      "theirs):\n",
      source.size(), target.size(), start.rotation_deg, 1e3 * start.translation_m, options.repeats);
  std::printf(
      "  ours: Zhang's adaptive ICP, default_config() (tangent planes): %s, %u iterations%s\n",
      registration::status_name(result.status), result.iterations,
      result.converged ? " (converged)" : " (not converged)");
  if (result.status != registration::Status::kOk) {
    std::printf("  ours did not register the pair (error %.4f deg, %.4f mm): no comparison\n",
                ours_error.rotation_deg, 1e3 * ours_error.translation_m);
    return Outcome::kFailed;
  }

  // PCL: the fewest iterations that reach our error at each bound tried.
  PclIcp theirs(source.points, target.points);
  const Eigen::Matrix4d initial_m = initial.matrix();
  std::printf(
      "  theirs: PCL %s pcl::IterativeClosestPoint<PointXYZ, PointXYZ> (point to point, SVD), one "
      "thread,\n    no convergence thresholds (it runs the iterations set); the fewest iterations "
      "that reach our\n    error, per max correspondence distance (D = %.3f mm, ours' data "
      "resolution):\n",
      PclIcp::version(), 1e3 * result.resolution_m);
  Sought best{0.0, 0, Error{0.0, 0.0}, false, 0};
  bool have_best = false;
  for (const double multiple : kPclDistancesD) {
    const double bound_m = multiple * result.resolution_m;
    Sought s{bound_m, 0, Error{0.0, 0.0}, false, 0};
    double nearest = 0.0;
    Eigen::Matrix4d at = initial_m;
    for (int k = 1;
         k <= kPclMaxIterations && !s.reached && k - s.iterations <= kPclPatienceIterations; ++k) {
      at = theirs.step(at, bound_m);
      s.tried = k;
      const Error e = error_of(at, truth);
      const double r = ratio_to(e, ours_error);
      if (k == 1 || r < nearest) {
        nearest = r;
        s.iterations = k;
        s.error = e;
      }
      s.reached = r <= 1.0;
    }
    print_distance(s, result.resolution_m);
    // The setting to time: the fewest iterations among those that reach ours (the cost of an
    // iteration hardly depends on the bound: every source point is searched), else the nearest.
    const bool better = !have_best ||
                        (s.reached && (!best.reached || s.iterations < best.iterations)) ||
                        (!s.reached && !best.reached &&
                         ratio_to(s.error, ours_error) < ratio_to(best.error, ours_error));
    if (better) {
      best = s;
      have_best = true;
    }
  }

  // The chosen setting, timed whole as a user would run it; should float rounding leave the
  // whole run just short of the steps' error, one more iteration.
  PclIcpSettings chosen{best.iterations, best.max_correspondence_m};
  PclIcpRun run{};
  double theirs_s = 0.0;
  Error theirs_error{0.0, 0.0};
  for (;;) {
    theirs_s = best_seconds(options.repeats, [&] { run = theirs.align(initial_m, chosen); });
    theirs_error = error_of(run.transform, truth);
    if (!best.reached || ratio_to(theirs_error, ours_error) <= 1.0 ||
        chosen.max_iterations >= kPclMaxIterations) {
      break;
    }
    ++chosen.max_iterations;
  }
  const bool equal = ratio_to(theirs_error, ours_error) <= 1.0;
  char bound[48];
  if (chosen.max_correspondence_m > 0.0) {
    std::snprintf(bound, sizeof(bound), "%.3f mm", 1e3 * chosen.max_correspondence_m);
  } else {
    std::snprintf(bound, sizeof(bound), "none");
  }
  std::printf(
      "  register  ours %.6f  pcl %.6f  ratio %.2f  (pcl: %d iterations, max correspondence "
      "distance %s)\n",
      ours_s, theirs_s, ours_s / theirs_s, run.iterations, bound);
  std::printf(
      "  errors    ours %.4f deg, %.4f mm  pcl %.4f deg, %.4f mm  (%s)\n", ours_error.rotation_deg,
      1e3 * ours_error.translation_m, theirs_error.rotation_deg, 1e3 * theirs_error.translation_m,
      equal ? "pcl's at most ours: equal error" : "pcl does not reach ours: the nearest it came");

  // For the reader who would use PCL as it comes.
  const PclIcpSettings defaults{kPclDefaultIterations, 0.0};
  const double default_s =
      best_seconds(options.repeats, [&] { run = theirs.align(initial_m, defaults); });
  const Error default_error = error_of(run.transform, truth);
  std::printf(
      "  at pcl's defaults (%d iterations, no correspondence bound): pcl %.6f, ratio %.2f, "
      "pcl's error %.4f deg, %.4f mm\n",
      run.iterations, default_s, ours_s / default_s, default_error.rotation_deg,
      1e3 * default_error.translation_m);
  return Outcome::kAgreed;
}

}  // namespace rovernav::bench_peers
