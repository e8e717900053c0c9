#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "estimation_test_support.hpp"
#include "fsw/estimation/estimator.hpp"
#include "fsw/events/events.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::estimation;

namespace {

// The rover frame position of a world point seen from a pose, written out independently.
void seen_from(const geometry::Pose2& pose, double wx_m, double wy_m, double* x_m, double* y_m) {
  const double dx = wx_m - pose.x_m;
  const double dy = wy_m - pose.y_m;
  *x_m = std::cos(pose.theta_rad) * dx + std::sin(pose.theta_rad) * dy;
  *y_m = -std::sin(pose.theta_rad) * dx + std::cos(pose.theta_rad) * dy;
}

LandmarkSighting sighting_of(const geometry::Pose2& truth, double wx_m, double wy_m,
                             double sigma_m) {
  LandmarkSighting s{wx_m, wy_m, 0.0, 0.0, sigma_m, 13.8};
  seen_from(truth, wx_m, wy_m, &s.seen_x_m, &s.seen_y_m);
  return s;
}

}  // namespace

TEST_GROUP(EstimatorLandmark){void setup() override{events::log().clear();
}
}
;

TEST(EstimatorLandmark, TwoRocksCorrectPositionAndHeading) {
  // GIVEN a rover that believes it is 12 cm and 0.1 rad off the truth, with a prior that covers it
  const geometry::Pose2 truth{3.0, 2.0, 0.4};
  Estimator e;
  CHECK(e.configure(test::filter_config_at(geometry::Pose2{3.1, 1.93, 0.5}, 0.15, 0.15)));
  // WHEN it sees two rocks 1.5-2 m away, each to 1 cm, a few times (the EKF relinearises)
  for (int pass = 0; pass < 3; ++pass) {
    CHECK(e.update_landmark(sighting_of(truth, 4.6, 2.9, 0.01)).status == VisionStatus::kUsed);
    CHECK(e.update_landmark(sighting_of(truth, 4.2, 0.9, 0.01)).status == VisionStatus::kUsed);
  }
  // THEN the state is on the truth: the heading is measured, not only its change
  DOUBLES_EQUAL(truth.x_m, e.state().x_m, 0.01);
  DOUBLES_EQUAL(truth.y_m, e.state().y_m, 0.01);
  DOUBLES_EQUAL(truth.theta_rad, e.state().theta_rad, 0.005);
  CHECK(e.covariance()(2, 2) < 0.01 * 0.01);
  LONGS_EQUAL(6, e.counters().landmarks_used);
  // AND dead reckoning is untouched
  DOUBLES_EQUAL(3.1, e.dead_reckoning().x_m, 1e-12);
}

TEST(EstimatorLandmark, OneRockFixesWhatItCanSee) {
  // GIVEN a rover 10 cm to the side of where it believes it is, heading known to 1 mrad, seeing
  // one rock 2 m straight ahead
  const geometry::Pose2 truth{1.0, 1.0, 0.0};
  Estimator e;
  CHECK(e.configure(test::filter_config_at(geometry::Pose2{1.0, 1.1, 0.0}, 0.15, 0.001)));
  // WHEN the sighting is fused
  const VisionOutcome out = e.update_landmark(sighting_of(truth, 3.0, 1.0, 0.01));
  // THEN the sideways error is gone and the range is kept
  CHECK(out.status == VisionStatus::kUsed);
  DOUBLES_EQUAL(1.0, e.state().y_m, 0.01);
  DOUBLES_EQUAL(1.0, e.state().x_m, 0.002);
}

TEST(EstimatorLandmark, OneRockLeavesTheRotationAboutItUnobserved) {
  // GIVEN a rover uncertain in position (15 cm) and heading (0.15 rad), seeing one rock 2 m ahead
  const geometry::Pose2 truth{1.0, 1.0, 0.0};
  Estimator e;
  CHECK(e.configure(test::filter_config_at(truth, 0.15, 0.15)));
  CHECK(e.update_landmark(sighting_of(truth, 3.0, 1.0, 0.01)).status == VisionStatus::kUsed);
  const Matrix3& p = e.covariance();
  // THEN the range to it is fixed (x), and so is y + 2 m x theta (its bearing) ...
  CHECK(p(0, 0) < 0.011 * 0.011);
  const double bearing_var = p(1, 1) + 4.0 * p(1, 2) + 4.0 * p(2, 2);
  CHECK(bearing_var < 0.011 * 0.011);
  // ... but sideways position and heading each stay uncertain, errors of opposite sign: a turn
  // about the rock looks the same
  CHECK(p(1, 1) > 0.05 * 0.05);
  CHECK(p(2, 2) > 0.025 * 0.025);
  CHECK(p(1, 2) / std::sqrt(p(1, 1) * p(2, 2)) < -0.99);
}

