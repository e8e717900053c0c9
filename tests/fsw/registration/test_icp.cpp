// The registration's contract: configuration, failure statuses and their events, the frame
// convention, convergence, acceleration and the boot self-check.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "fsw/events/events.hpp"
#include "fsw/registration/icp.hpp"
#include "fsw/registration/point_cloud.hpp"
#include "fsw/registration/self_check.hpp"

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
registration::StaticIcp<64> small_icp;

// 900 points spread at random (no grid to lock onto) over 1.2 m x 1.2 m of ground ahead of the
// rover with 20 rocks, in the previous rover frame.
std::vector<Eigen::Vector3f> patch() {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(0.0F, 1.2F);
  std::uniform_real_distribution<float> radius(0.04F, 0.09F);
  std::uniform_real_distribution<float> height(0.03F, 0.10F);
  float rocks[20][4];  // x, y, radius, height in metres
  for (auto& rock : rocks) {
    rock[0] = 0.6F + u(rng);
    rock[1] = -0.6F + u(rng);
    rock[2] = radius(rng);
    rock[3] = height(rng);
  }
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 900; ++i) {
    const float x = 0.6F + u(rng);
    const float y = -0.6F + u(rng);
    float z = 0.02F * x;
    for (const auto& rock : rocks) {
      const float d2 = (x - rock[0]) * (x - rock[0]) + (y - rock[1]) * (y - rock[1]);
      z += rock[3] * std::exp(-d2 / (rock[2] * rock[2]));
    }
    points.emplace_back(x, y, z);
  }
  return points;
}

// The same points seen from a rover that moved by `motion` (pose of current in previous).
std::vector<Eigen::Vector3f> seen_after(const std::vector<Eigen::Vector3f>& previous,
                                        const Eigen::Isometry3d& motion) {
  std::vector<Eigen::Vector3f> current;
  for (const Eigen::Vector3f& p : previous) {
    current.push_back((motion.inverse() * p.cast<double>()).cast<float>());
  }
  return current;
}

Eigen::Isometry3d planar_motion(double dx_m, double dy_m, double dtheta_rad) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Eigen::AngleAxisd(dtheta_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  m.translation() = Eigen::Vector3d(dx_m, dy_m, 0.0);
  return m;
}

std::size_t events_with(std::uint16_t id) {
  return events::log().count_of(id);
}

}  // namespace

// (clang-format would mangle a TEST_GROUP body)
// clang-format off
TEST_GROUP(Icp) {
  void setup() override { events::log().clear(); }
};
// clang-format on

TEST(Icp, ConfigureValidatesEveryField) {
  // GIVEN the defaults  THEN they are valid
  const Config good = registration::default_config();
  CHECK_TRUE(registration::is_valid(good));
  CHECK_TRUE(icp.configure(good));
  // GIVEN one field out of range at a time  THEN configure refuses
  Config c = good;
  c.max_iterations = 0;
  CHECK_FALSE(icp.configure(c));
  c = good;
  c.max_iterations = config::kIcpIterationLimit + 1U;
  CHECK_FALSE(icp.configure(c));
  c = good;
  c.data_resolution_m = -0.01;
  CHECK_FALSE(icp.configure(c));
  c = good;
  c.initial_max_distance_m = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(icp.configure(c));
  c = good;
  c.convergence_rotation_rad = 0.0;
  CHECK_FALSE(icp.configure(c));
  c = good;
  c.max_correction_translation_m = std::numeric_limits<double>::infinity();
  CHECK_FALSE(icp.configure(c));
  c = good;
  c.min_matches = 2;
  CHECK_FALSE(icp.configure(c));
  c = good;
  c.min_matched_fraction = 1.5;
  CHECK_FALSE(icp.configure(c));
  c = good;
  c.surface = static_cast<registration::Surface>(7);
  CHECK_FALSE(icp.configure(c));
  c = good;
  c.max_source_points = c.min_matches - 1U;
  CHECK_FALSE(icp.configure(c));
  c.max_source_points = 0;  // every point
  CHECK_TRUE(icp.configure(c));
}

