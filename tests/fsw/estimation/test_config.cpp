#include <cmath>
#include <limits>

#include "fsw/estimation/estimator.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::estimation;

TEST_GROUP(EstimatorConfig){};

TEST(EstimatorConfig, DefaultsAreAcceptedAndStartAtThePose) {
  // GIVEN the defaults with a start pose  WHEN configured  THEN the state, dead reckoning and
  // reference are that pose, P = P0 and the counters are zero
  FilterConfig c = default_filter_config();
  c.initial_pose = geometry::Pose2{1.0, -2.0, 3.0 * geometry::kPi};
  c.p0_diag = Vector3(0.01, 0.02, 0.03);
  Estimator e;
  CHECK_FALSE(e.configured());
  CHECK(e.configure(c));
  CHECK(e.configured());
  DOUBLES_EQUAL(1.0, e.state().x_m, 0.0);
  DOUBLES_EQUAL(-2.0, e.state().y_m, 0.0);
  DOUBLES_EQUAL(-geometry::kPi, e.state().theta_rad, 1e-12);  // wrapped
  DOUBLES_EQUAL(1.0, e.dead_reckoning().x_m, 0.0);
  DOUBLES_EQUAL(1.0, e.vision_reference().x_m, 0.0);
  DOUBLES_EQUAL(0.02, e.covariance()(1, 1), 0.0);
  DOUBLES_EQUAL(0.0, e.covariance()(0, 1), 0.0);
  LONGS_EQUAL(0, e.counters().propagations);
}

TEST(EstimatorConfig, GainsDefineRFromQ) {
  // GIVEN Q and gains G  THEN R_jj = G_j^2 Q_jj (section 3.2)
  FilterConfig c = default_filter_config();
  c.q_per_psi = Vector3(1e-4, 2e-4, 5e-5);
  c.r_spec = MeasurementNoiseSpec::kGains;
  c.gains = Vector3(1.9, 5.0, 1.2);
  Estimator e;
  CHECK(e.configure(c));
  DOUBLES_EQUAL(1.9 * 1.9 * 1e-4, e.measurement_noise()(0), 1e-18);
  DOUBLES_EQUAL(25.0 * 2e-4, e.measurement_noise()(1), 1e-18);
  DOUBLES_EQUAL(1.44 * 5e-5, e.measurement_noise()(2), 1e-18);
  // WHEN R is given directly THEN it is used as is
  c.r_spec = MeasurementNoiseSpec::kVariances;
  c.r_diag = Vector3(1e-3, 2e-3, 3e-3);
  CHECK(e.configure(c));
  DOUBLES_EQUAL(2e-3, e.measurement_noise()(1), 0.0);
}

TEST(EstimatorConfig, RefusesEachBadField) {
  // GIVEN one bad field at a time  THEN check_config names it and configure() refuses it,
  // leaving a configured filter as it was
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const FilterConfig good = default_filter_config();
  Estimator e;
  CHECK(e.configure(good));
  e.propagate(1.0, 1.0);
  const double x_before = e.state().x_m;

  struct Case {
    FilterConfig config;
    ConfigStatus expected;
  };
  Case cases[16] = {};
  int n = 0;
  auto add = [&](ConfigStatus expected) -> FilterConfig& {
    cases[n].config = good;
    cases[n].expected = expected;
    return cases[n++].config;
  };
  add(ConfigStatus::kBadWheelRadius).wheel_radius_m = 0.0;
  add(ConfigStatus::kBadWheelRadius).wheel_radius_m = nan;
  add(ConfigStatus::kBadHalfBase).half_base_m = -0.2;
  add(ConfigStatus::kBadProcessNoise).q_per_psi(1) = -1e-6;
  add(ConfigStatus::kBadProcessNoise).q_per_psi(2) = nan;
  {
    FilterConfig& c = add(ConfigStatus::kBadProcessNoise);  // a negative turn Q, in use
    c.turn_noise_separate = true;
    c.q_turn_per_psi(2) = -1e-6;
  }
  add(ConfigStatus::kBadMeasurementNoise).gains(0) = 0.0;
  {
    FilterConfig& c = add(ConfigStatus::kBadMeasurementNoise);  // gains with a zero Q
    c.q_per_psi(2) = 0.0;
  }
  {
    FilterConfig& c = add(ConfigStatus::kBadMeasurementNoise);  // a negative variance
    c.r_spec = MeasurementNoiseSpec::kVariances;
    c.r_diag = Vector3(1e-3, -1e-3, 1e-3);
  }
  add(ConfigStatus::kBadMeanSlip).drive_slip = 1.0;
  add(ConfigStatus::kBadMeanSlip).turn_slip = -0.1;
  add(ConfigStatus::kBadMeanSlip).veer_rad_per_m = nan;
  add(ConfigStatus::kBadGate).gate_chi2 = 0.0;
  add(ConfigStatus::kBadInitialPose).initial_pose.y_m = nan;
  add(ConfigStatus::kBadInitialCovariance).p0_diag(0) = -1e-9;
  add(ConfigStatus::kBadSubstep).max_substep_psi_rad = 0.0;
  for (int i = 0; i < n; ++i) {
    LONGS_EQUAL(static_cast<int>(cases[i].expected),
                static_cast<int>(check_config(cases[i].config)));
    CHECK_FALSE(e.configure(cases[i].config));
    CHECK(e.configured());
    DOUBLES_EQUAL(x_before, e.state().x_m, 0.0);
  }
  STRCMP_EQUAL("bad wheel radius", config_status_name(ConfigStatus::kBadWheelRadius));
  LONGS_EQUAL(static_cast<int>(ConfigStatus::kOk), static_cast<int>(check_config(good)));
}

TEST(EstimatorConfig, ZeroProcessNoiseIsAllowedWithVariances) {
  // GIVEN Q = 0 (a perfect odometer) and R given as variances  THEN the config is valid
  FilterConfig c = default_filter_config();
  c.q_per_psi = Vector3::Zero();
  c.r_spec = MeasurementNoiseSpec::kVariances;
  c.r_diag = Vector3(1e-4, 1e-4, 1e-4);
  LONGS_EQUAL(static_cast<int>(ConfigStatus::kOk), static_cast<int>(check_config(c)));
}

TEST(EstimatorConfig, SelfCheckPassesAndLeavesTheFilterAtTheOrigin) {
  // GIVEN an unconfigured filter  WHEN the built-in test runs  THEN it passes and leaves the
  // filter configured with the defaults at the origin
  Estimator e;
  CHECK(self_check(e));
  CHECK(e.configured());
  DOUBLES_EQUAL(0.0, e.state().x_m, 0.0);
  LONGS_EQUAL(0, e.counters().vision_used);
}
