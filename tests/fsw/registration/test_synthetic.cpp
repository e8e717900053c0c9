// Registration of synthetic range maps of one terrain seen from two rover poses: the in-plane
// motion (dx forward, dy left, dtheta CCW in the previous rover frame) against the truth.
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "fsw/rangemap/range_map.hpp"
#include "fsw/registration/icp.hpp"
#include "fsw/registration/point_cloud.hpp"
#include "synthetic_terrain.hpp"

// CppUTest last: its leak-detector macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using registration::Config;
using registration::PointArrayView;
using registration::Result;
using registration::Status;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;

registration::StaticIcp<config::kRegistrationCapacityPoints> icp;
rangemap::StaticRangeMap<4096> previous_map;
rangemap::StaticRangeMap<4096> current_map;

void fill(rangemap::RangeMap* map, const std::vector<Eigen::Vector3f>& points, bool metric) {
  map->reset(metric);
  using fixed::MetresQ3_12;
  for (const Eigen::Vector3f& p : points) {
    rangemap::RangePoint point{};
    point.x = metric ? MetresQ3_12::from(p.x()) : MetresQ3_12::nan();
    point.y = metric ? MetresQ3_12::from(p.y()) : MetresQ3_12::nan();
    point.z = metric ? MetresQ3_12::from(p.z()) : MetresQ3_12::nan();
    point.level_px = 4;
    CHECK_TRUE(map->push(point));
  }
}

struct Case {
  double dx_m;
  double dy_m;
  double dtheta_deg;
};

// Registers the map from `previous` + motion onto the map from `previous`, from the truth with
// half of its rotation and translation removed; returns the result and the true motion.
Result register_case(const test::Terrain& terrain, const test::RoverPose& previous,
                     const Case& motion, Eigen::Isometry3d* truth) {
  // (the maps, 3,000 points each, are generated per case: deterministic seeds)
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
  // overlap only partly) and the navigation sequencer's default configuration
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

TEST(SyntheticRangeMaps, RegistersRangeMapsThroughTheirAdaptor) {
  // GIVEN two range maps (fsw/rangemap) of the terrain, the rover having turned 8 degrees left
  // and driven 15 cm
  const test::Terrain terrain(42, 400);
  const test::RoverPose previous{0.3, -0.2, 0.4};
  const test::RoverPose current{previous.x_m + 0.15 * std::cos(previous.theta_rad),
                                previous.y_m + 0.15 * std::sin(previous.theta_rad),
                                previous.theta_rad + 8.0 * kRadPerDeg};
  fill(&previous_map, test::range_map(terrain, previous, 40, 50, 0.002, 3), true);
  fill(&current_map, test::range_map(terrain, current, 40, 50, 0.002, 4), true);
  CHECK_TRUE(icp.configure(registration::default_config()));
  // WHEN the current map is registered onto the previous one, read in place, from dead
  // reckoning that says 12 cm and 6 degrees
  Eigen::Isometry3d guess = Eigen::Isometry3d::Identity();
  guess.linear() = Eigen::AngleAxisd(6.0 * kRadPerDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  guess.translation() = Eigen::Vector3d(0.12, 0.0, 0.0);
  const Result r = icp.register_maps(current_map, previous_map, guess);
  // THEN the motion comes back in the previous rover frame
  CHECK_TRUE(r.status == Status::kOk);
  DOUBLES_EQUAL(0.15, r.dx_m, 0.01);
  DOUBLES_EQUAL(0.0, r.dy_m, 0.01);
  DOUBLES_EQUAL(8.0, r.dtheta_rad / kRadPerDeg, 0.2);
  // AND a rectified (non-metric) map, whose points have no xyz, is refused as bad input
  fill(&current_map, test::range_map(terrain, current, 10, 10, 0.0, 4), false);
  CHECK_TRUE(icp.register_source(current_map, previous_map, guess).status == Status::kBadInput);
}

TEST(SyntheticRangeMaps, PairingWithPointsHoldsToTheSamplingGrid) {
  // GIVEN the hardest motion above (15 degrees right, 25 cm forward, 10 cm right)
  const test::Terrain terrain(42, 400);
  Config c = registration::default_config();
  c.surface = registration::Surface::kPoints;
  CHECK_TRUE(icp.configure(c));
  // WHEN paired with the closest points themselves (eq. (7) as written)
  Eigen::Isometry3d truth;
  const Result r =
      register_case(terrain, test::RoverPose{0.3, -0.2, 0.4}, Case{0.25, -0.10, -15.0}, &truth);
  const double error_m =
      std::hypot(r.dx_m - truth.translation().x(), r.dy_m - truth.translation().y());
  const double error_deg = std::fabs(r.dtheta_rad + 15.0 * kRadPerDeg) / kRadPerDeg;
  std::printf("\n  pairing with points: error %.4f m %.3f deg", error_m, error_deg);
  // THEN the motion misses the tolerance that tangent-plane pairing meets (the reason for
  // Surface::kTangentPlanes: the other map's sample points hold the in-plane motion back)
  CHECK_TRUE(r.status == Status::kOk);
  CHECK_TRUE(error_m > 0.01 || error_deg > 0.2);
}
