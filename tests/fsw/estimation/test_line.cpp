// Line sightings (a designated row of rocks): what a line measures and what it cannot.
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

// The line x = line_x_m (a row along Y) as seen from a rover at `truth` west of it, written out
// independently: the normal points east (world angle 0), the distance is line_x_m - x, and the
// normal's direction off the heading is -theta.
LineSighting row_seen_from(const geometry::Pose2& truth, double line_x_m, double sigma_m,
                           double sigma_rad) {
  return LineSighting{0.0,       line_x_m, -truth.theta_rad, line_x_m - truth.x_m, sigma_m,
                      sigma_rad, 13.8};
}

Estimator filter_at(const geometry::Pose2& believed, double sigma_xy_m, double sigma_theta_rad) {
  FilterConfig c = default_filter_config();
  c.initial_pose = believed;
  c.p0_diag =
      Vector3(sigma_xy_m * sigma_xy_m, sigma_xy_m * sigma_xy_m, sigma_theta_rad * sigma_theta_rad);
  Estimator e;
  CHECK(e.configure(c));
  return e;
}

}  // namespace

TEST_GROUP(EstimatorLine){void setup() override{events::log().clear();
}
}
;

TEST(EstimatorLine, ARowFixesHeadingAndDistanceAcrossItButNotAlongIt) {
  // GIVEN a rover 1.5 m west of a north-south row, believing itself 0.2 m west and 0.2 m south of
  // the truth and 0.12 rad to the left of its true heading, with a prior that covers it
  const geometry::Pose2 truth{3.0, 2.0, 0.3};
  Estimator e = filter_at(geometry::Pose2{2.8, 1.8, 0.42}, 0.25, 0.15);
  // WHEN it sees the row to 1 cm and 5 mrad, three times (the filter relinearises)
  for (int pass = 0; pass < 3; ++pass) {
    CHECK(e.update_line(row_seen_from(truth, 4.5, 0.01, 0.005)).status == VisionStatus::kUsed);
  }
  // THEN its heading and its distance from the row (X) are on the truth ...
  DOUBLES_EQUAL(truth.theta_rad, e.state().theta_rad, 0.006);
  DOUBLES_EQUAL(truth.x_m, e.state().x_m, 0.011);
  CHECK(e.covariance()(0, 0) < 0.011 * 0.011);
  CHECK(e.covariance()(2, 2) < 0.006 * 0.006);
  // ... but the position along it (Y) is as unsure and as wrong as before
  DOUBLES_EQUAL(1.8, e.state().y_m, 1e-9);
  DOUBLES_EQUAL(0.25 * 0.25, e.covariance()(1, 1), 1e-12);
  LONGS_EQUAL(3, e.counters().landmarks_used);
}

TEST(EstimatorLine, TheNormalWrapsAndAFarLineIsGated) {
  // GIVEN a rover heading west (pi - 0.01) with the row 1 m to its east, believing its heading
  // is -pi + 0.01 (the same direction but for 0.02 rad, across the wrap)
  const geometry::Pose2 truth{3.5, 2.0, geometry::kPi - 0.01};
  Estimator e = filter_at(geometry::Pose2{3.5, 2.0, -geometry::kPi + 0.01}, 0.1, 0.05);
  // WHEN it sees the row  THEN the innovation is the 0.02 rad, not 2 pi less it
  const LandmarkInnovation in =
      line_innovation(e.state_vector(), e.covariance(), row_seen_from(truth, 4.5, 0.01, 0.005));
  CHECK(in.valid);
  DOUBLES_EQUAL(0.0, in.innovation(0), 1e-12);
  DOUBLES_EQUAL(0.02, std::fabs(in.innovation(1)), 1e-9);
  // AND a line 1 m farther than the filter could believe is refused, the state unchanged
  LineSighting far = row_seen_from(truth, 4.5, 0.01, 0.005);
  far.seen_distance_m += 1.0;
  const VisionOutcome out = e.update_line(far);
  CHECK(out.status == VisionStatus::kRejected);
  DOUBLES_EQUAL(3.5, e.state().x_m, 0.0);
  LONGS_EQUAL(1, e.counters().landmarks_rejected);
}

TEST(EstimatorLine, BadInputIsRefused) {
  Estimator e = filter_at(geometry::Pose2{1.0, 1.0, 0.0}, 0.1, 0.1);
  LineSighting bad = row_seen_from(geometry::Pose2{1.0, 1.0, 0.0}, 4.5, 0.01, 0.005);
  bad.sigma_rad = 0.0;
  CHECK(e.update_line(bad).status == VisionStatus::kInvalidInput);
  bad = row_seen_from(geometry::Pose2{1.0, 1.0, 0.0}, 4.5, 0.01, 0.005);
  bad.seen_normal_rad = NAN;
  CHECK(e.update_line(bad).status == VisionStatus::kInvalidInput);
  LONGS_EQUAL(2, e.counters().landmarks_invalid);
  DOUBLES_EQUAL(1.0, e.state().x_m, 0.0);
}

TEST(EstimatorLine, UpdatedCovarianceIsConsistent) {
  // GIVEN 400 rovers whose pose error is drawn from their prior, each seeing two rows (one
  // north-south, one at 60 degrees, so that together they fix the whole pose) with noise drawn
  // from the sightings' sigmas
  test::Gaussian g(29);
  const double sigma_xy_m = 0.1;
  const double sigma_theta_rad = 0.05;
  const double sigma_m = 0.03;
  const double sigma_rad = 0.02;
  constexpr int kRuns = 400;
  double nees_sum = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    const geometry::Pose2 truth{2.0, 2.0, 0.3};
    const geometry::Pose2 believed{truth.x_m + sigma_xy_m * g(), truth.y_m + sigma_xy_m * g(),
                                   truth.theta_rad + sigma_theta_rad * g()};
    Estimator e = filter_at(believed, sigma_xy_m, sigma_theta_rad);
    for (const double normal_rad : {0.0, geometry::kPi / 3.0}) {
      // The line n . p = n . truth + 1.5: 1.5 m from the rover along its normal.
      const double n_x = std::cos(normal_rad);
      const double n_y = std::sin(normal_rad);
      LineSighting s{normal_rad,
                     n_x * truth.x_m + n_y * truth.y_m + 1.5,
                     geometry::wrap_angle_rad(normal_rad - truth.theta_rad) + sigma_rad * g(),
                     1.5 + sigma_m * g(),
                     sigma_m,
                     sigma_rad,
                     1e9};
      CHECK(e.update_line(s).status == VisionStatus::kUsed);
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
