// Line sightings (a designated row of rocks): a point seen on a known line fixes the position
// across it, and with points seen at different offsets along it, the heading.
#include <Eigen/LU>
#include <cmath>

#include "estimation_test_support.hpp"
#include "fsw/estimation/estimator.hpp"
#include "fsw/events/events.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::estimation;

namespace {

// The point (line_x_m, y_m) of the north-south line X = line_x_m, seen from `truth`: written out
// independently of the estimator. The line's normal points east (world angle 0).
LineSighting row_point_seen_from(const geometry::Pose2& truth, double line_x_m, double y_m,
                                 double sigma_m) {
  const double dx = line_x_m - truth.x_m;
  const double dy = y_m - truth.y_m;
  return LineSighting{0.0,
                      line_x_m,
                      std::cos(truth.theta_rad) * dx + std::sin(truth.theta_rad) * dy,
                      -std::sin(truth.theta_rad) * dx + std::cos(truth.theta_rad) * dy,
                      sigma_m,
                      10.83};
}

}  // namespace

TEST_GROUP(EstimatorLine){void setup() override{events::log().clear();
}
}
;

TEST(EstimatorLine, APointStraightAheadFixesTheDistanceAcrossTheRowOnly) {
  // GIVEN a rover heading east 1.5 m west of a north-south row, believing itself 0.2 m west and
  // 0.2 m south of the truth, its heading known
  const geometry::Pose2 truth{3.0, 2.0, 0.0};
  Estimator e;
  CHECK(e.configure(test::filter_config_at(geometry::Pose2{2.8, 1.8, 0.0}, 0.25, 1e-4)));
  // WHEN it sees the row's point straight ahead to 1 cm
  CHECK(e.update_line(row_point_seen_from(truth, 4.5, 2.0, 0.01)).status == VisionStatus::kUsed);
  // THEN X is on the truth and sure; Y (along the row) is as unsure and as wrong as before
  DOUBLES_EQUAL(truth.x_m, e.state().x_m, 0.005);
  CHECK(e.covariance()(0, 0) < 0.011 * 0.011);
  DOUBLES_EQUAL(1.8, e.state().y_m, 1e-9);
  DOUBLES_EQUAL(0.25 * 0.25, e.covariance()(1, 1), 1e-12);
  LONGS_EQUAL(1, e.counters().landmarks_used);
}

TEST(EstimatorLine, PointsAlongTheRowAlsoFixTheHeading) {
  // GIVEN the same rover whose filter is 0.2 m west and 0.1 rad left of the truth
  const geometry::Pose2 truth{3.0, 2.0, 0.0};
  Estimator e;
  CHECK(e.configure(test::filter_config_at(geometry::Pose2{2.8, 2.0, 0.1}, 0.25, 0.15)));
  // WHEN it sees points of the row 0.9 m left and 0.9 m right of straight ahead, a few times
  for (int pass = 0; pass < 3; ++pass) {
    CHECK(e.update_line(row_point_seen_from(truth, 4.5, 2.9, 0.01)).status == VisionStatus::kUsed);
    CHECK(e.update_line(row_point_seen_from(truth, 4.5, 1.1, 0.01)).status == VisionStatus::kUsed);
  }
  // THEN heading and X are on the truth: two offsets along the line tell a turn from a shift
  DOUBLES_EQUAL(truth.theta_rad, e.state().theta_rad, 0.01);
  DOUBLES_EQUAL(truth.x_m, e.state().x_m, 0.01);
  CHECK(e.covariance()(2, 2) < 0.012 * 0.012);
}