TEST(EstimatorLandmark, AFarSightingIsGatedAndChangesNothing) {
  // GIVEN a confident filter and a sighting 1 m from where the rock should appear
  const geometry::Pose2 truth{1.0, 1.0, 0.0};
  Estimator e;
  CHECK(e.configure(test::filter_config_at(truth, 0.02, 0.01)));
  LandmarkSighting s = sighting_of(truth, 3.0, 1.0, 0.05);
  s.seen_y_m += 1.0;
  // WHEN it is offered
  const VisionOutcome out = e.update_landmark(s);
  // THEN it is rejected, counted and raised, and the state is as it was
  CHECK(out.status == VisionStatus::kRejected);
  CHECK(out.mahalanobis_sq > 13.8);
  LONGS_EQUAL(1, e.counters().landmarks_rejected);
  LONGS_EQUAL(0, e.counters().landmarks_used);
  LONGS_EQUAL(1, events::log().count_of(kEventLandmarkRejected));
  DOUBLES_EQUAL(1.0, e.state().y_m, 0.0);
  DOUBLES_EQUAL(0.02 * 0.02, e.covariance()(1, 1), 1e-15);
}

TEST(EstimatorLandmark, BadInputIsRefused) {
  const geometry::Pose2 truth{1.0, 1.0, 0.0};
  Estimator e;
  CHECK(e.configure(test::filter_config_at(truth, 0.1, 0.1)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  LandmarkSighting s = sighting_of(truth, 3.0, 1.0, 0.05);
  LandmarkSighting bad = s;
  bad.seen_x_m = nan;
  CHECK(e.update_landmark(bad).status == VisionStatus::kInvalidInput);
  bad = s;
  bad.sigma_m = 0.0;
  CHECK(e.update_landmark(bad).status == VisionStatus::kInvalidInput);
  bad = s;
  bad.gate_chi2 = -1.0;
  CHECK(e.update_landmark(bad).status == VisionStatus::kInvalidInput);
  LONGS_EQUAL(3, e.counters().landmarks_invalid);
  DOUBLES_EQUAL(0.1 * 0.1, e.covariance()(0, 0), 1e-15);
}

TEST(EstimatorLandmark, UpdatedCovarianceIsConsistent) {
  // GIVEN 400 rovers whose pose error is drawn from their prior, each seeing two rocks with noise
  // drawn from the sighting's sigma
  test::Gaussian g(17);
  const double sigma_xy_m = 0.05;
  const double sigma_theta_rad = 0.03;
  const double sigma_seen_m = 0.03;
  constexpr int kRuns = 400;
  double nees_sum = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    const geometry::Pose2 truth{2.0, 2.0, 0.3};
    const geometry::Pose2 believed{truth.x_m + sigma_xy_m * g(), truth.y_m + sigma_xy_m * g(),
                                   truth.theta_rad + sigma_theta_rad * g()};
    Estimator e;
    CHECK(e.configure(test::filter_config_at(believed, sigma_xy_m, sigma_theta_rad)));
    constexpr double kRocks[2][2] = {{4.0, 2.5}, {3.2, 0.8}};
    for (const auto& rock : kRocks) {
      LandmarkSighting s = sighting_of(truth, rock[0], rock[1], sigma_seen_m);
      s.seen_x_m += sigma_seen_m * g();
      s.seen_y_m += sigma_seen_m * g();
      s.gate_chi2 = 1e9;
      CHECK(e.update_landmark(s).status == VisionStatus::kUsed);
    }
    // WHEN the normalised estimation error squared is taken
    const Vector3 err(e.state().x_m - truth.x_m, e.state().y_m - truth.y_m,
                      geometry::wrap_angle_rad(e.state().theta_rad - truth.theta_rad));
    const Matrix3 p = e.covariance();
    const Matrix3 info = p.inverse();
    nees_sum += err.dot(info * err);
  }
  // THEN its sum lies inside the 95 % interval of a chi-square with 3 x 400 dof
  const double low = test::chi_square_quantile(0.025, 3.0 * kRuns);
  const double high = test::chi_square_quantile(0.975, 3.0 * kRuns);
  CHECK(nees_sum > low);
  CHECK(nees_sum < high);
}