TEST(Icp, SourcePointsAreThinnedEvenlyToTheirBound) {
  // GIVEN the rocky patch moved 5 cm and 2 degrees, registered with all 900 points
  const std::vector<Eigen::Vector3f> previous = patch();
  const Eigen::Isometry3d motion = planar_motion(0.05, 0.01, 2.0 * kRadPerDeg);
  const std::vector<Eigen::Vector3f> current = seen_after(previous, motion);
  Config c = registration::default_config();
  c.max_iterations = config::kIcpIterationLimit;
  c.max_source_points = 0;
  CHECK_TRUE(icp.configure(c));
  const Result all = icp.register_maps(PointArrayView(current.data(), current.size()),
                                       PointArrayView(previous.data(), previous.size()),
                                       Eigen::Isometry3d::Identity());
  CHECK_TRUE(all.status == Status::kOk && all.converged);
  LONGS_EQUAL(all.matches, 900U * all.matched_fraction + 0.5);
  // WHEN capped at 899 and 450 points (every 2nd either way) and at 300 (every 3rd)
  const std::uint32_t caps[3] = {899, 450, 300};
  const std::uint32_t used[3] = {450, 450, 300};
  for (int k = 0; k < 3; ++k) {
    c.max_source_points = caps[k];
    CHECK_TRUE(icp.configure(c));
    const Result r = icp.register_maps(PointArrayView(current.data(), current.size()),
                                       PointArrayView(previous.data(), previous.size()),
                                       Eigen::Isometry3d::Identity());
    // THEN only the thinned points pair, nearly all of them, and the motion is the one all the
    // points give, to a fraction of the patch's own registration error
    CHECK_TRUE(r.status == Status::kOk && r.converged);
    CHECK_TRUE(r.matches <= used[k] && r.matches > used[k] * 9U / 10U);
    DOUBLES_EQUAL(static_cast<double>(r.matches) / used[k], r.matched_fraction, 1e-12);
    DOUBLES_EQUAL(all.dx_m, r.dx_m, 1e-3);
    DOUBLES_EQUAL(all.dy_m, r.dy_m, 1e-3);
    DOUBLES_EQUAL(all.dtheta_rad, r.dtheta_rad, 1e-3);
  }
  // AND all the points give the motion within the patch's accuracy from a 2-degree guess error
  DOUBLES_EQUAL(0.05, all.dx_m, 3e-3);
  DOUBLES_EQUAL(0.01, all.dy_m, 3e-3);
  DOUBLES_EQUAL(2.0 * kRadPerDeg, all.dtheta_rad, 4e-3);
}

TEST(Icp, FrameConventionForwardAndLeftTurn) {
  // GIVEN a rover that drove 10 cm forward, 2 cm left and turned 5 degrees CCW
  const std::vector<Eigen::Vector3f> previous = patch();
  const Eigen::Isometry3d motion = planar_motion(0.10, 0.02, 5.0 * kRadPerDeg);
  const std::vector<Eigen::Vector3f> current = seen_after(previous, motion);
  // (exact copies: pairing with points converges exactly, with tangent planes to millimetres)
  const registration::Surface surfaces[2] = {registration::Surface::kPoints,
                                             registration::Surface::kTangentPlanes};
  const double tolerance_m[2] = {1e-5, 3e-3};
  const double tolerance_rad[2] = {1e-5, 2e-3};
  for (int k = 0; k < 2; ++k) {
    Config c = registration::default_config();
    c.surface = surfaces[k];
    c.convergence_translation_m = 1e-7;
    c.convergence_rotation_rad = 1e-7;
    c.max_iterations = config::kIcpIterationLimit;
    CHECK_TRUE(icp.configure(c));
    // WHEN the current map (source) is registered onto the previous one (target) from a guess
    // 2 cm, 1 cm and 1 degree short
    const Result r = icp.register_maps(PointArrayView(current.data(), current.size()),
                                       PointArrayView(previous.data(), previous.size()),
                                       planar_motion(0.08, 0.01, 4.0 * kRadPerDeg));
    // THEN T * source ~ target: dx forward, dy left, dtheta CCW, in the previous rover frame
    CHECK_TRUE(r.status == Status::kOk);
    DOUBLES_EQUAL(0.10, r.dx_m, tolerance_m[k]);
    DOUBLES_EQUAL(0.02, r.dy_m, tolerance_m[k]);
    DOUBLES_EQUAL(5.0 * kRadPerDeg, r.dtheta_rad, tolerance_rad[k]);
    CHECK_TRUE((r.rotation - motion.linear()).cwiseAbs().maxCoeff() < tolerance_rad[k]);
    DOUBLES_EQUAL(1.0, r.matched_fraction, 1e-9);
    CHECK_TRUE(r.resolution_m > 0.01 && r.resolution_m < 0.04);  // D: median spacing
  }
}

