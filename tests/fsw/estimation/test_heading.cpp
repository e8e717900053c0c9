// Heading sightings (a wall's direction) and a lost filter's inflated covariance: a 1-D update
// of theta, and the widening that lets a landmark far from where the filter expects one in.
#include <cmath>

#include "estimation_test_support.hpp"
#include "fsw/estimation/estimator.hpp"
#include "fsw/events/events.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::estimation;

TEST_GROUP(EstimatorHeading){void setup() override{events::log().clear();
}
}
;

TEST(EstimatorHeading, AHeadingSightingMovesThetaByTheScalarKalmanGain) {
  // GIVEN a filter 0.3 rad left of a heading of 0.1 rad, its heading sigma 0.4 rad
  Estimator e;
  CHECK(e.configure(test::filter_config_at(geometry::Pose2{2.0, 1.0, 0.4}, 0.2, 0.4)));
  // WHEN it sees the heading 0.1 rad with sigma 0.1 rad
  const VisionOutcome o = e.update_heading(HeadingSighting{0.1, 0.1, 10.83});
  // THEN theta moves by k = 0.16 / (0.16 + 0.01) of the innovation, its variance to (1 - k) 0.16,
  // and the position, uncorrelated with it, stays
  CHECK(o.status == VisionStatus::kUsed);
  const double k = 0.16 / 0.17;
  DOUBLES_EQUAL(0.4 - k * 0.3, e.state().theta_rad, 1e-12);
  DOUBLES_EQUAL((1.0 - k) * 0.16, e.covariance()(2, 2), 1e-12);
  DOUBLES_EQUAL(0.09 / 0.17, o.mahalanobis_sq, 1e-12);
  DOUBLES_EQUAL(2.0, e.state().x_m, 0.0);
  DOUBLES_EQUAL(1.0, e.state().y_m, 0.0);
  LONGS_EQUAL(1, e.counters().landmarks_used);
}

TEST(EstimatorHeading, APositionCorrelatedWithTheHeadingMovesWithIt) {
  // GIVEN a filter unsure of its heading that drove forward, so that its position error is
  // correlated with its heading error
  Estimator e;
  CHECK(e.configure(test::filter_config_at(geometry::Pose2{1.0, 1.0, 0.4}, 0.05, 0.2)));
  for (int i = 0; i < 5; ++i) {
    e.propagate(2.0, 2.0);
  }
  const Matrix3 p = e.covariance();
  const Vector3 x(e.state().x_m, e.state().y_m, e.state().theta_rad);
  CHECK(std::fabs(p(0, 2)) > 1e-3);
  CHECK(std::fabs(p(1, 2)) > 1e-3);
  // WHEN it sees the heading 0.2 rad right of its own, with sigma 0.05 rad
  const HeadingSighting seen{x(2) - 0.2, 0.05, 10.83};
  CHECK(e.update_heading(seen).status == VisionStatus::kUsed);
  // THEN the whole state moves by the gain P h^T / (h P h^T + r) times the innovation, and the
  // covariance shrinks to P - K h P (with the Joseph form's r K K^T, it is the same)
  const double s = p(2, 2) + 0.05 * 0.05;
  const Vector3 k = p.col(2) / s;
  const Vector3 expected = x + k * (-0.2);
  DOUBLES_EQUAL(expected(0), e.state().x_m, 1e-12);
  DOUBLES_EQUAL(expected(1), e.state().y_m, 1e-12);
  DOUBLES_EQUAL(expected(2), e.state().theta_rad, 1e-12);
  const Matrix3 shrunk = p - k * p.row(2);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      DOUBLES_EQUAL(shrunk(r, c), e.covariance()(r, c), 1e-12);
    }
  }
}

TEST(EstimatorHeading, TheInnovationIsWrappedAcrossPi) {
  // GIVEN a filter heading 3.1 rad and a sighting of -3.1 rad (0.083 rad further on)
  Estimator e;
  CHECK(e.configure(test::filter_config_at(geometry::Pose2{0.0, 0.0, 3.1}, 0.1, 0.2)));
  CHECK(e.update_heading(HeadingSighting{-3.1, 0.01, 10.83}).status == VisionStatus::kUsed);
  // THEN theta turns through pi to the sighting, not the long way round
  DOUBLES_EQUAL(-3.1, e.state().theta_rad, 0.002);
}

TEST(EstimatorHeading, AFarHeadingIsGatedAndBadInputIsRefused) {
  Estimator e;
  CHECK(e.configure(test::filter_config_at(geometry::Pose2{0.0, 0.0, 0.0}, 0.1, 0.02)));
  // GIVEN a sighting 0.5 rad off a filter sure to 0.02 rad  THEN it is rejected, nothing changes
  CHECK(e.update_heading(HeadingSighting{0.5, 0.05, 10.83}).status == VisionStatus::kRejected);
  DOUBLES_EQUAL(0.0, e.state().theta_rad, 0.0);
  LONGS_EQUAL(1, e.counters().landmarks_rejected);
  // AND a sigma that is not positive or a heading that is not finite is invalid
  CHECK(e.update_heading(HeadingSighting{0.0, 0.0, 10.83}).status == VisionStatus::kInvalidInput);
  CHECK(e.update_heading(HeadingSighting{NAN, 0.05, 10.83}).status == VisionStatus::kInvalidInput);
  LONGS_EQUAL(2, e.counters().landmarks_invalid);
}

TEST(EstimatorHeading, InflatingLetsALostFilterTakeWhatItsGateRefused) {
  // GIVEN a filter sure of a heading 0.5 rad off
  Estimator e;
  CHECK(e.configure(test::filter_config_at(geometry::Pose2{1.0, 2.0, 0.5}, 0.1, 0.02)));
  const HeadingSighting wall{0.0, 0.05, 10.83};
  CHECK(e.update_heading(wall).status == VisionStatus::kRejected);
  // AND, having driven, its position correlated with its heading
  for (int i = 0; i < 5; ++i) {
    e.propagate(2.0, 2.0);
  }
  // WHEN it declares itself lost: 1 m^2 more variance in X and in Y, 0.25 rad^2 in heading
  const Matrix3 before = e.covariance();
  CHECK(std::fabs(before(0, 2)) > 1e-5);
  CHECK(e.inflate(Vector3(1.0, 1.0, 0.25)));
  // THEN its estimate stays and its covariance grows by exactly that
  DOUBLES_EQUAL(0.5, e.state().theta_rad, 0.0);
  DOUBLES_EQUAL(before(0, 0) + 1.0, e.covariance()(0, 0), 1e-15);
  DOUBLES_EQUAL(before(1, 1) + 1.0, e.covariance()(1, 1), 1e-15);
  DOUBLES_EQUAL(before(2, 2) + 0.25, e.covariance()(2, 2), 1e-15);
  DOUBLES_EQUAL(before(0, 1), e.covariance()(0, 1), 0.0);
  DOUBLES_EQUAL(before(0, 2), e.covariance()(0, 2), 0.0);
  DOUBLES_EQUAL(before(1, 2), e.covariance()(1, 2), 0.0);
  // AND the same sighting now passes and takes the heading most of the way
  CHECK(e.update_heading(wall).status == VisionStatus::kUsed);
  CHECK(std::fabs(e.state().theta_rad) < 0.01);
  // AND a variance that is negative or not finite is refused, changing nothing
  const Matrix3 kept = e.covariance();
  CHECK_FALSE(e.inflate(Vector3(-1.0, 0.0, 0.0)));
  CHECK_FALSE(e.inflate(Vector3(0.0, INFINITY, 0.0)));
  CHECK(e.covariance() == kept);
}