TEST(EstimatorLine, AFarLineIsGatedAndBadInputIsRefused) {
  const geometry::Pose2 truth{3.0, 2.0, 0.0};
  Estimator e;
  CHECK(e.configure(test::filter_config_at(truth, 0.1, 0.05)));
  // GIVEN a point seen 1 m beyond the row  THEN it is refused and nothing changes
  LineSighting far = row_point_seen_from(truth, 4.5, 2.0, 0.01);
  far.seen_x_m += 1.0;
  CHECK(e.update_line(far).status == VisionStatus::kRejected);
  DOUBLES_EQUAL(3.0, e.state().x_m, 0.0);
  LONGS_EQUAL(1, e.counters().landmarks_rejected);
  // AND input that is not finite, or a sigma that is not positive, is invalid
  LineSighting bad = row_point_seen_from(truth, 4.5, 2.0, 0.01);
  bad.sigma_m = 0.0;
  CHECK(e.update_line(bad).status == VisionStatus::kInvalidInput);
  bad = row_point_seen_from(truth, 4.5, 2.0, 0.01);
  bad.seen_y_m = NAN;
  CHECK(e.update_line(bad).status == VisionStatus::kInvalidInput);
  LONGS_EQUAL(2, e.counters().landmarks_invalid);
  DOUBLES_EQUAL(3.0, e.state().x_m, 0.0);
}

TEST(EstimatorLine, TheJacobianMatchesAFiniteDifference) {
  const Vector3 x(2.7, 1.9, 0.37);
  const LineSighting s{0.6, 4.0, 1.4, 0.5, 0.05, 10.83};
  const LineInnovation in = line_innovation(x, Matrix3::Identity(), s);
  for (int k = 0; k < 3; ++k) {
    Vector3 dx = Vector3::Zero();
    dx(k) = 1e-6;
    const double dh = -(line_innovation(x + dx, Matrix3::Identity(), s).innovation_m -
                        line_innovation(x - dx, Matrix3::Identity(), s).innovation_m) /
                      2e-6;
    DOUBLES_EQUAL(dh, in.h(0, k), 1e-8);
  }
}

TEST(EstimatorLine, UpdatedCovarianceIsConsistent) {
  // GIVEN 400 rovers whose pose error is drawn from their prior, each seeing three points on two
  // lines (north-south and at 60 degrees) with noise drawn from the sightings' sigma
  test::Gaussian g(29);
  const double sigma_xy_m = 0.1;
  const double sigma_theta_rad = 0.05;
  const double sigma_m = 0.03;
  constexpr int kRuns = 400;
  double nees_sum = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    const geometry::Pose2 truth{2.0, 2.0, 0.3};
    const geometry::Pose2 believed{truth.x_m + sigma_xy_m * g(), truth.y_m + sigma_xy_m * g(),
                                   truth.theta_rad + sigma_theta_rad * g()};
    Estimator e;
    CHECK(e.configure(test::filter_config_at(believed, sigma_xy_m, sigma_theta_rad)));
    const double c = std::cos(truth.theta_rad);
    const double s = std::sin(truth.theta_rad);
    const double seen[3][3] = {{0.0, 1.5, 0.8}, {0.0, 1.5, -0.8}, {geometry::kPi / 3.0, 1.2, 0.3}};
    for (const auto& q : seen) {
      const double normal_rad = q[0];
      // The point q[1], q[2] in the rover frame; the line through it with the given normal.
      const double wx = truth.x_m + c * q[1] - s * q[2];
      const double wy = truth.y_m + s * q[1] + c * q[2];
      const double n_x = std::cos(normal_rad);
      const double n_y = std::sin(normal_rad);
      // Noise across the line, moved into the rover frame.
      const double across_m = sigma_m * g();
      const double rx = c * n_x + s * n_y;
      const double ry = -s * n_x + c * n_y;
      LineSighting sighting{
          normal_rad, n_x * wx + n_y * wy, q[1] + across_m * rx, q[2] + across_m * ry, sigma_m,
          1e9};
      CHECK(e.update_line(sighting).status == VisionStatus::kUsed);
    }
    // WHEN the normalised estimation error squared is taken
    const Vector3 err(e.state().x_m - truth.x_m, e.state().y_m - truth.y_m,
                      geometry::wrap_angle_rad(e.state().theta_rad - truth.theta_rad));
    nees_sum += err.dot(e.covariance().inverse() * err);
  }
  // THEN its sum lies inside the 95 % interval of a chi-square with 3 x 400 dof
  CHECK(nees_sum > test::chi_square_quantile(0.025, 3.0 * kRuns));
  CHECK(nees_sum < test::chi_square_quantile(0.975, 3.0 * kRuns));
}