TEST(Icp, BadInputIsRejectedWithAnEvent) {
  CHECK_TRUE(small_icp.configure(registration::default_config()));
  std::vector<Eigen::Vector3f> points(65, Eigen::Vector3f(1.0F, 0.0F, 0.0F));
  for (std::size_t i = 0; i < points.size(); ++i) {
    points[i] = Eigen::Vector3f(0.1F * static_cast<float>(i % 8), 0.1F * static_cast<float>(i / 8),
                                0.01F * static_cast<float>(i % 3));
  }
  const PointArrayView cloud(points.data(), 64);
  // GIVEN no target yet  THEN bad input, named so in the tools' reports
  const Status none = small_icp.register_source(cloud, cloud, Eigen::Isometry3d::Identity()).status;
  CHECK_TRUE(none == Status::kBadInput);
  STRCMP_EQUAL("bad input", status_name(none));
  // GIVEN an empty or oversized target  THEN set_target refuses
  CHECK_TRUE(small_icp.set_target(PointArrayView(points.data(), 0)) == Status::kBadInput);
  CHECK_TRUE(small_icp.set_target(PointArrayView(points.data(), 65)) == Status::kBadInput);
  // GIVEN a good target
  CHECK_TRUE(small_icp.set_target(cloud) == Status::kOk);
  // WHEN the source is empty, oversized, non-finite, or the guess is not a rotation
  CHECK_TRUE(
      small_icp
          .register_source(PointArrayView(points.data(), 0), cloud, Eigen::Isometry3d::Identity())
          .status == Status::kBadInput);
  CHECK_TRUE(
      small_icp
          .register_source(PointArrayView(points.data(), 65), cloud, Eigen::Isometry3d::Identity())
          .status == Status::kBadInput);
  Eigen::Matrix3d scaled = 1.001 * Eigen::Matrix3d::Identity();
  CHECK_TRUE(small_icp.register_source(cloud, cloud, scaled, Eigen::Vector3d::Zero()).status ==
             Status::kBadInput);
  Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity();
  reflection(2, 2) = -1.0;
  CHECK_TRUE(small_icp.register_source(cloud, cloud, reflection, Eigen::Vector3d::Zero()).status ==
             Status::kBadInput);
  CHECK_TRUE(small_icp
                 .register_source(cloud, cloud, Eigen::Matrix3d::Identity(),
                                  Eigen::Vector3d(0.0, std::nan(""), 0.0))
                 .status == Status::kBadInput);
  points[5].x() = std::numeric_limits<float>::infinity();
  CHECK_TRUE(small_icp.register_source(cloud, cloud, Eigen::Isometry3d::Identity()).status ==
             Status::kBadInput);
  // THEN each raised a bad-input event
  LONGS_EQUAL(9, events_with(registration::kEventBadInput));
  // AND a target of one repeated point has no resolution to estimate
  std::vector<Eigen::Vector3f> same(10, Eigen::Vector3f(1.0F, 2.0F, 3.0F));
  CHECK_TRUE(small_icp.set_target(PointArrayView(same.data(), same.size())) == Status::kBadInput);
}

