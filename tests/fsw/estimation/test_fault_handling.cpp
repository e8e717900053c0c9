// The filter under faults: a computation that would leave a NaN or infinity is undone and
// counted, and a step with unmeasured wheel rotation widens the covariance by what is unknown.
#include <cmath>
#include <limits>

#include "fsw/estimation/estimator.hpp"
#include "fsw/events/events.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::estimation;

TEST_GROUP(EstimatorFaults) {
  Estimator filter;
  void setup() override {
    events::log().clear();
    FilterConfig c = default_filter_config();
    c.initial_pose = geometry::Pose2{1.0, 2.0, 0.0};
    CHECK(filter.configure(c));
  }
};

TEST(EstimatorFaults, AnOverflowingCovarianceIsUndoneAndCounted) {
  // GIVEN a covariance whose entries sum to near the largest double (the finiteness check sums)
  const double huge = 0.3 * std::numeric_limits<double>::max();
  CHECK(filter.inflate(Vector3(huge, huge, huge)));
  const Matrix3 before = filter.covariance();
  // WHEN it would overflow to infinity THEN nothing changes, and the fault is counted and raised
  CHECK_FALSE(filter.inflate(Vector3(huge, huge, huge)));
  CHECK(filter.finite());
  CHECK(filter.covariance() == before);
  LONGS_EQUAL(1, filter.counters().non_finite);
  LONGS_EQUAL(1, static_cast<long>(events::log().count_of(kEventNonFinite)));
  // AND a propagation that overflows falls back to the vision reference: finite, counted
  filter.propagate(3.0, 3.0);
  CHECK(filter.finite());
  DOUBLES_EQUAL(filter.vision_reference().x_m, filter.state().x_m, 0.0);
  DOUBLES_EQUAL(filter.vision_reference().y_m, filter.state().y_m, 0.0);
  LONGS_EQUAL(2, filter.counters().non_finite);
}

TEST(EstimatorFaults, UnmeasuredWheelRotationWidensTheCovarianceThroughTheJacobian) {
  // GIVEN heading 0, R, B of the default rover and side deviations 0.3 and 0.1 rad
  const FilterConfig& c = filter.config();
  const Matrix3 before = filter.covariance();
  CHECK(filter.add_wheel_uncertainty(0.3, 0.1));
  const Matrix3 added = filter.covariance() - before;
  // THEN along the heading each side adds (R/2)^2 sd^2, across it nothing, and the heading
  // (R/2B)^2 sd^2, with the cross term (R/2)(R/2B)(sd_r^2 - sd_l^2)
  const double half_r = 0.5 * c.wheel_radius_m;
  const double turn = half_r / c.half_base_m;
  DOUBLES_EQUAL(half_r * half_r * (0.09 + 0.01), added(0, 0), 1e-15);
  DOUBLES_EQUAL(0.0, added(1, 1), 1e-15);
  DOUBLES_EQUAL(turn * turn * (0.09 + 0.01), added(2, 2), 1e-15);
  DOUBLES_EQUAL(half_r * turn * (0.01 - 0.09), added(0, 2), 1e-15);
  DOUBLES_EQUAL(added(0, 2), added(2, 0), 0.0);
  LONGS_EQUAL(1, filter.counters().wheel_uncertainties);
  // AND a deviation that is negative or not finite changes nothing
  const Matrix3 now = filter.covariance();
  CHECK_FALSE(filter.add_wheel_uncertainty(-0.1, 0.0));
  CHECK_FALSE(filter.add_wheel_uncertainty(0.0, std::numeric_limits<double>::quiet_NaN()));
  CHECK(filter.covariance() == now);
}
