// Registration of synthetic range maps of one terrain seen from two rover poses: the in-plane
// motion (dx forward, dy left, dtheta CCW in the previous rover frame) against the truth.
#include <cmath>
#include <cstdio>
#include <vector>

#include "fsw/registration/icp.hpp"
#include "fsw/registration/point_cloud.hpp"
#include "synthetic_terrain.hpp"

// CppUTest last: its leak-detector macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using registration::PointArrayView;
using registration::Result;
using registration::Status;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;

registration::Icp<config::kRegistrationCapacityPoints> icp;

struct Case {
  double dx_m;
  double dy_m;
  double dtheta_deg;
};

// Registers the map from `previous` + motion onto the map from `previous`, from the truth with
// half of its rotation and translation removed; returns the result and the true motion.
Result register_case(const test::Terrain& terrain, const test::RoverPose& previous,
                     const Case& motion, Eigen::Isometry3d* truth) {
  const double c = std::cos(previous.theta_rad);
  const double s = std::sin(previous.theta_rad);
  const test::RoverPose current{previous.x_m + c * motion.dx_m - s * motion.dy_m,
                                previous.y_m + s * motion.dx_m + c * motion.dy_m,
                                previous.theta_rad + motion.dtheta_deg * kRadPerDeg};
  const std::vector<Eigen::Vector3f> target = test::range_map(terrain, previous, 50, 60, 0.002, 1);
  const std::vector<Eigen::Vector3f> source = test::range_map(terrain, current, 50, 60, 0.002, 2);
  *truth =
      test::rover_in_world(terrain, previous).inverse() * test::rover_in_world(terrain, current);
  const Eigen::AngleAxisd rotation(truth->linear());
  Eigen::Isometry3d initial = Eigen::Isometry3d::Identity();
  initial.linear() = Eigen::AngleAxisd(0.5 * rotation.angle(), rotation.axis()).toRotationMatrix();
  initial.translation() = 0.5 * truth->translation();
  return icp.register_maps(PointArrayView(source.data(), source.size()),
                           PointArrayView(target.data(), target.size()), initial);
}

}  // namespace

TEST_GROUP(SyntheticRangeMaps){};

TEST(SyntheticRangeMaps, InPlaneMotionWithinOneCentimetreAndPointTwoDegrees) {
  // GIVEN one rocky terrain and rover motions up to 15 degrees and 30 centimetres (the maps
  // overlap only partly) and the navigation executive's default configuration
  const test::Terrain terrain(42, 400);
  const Case cases[] = {{0.30, 0.0, 0.0},
                        {0.20, 0.05, 10.0},
                        {0.0, 0.0, 15.0},
                        {0.25, -0.10, -15.0},
                        {0.10, 0.20, 5.0}};
  CHECK_TRUE(icp.configure(registration::default_config()));
  for (const Case& motion : cases) {
    // WHEN the current map is registered onto the previous one from half the true motion
    Eigen::Isometry3d truth;
    const Result r = register_case(terrain, test::RoverPose{0.3, -0.2, 0.4}, motion, &truth);
    const double error_x_m = r.dx_m - truth.translation().x();
    const double error_y_m = r.dy_m - truth.translation().y();
    const double error_theta_deg = (r.dtheta_rad - motion.dtheta_deg * kRadPerDeg) / kRadPerDeg;
    std::printf(
        "\n  motion %.2f m %.2f m %.1f deg: status %d, %u it, conv %d, matched %.2f, "
        "D %.4f m, mu %.4f m, error %.4f m %.4f m %.4f deg",
        motion.dx_m, motion.dy_m, motion.dtheta_deg, static_cast<int>(r.status), r.iterations,
        r.converged ? 1 : 0, r.matched_fraction, r.resolution_m, r.mu_m, error_x_m, error_y_m,
        error_theta_deg);
    // THEN dx, dy within 1 cm and dtheta within 0.2 degrees of the truth
    CHECK_TRUE(r.status == Status::kOk);
    CHECK_TRUE(std::hypot(error_x_m, error_y_m) <= 0.01);
    CHECK_TRUE(std::fabs(error_theta_deg) <= 0.2);
  }
}