TEST(Icp, TooFewMatchesWhenTheMapsDoNotOverlap) {
  // GIVEN a source 10 m away from the target and an identity guess
  const std::vector<Eigen::Vector3f> previous = patch();
  const std::vector<Eigen::Vector3f> current = seen_after(previous, planar_motion(10.0, 0.0, 0.0));
  CHECK_TRUE(icp.configure(registration::default_config()));
  const Result r = icp.register_maps(PointArrayView(current.data(), current.size()),
                                     PointArrayView(previous.data(), previous.size()),
                                     Eigen::Isometry3d::Identity());
  // THEN no motion is claimed
  CHECK_TRUE(r.status == Status::kTooFewMatches);
  LONGS_EQUAL(0, r.matches);
  LONGS_EQUAL(1, events_with(registration::kEventTooFewMatches));
}

TEST(Icp, TooFewMatchesWhenTheFinalOverlapIsSmall) {
  // GIVEN a source of which a fifth sees the target's ground and the rest lies 5 m away, and a
  // demand for half of the source matched
  const std::vector<Eigen::Vector3f> previous = patch();
  std::vector<Eigen::Vector3f> current;
  for (std::size_t i = 0; i < previous.size(); ++i) {
    current.push_back(previous[i] + Eigen::Vector3f(i % 5U == 0U ? 0.0F : 5.0F, 0.0F, 0.0F));
  }
  Config c = registration::default_config();
  c.min_matched_fraction = 0.5;
  CHECK_TRUE(icp.configure(c));
  const Result r = icp.register_maps(PointArrayView(current.data(), current.size()),
                                     PointArrayView(previous.data(), previous.size()),
                                     Eigen::Isometry3d::Identity());
  // THEN the registration is refused for too little overlap, however well the fifth matched
  LONGS_EQUAL(static_cast<int>(Status::kTooFewMatches), static_cast<int>(r.status));
  DOUBLES_EQUAL(0.2, r.matched_fraction, 0.01);
}

TEST(Icp, DivergedWhenTheCorrectionExceedsItsBound) {
  // GIVEN a 5 cm error in the guess and a 1 cm bound on the correction
  const std::vector<Eigen::Vector3f> previous = patch();
  const std::vector<Eigen::Vector3f> current = seen_after(previous, planar_motion(0.05, 0.0, 0.0));
  Config c = registration::default_config();
  c.max_correction_translation_m = 0.01;
  CHECK_TRUE(icp.configure(c));
  const Result r = icp.register_maps(PointArrayView(current.data(), current.size()),
                                     PointArrayView(previous.data(), previous.size()),
                                     Eigen::Isometry3d::Identity());
  // THEN the motion is refused, not returned silently
  CHECK_TRUE(r.status == Status::kDiverged);
  LONGS_EQUAL(1, events_with(registration::kEventDiverged));
  // AND with the default bound the same registration succeeds
  c = registration::default_config();
  c.surface = registration::Surface::kPoints;  // exact copies: exact answer
  CHECK_TRUE(icp.configure(c));
  const Result ok = icp.register_maps(PointArrayView(current.data(), current.size()),
                                      PointArrayView(previous.data(), previous.size()),
                                      Eigen::Isometry3d::Identity());
  CHECK_TRUE(ok.status == Status::kOk);
  DOUBLES_EQUAL(0.05, ok.dx_m, 1e-3);
}

TEST(Icp, DegenerateWhenTheMapsAreALine) {
  // GIVEN two maps of points along one line (a rotation about it is undetermined)
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i < 200; ++i) {
    line.emplace_back(0.01F * static_cast<float>(i), 0.0F, 0.0F);
  }
  const std::vector<Eigen::Vector3f> moved = seen_after(line, planar_motion(0.005, 0.0, 0.0));
  CHECK_TRUE(icp.configure(registration::default_config()));
  const Result r =
      icp.register_maps(PointArrayView(moved.data(), moved.size()),
                        PointArrayView(line.data(), line.size()), Eigen::Isometry3d::Identity());
  CHECK_TRUE(r.status == Status::kDegenerate);
  LONGS_EQUAL(1, events_with(registration::kEventDegenerate));
}

TEST(Icp, IterationBoundGivesANotConvergedWarning) {
  // GIVEN a 10-degree error and a single iteration allowed
  const std::vector<Eigen::Vector3f> previous = patch();
  const std::vector<Eigen::Vector3f> current =
      seen_after(previous, planar_motion(0.0, 0.0, 10.0 * kRadPerDeg));
  Config c = registration::default_config();
  c.max_iterations = 1;
  CHECK_TRUE(icp.configure(c));
  const Result r = icp.register_maps(PointArrayView(current.data(), current.size()),
                                     PointArrayView(previous.data(), previous.size()),
                                     Eigen::Isometry3d::Identity());
  // THEN the estimate comes back flagged as not converged, with a warning event
  CHECK_TRUE(r.status == Status::kOk);
  CHECK_FALSE(r.converged);
  LONGS_EQUAL(1, r.iterations);
  LONGS_EQUAL(1, events_with(registration::kEventNotConverged));
}

TEST(Icp, AccelerationCutsIterationsNotAccuracy) {
  // GIVEN a 6 cm, 2 cm, 3-degree error on the rocky patch, paired through tangent planes (a slow,
  // linearly converging series)
  const std::vector<Eigen::Vector3f> previous = patch();
  const Eigen::Isometry3d motion = planar_motion(0.06, -0.02, 3.0 * kRadPerDeg);
  const std::vector<Eigen::Vector3f> current = seen_after(previous, motion);
  Config c = registration::default_config();
  c.max_iterations = config::kIcpIterationLimit;
  c.convergence_translation_m = 1e-5;
  c.convergence_rotation_rad = 1e-5;
  // WHEN registered with acceleration
  CHECK_TRUE(icp.configure(c));
  const Result fast = icp.register_maps(PointArrayView(current.data(), current.size()),
                                        PointArrayView(previous.data(), previous.size()),
                                        Eigen::Isometry3d::Identity());
  // THEN it converges to the motion, having extrapolated
  CHECK_TRUE(fast.status == Status::kOk && fast.converged);
  CHECK_TRUE(fast.extrapolations > 0U);
  DOUBLES_EQUAL(0.06, fast.dx_m, 3e-3);
  DOUBLES_EQUAL(-0.02, fast.dy_m, 3e-3);
  DOUBLES_EQUAL(3.0 * kRadPerDeg, fast.dtheta_rad, 2e-3);
  // AND without acceleration the same number of iterations does not reach convergence
  c.accelerate = false;
  c.max_iterations = fast.iterations;
  CHECK_TRUE(icp.configure(c));
  const Result plain = icp.register_maps(PointArrayView(current.data(), current.size()),
                                         PointArrayView(previous.data(), previous.size()),
                                         Eigen::Isometry3d::Identity());
  LONGS_EQUAL(0, plain.extrapolations);
  CHECK_FALSE(plain.converged);
}

TEST(Icp, BootSelfCheckPassesAndCanFail) {
  // GIVEN the flight instance  THEN the built-in test passes without a warning and leaves the
  // sequencer's defaults configured
  CHECK_TRUE(registration::self_check(icp));
  LONGS_EQUAL(0, events::log().size());
  CHECK_TRUE(icp.config().surface == registration::default_config().surface);
  CHECK_EQUAL(registration::default_config().max_iterations, icp.config().max_iterations);
  // GIVEN a configuration that cannot reach the motion, or an invalid one  THEN it fails
  Config c = registration::self_check_config();
  c.max_iterations = 1;
  CHECK_FALSE(registration::self_check(icp, c));
  c.max_iterations = 0;
  CHECK_FALSE(registration::self_check(icp, c));
  CHECK_TRUE(registration::is_valid(icp.config()));
}
