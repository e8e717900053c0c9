#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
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

constexpr double kR = 0.065;
constexpr double kB = 0.20;

struct WheelStep {
  double dl_rad;
  double dr_rad;
};

// A drive with every kind of motion: straight, both turns in place, arcs, backwards.
constexpr WheelStep kDrive[] = {{3.0, 3.0},  {-0.5, 0.5}, {2.0, 3.5},   {3.0, 3.0},
                                {0.7, -0.7}, {4.0, 2.5},  {-1.5, -1.5}, {0.0, 2.0},
                                {3.0, 3.0},  {-0.9, 0.9}, {2.5, 2.5},   {1.0, 0.2}};

FilterConfig test_config() {
  FilterConfig c = default_filter_config();
  c.wheel_radius_m = kR;
  c.half_base_m = kB;
  c.initial_pose = geometry::Pose2{2.0, -1.0, 0.4};
  return c;
}

bool symmetric_positive_definite(const Matrix3& p) {
  if (p != p.transpose()) {
    return false;
  }
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(p);
  return eig.info() == Eigen::Success && eig.eigenvalues().minCoeff() > 0.0;
}

}  // namespace

TEST_GROUP(EstimatorUpdate){void setup() override{events::log().clear();
}
}
;

TEST(EstimatorUpdate, ZeroNoiseFusionReproducesTheTruth) {
  // GIVEN exact wheel rotations and exact vision motions of a drive with every kind of motion,
  // the vision motion after most steps and sometimes after two
  for (UpdateForm form : {UpdateForm::kReferenceCorrelated, UpdateForm::kPaper}) {
    FilterConfig c = test_config();
    c.update_form = form;
    Estimator e;
    CHECK(e.configure(c));
    geometry::Pose2 truth = c.initial_pose;
    geometry::Pose2 truth_ref = truth;
    int i = 0;
    for (const WheelStep& s : kDrive) {
      truth = test::true_motion(truth, s.dl_rad, s.dr_rad, kR, kB);
      e.propagate(0.5 * s.dl_rad, 0.5 * s.dr_rad);  // two ticks
      e.propagate(0.5 * s.dl_rad, 0.5 * s.dr_rad);
      if (++i % 3 != 0) {
        // WHEN the vision motion since the reference is fused
        const VisionOutcome out = e.update_vision(geometry::relative_pose(truth_ref, truth));
        truth_ref = truth;
        // THEN it agrees with the prediction and is used
        CHECK(out.status == VisionStatus::kUsed);
        CHECK(out.mahalanobis_sq < 1e-12);
      }
    }
    // THEN the filtered state is the truth, and so is dead reckoning
    DOUBLES_EQUAL(truth.x_m, e.state().x_m, 1e-10);
    DOUBLES_EQUAL(truth.y_m, e.state().y_m, 1e-10);
    DOUBLES_EQUAL(truth.theta_rad, e.state().theta_rad, 1e-10);
    DOUBLES_EQUAL(truth.x_m, e.dead_reckoning().x_m, 1e-10);
    LONGS_EQUAL(8, e.counters().vision_used);
  }
}

TEST(EstimatorUpdate, ExactVisionCorrectsSlippingWheels) {
  // GIVEN wheels that report 15 % more rotation than the rover makes (slip), exact vision, and
  // gains that trust vision far more than the wheels (G = 0.05)
  FilterConfig c = test_config();
  c.gains = Vector3(0.05, 0.05, 0.05);
  c.gate_enabled = false;  // 15 % slip is far outside the default Q: the gate would refuse it
  Estimator e;
  CHECK(e.configure(c));
  geometry::Pose2 truth = c.initial_pose;
  geometry::Pose2 truth_ref = truth;
  for (int lap = 0; lap < 3; ++lap) {
    for (const WheelStep& s : kDrive) {
      truth = test::true_motion(truth, s.dl_rad / 1.15, s.dr_rad / 1.15, kR, kB);
      e.propagate(s.dl_rad, s.dr_rad);
      CHECK(e.update_vision(geometry::relative_pose(truth_ref, truth)).status ==
            VisionStatus::kUsed);
      truth_ref = truth;
    }
  }
  // THEN the filter stays on the truth while dead reckoning drifts
  const geometry::Pose2 f = e.state();
  const geometry::Pose2 dr = e.dead_reckoning();
  const double filter_error_m = std::hypot(f.x_m - truth.x_m, f.y_m - truth.y_m);
  const double dr_error_m = std::hypot(dr.x_m - truth.x_m, dr.y_m - truth.y_m);
  CHECK(filter_error_m < 0.01);
  CHECK(dr_error_m > 0.3);
  DOUBLES_EQUAL(0.0, geometry::wrap_angle_rad(f.theta_rad - truth.theta_rad), 1e-3);
}

TEST(EstimatorUpdate, GainIsPsiOverPsiPlusGSquared) {
  // GIVEN P0 = 0 and a turn in place of psi (F = 0, so P = Q psi) from a reference heading 0
  FilterConfig c = test_config();
  c.initial_pose = geometry::Pose2{0.0, 0.0, 0.0};
  c.gains = Vector3(1.0, 2.0, 0.5);
  c.gate_enabled = false;
  Estimator e;
  CHECK(e.configure(c));
  const double psi = 1.5;
  e.propagate(-psi, psi);
  const Vector3 before = e.state_vector();
  const Matrix3 p_before = e.covariance();
  // WHEN a vision motion is fused
  const geometry::Pose2 m{0.1, -0.05, before(kTheta) + 0.02};
  CHECK(e.update_vision(m).status == VisionStatus::kUsed);
  // THEN eqs. (15)-(16) with H = I: per axis K = Q psi / (Q psi + G^2 Q) = psi / (psi + G^2)
  const Vector3 z(m.x_m, m.y_m, m.theta_rad);
  for (int j = 0; j < 3; ++j) {
    const double k = psi / (psi + c.gains(j) * c.gains(j));
    DOUBLES_EQUAL(before(j) + k * (z(j) - before(j)), e.state_vector()(j), 1e-12);
    // eq. (17): P = (I - K) P
    DOUBLES_EQUAL((1.0 - k) * p_before(j, j), e.covariance()(j, j), 1e-15);
  }
  DOUBLES_EQUAL(0.0, e.covariance()(0, 1), 1e-18);
}

TEST(EstimatorUpdate, AnUpdateNeverIncreasesTheTrace) {
  // GIVEN seeded random noise levels, initial covariances, motions and vision motions
  test::Gaussian g(20240501);
  int updates = 0;
  for (int trial = 0; trial < 60; ++trial) {
    FilterConfig c = test_config();
    c.update_form = (trial % 2 == 0) ? UpdateForm::kReferenceCorrelated : UpdateForm::kPaper;
    c.q_per_psi = Vector3(1e-4 * std::exp(g()), 1e-4 * std::exp(g()), 1e-4 * std::exp(g()));
    c.r_spec = MeasurementNoiseSpec::kVariances;
    c.r_diag =
        Vector3(1e-3 * std::exp(2.0 * g()), 1e-3 * std::exp(2.0 * g()), 1e-3 * std::exp(2.0 * g()));
    c.p0_diag = Vector3(1e-3 * std::exp(g()), 0.0, 1e-4 * std::exp(g()));
    c.gate_enabled = false;
    Estimator e;
    CHECK(e.configure(c));
    geometry::Pose2 truth = c.initial_pose;
    geometry::Pose2 truth_ref = truth;
    for (int k = 0; k < 6; ++k) {
      const double dl = 3.0 * g();
      const double dr = 3.0 * g();
      truth = test::true_motion(truth, dl, dr, kR, kB);
      e.propagate(dl, dr);
      geometry::Pose2 m = geometry::relative_pose(truth_ref, truth);
      m.x_m += 0.05 * g();
      m.y_m += 0.05 * g();
      m.theta_rad += 0.05 * g();
      const double trace_before = e.covariance().trace();
      // WHEN it is fused
      CHECK(e.update_vision(m).status == VisionStatus::kUsed);
      ++updates;
      truth_ref = truth;
      // THEN trace(P) did not grow and P is still symmetric positive definite
      CHECK(e.covariance().trace() <= trace_before * (1.0 + 1e-12));
      CHECK(symmetric_positive_definite(e.covariance()));
    }
  }
  LONGS_EQUAL(360, updates);
}

TEST(EstimatorUpdate, PaperFormEqualsCorrelatedFormUntilTheReferenceIsUncertain) {
  // GIVEN both update forms from an exactly known start (P0 = 0)
  FilterConfig c = test_config();
  Estimator correlated, paper;
  CHECK(correlated.configure(c));
  c.update_form = UpdateForm::kPaper;
  CHECK(paper.configure(c));
  const geometry::Pose2 m{0.2, 0.01, 0.05};
  for (Estimator* e : {&correlated, &paper}) {
    e->propagate(3.0, 3.2);
    CHECK(e->update_vision(m).status == VisionStatus::kUsed);
  }
  // THEN the first update is the same in both
  CHECK((correlated.state_vector() - paper.state_vector()).cwiseAbs().maxCoeff() < 1e-15);
  CHECK((correlated.covariance() - paper.covariance()).cwiseAbs().maxCoeff() < 1e-15);
  // WHEN a second motion is fused from the now uncertain reference
  for (Estimator* e : {&correlated, &paper}) {
    e->propagate(3.0, 3.2);
    CHECK(e->update_vision(m).status == VisionStatus::kUsed);
  }
  // THEN the paper's form claims less uncertainty than it has: a relative measurement cannot
  // remove the reference's error, which the correlated form keeps
  CHECK(paper.covariance().trace() < 0.8 * correlated.covariance().trace());
  CHECK(correlated.covariance()(0, 0) > c.p0_diag(0));
}

TEST(EstimatorUpdate, ReferenceFollowsTheContract) {
  FilterConfig c = test_config();
  Estimator e;
  CHECK(e.configure(c));
  // GIVEN the initial pose as reference  WHEN a motion is used  THEN the reference is the state
  e.propagate(3.0, 3.0);
  CHECK(e.update_vision(geometry::Pose2{0.2, 0.0, 0.0}).status == VisionStatus::kUsed);
  DOUBLES_EQUAL(e.state().x_m, e.vision_reference().x_m, 0.0);
  DOUBLES_EQUAL(e.state().theta_rad, e.vision_reference().theta_rad, 0.0);
  const geometry::Pose2 ref = e.vision_reference();
  // WHEN the next motion is rejected  THEN state and reference are unchanged
  e.propagate(3.0, 3.0);
  const geometry::Pose2 predicted = e.state();
  const VisionOutcome out = e.update_vision(geometry::Pose2{2.0, 1.0, 0.5});
  CHECK(out.status == VisionStatus::kRejected);
  DOUBLES_EQUAL(predicted.x_m, e.state().x_m, 0.0);
  DOUBLES_EQUAL(ref.x_m, e.vision_reference().x_m, 0.0);
  // WHEN the sequencer starts a new reference map here  THEN the reference is the current state
  e.set_vision_reference();
  DOUBLES_EQUAL(predicted.x_m, e.vision_reference().x_m, 0.0);
  LONGS_EQUAL(1, e.counters().reference_resets);
  // AND the next motion is measured from it: an exact one agrees with the prediction
  e.propagate(-0.6, 0.6);
  const geometry::Pose2 now = e.state();
  const VisionOutcome next = e.update_vision(geometry::relative_pose(predicted, now));
  CHECK(next.status == VisionStatus::kUsed);
  CHECK(next.mahalanobis_sq < 1e-20);
  DOUBLES_EQUAL(now.x_m, e.state().x_m, 1e-15);
}

TEST(EstimatorUpdate, InvalidVisionMotionChangesNothing) {
  // GIVEN a configured filter  WHEN the vision motion is not finite
  Estimator e;
  CHECK(e.configure(test_config()));
  e.propagate(3.0, 3.0);
  const Matrix3 p = e.covariance();
  const VisionOutcome out =
      e.update_vision(geometry::Pose2{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0});
  // THEN it is refused as invalid, counted and raised, and the filter is unchanged
  CHECK(out.status == VisionStatus::kInvalidInput);
  CHECK(p == e.covariance());
  LONGS_EQUAL(1, e.counters().vision_invalid);
  LONGS_EQUAL(0, e.counters().vision_used);
  LONGS_EQUAL(1, events::log().count_of(kEventBadVisionInput));
}

TEST(EstimatorUpdate, NoiseScaleMultipliesR) {
  // GIVEN two filters after the same drive, one with R and one with 4 R
  FilterConfig c = test_config();
  c.r_spec = MeasurementNoiseSpec::kVariances;
  c.r_diag = Vector3(1e-3, 2e-3, 5e-4);
  FilterConfig c4 = c;
  c4.r_diag = 4.0 * c.r_diag;
  Estimator e;
  Estimator e4;
  CHECK(e.configure(c));
  CHECK(e4.configure(c4));
  e.propagate(3.0, 3.0);
  e4.propagate(3.0, 3.0);
  // WHEN the first fuses a motion with noise_scale 4 and the second the same motion unscaled
  const geometry::Pose2 motion{0.12, 0.01, 0.02};
  CHECK(e.update_vision(motion, 4.0).status == VisionStatus::kUsed);
  CHECK(e4.update_vision(motion).status == VisionStatus::kUsed);
  // THEN both end in the same state and covariance
  DOUBLES_EQUAL(e4.state().x_m, e.state().x_m, 1e-15);
  DOUBLES_EQUAL(e4.state().y_m, e.state().y_m, 1e-15);
  DOUBLES_EQUAL(e4.state().theta_rad, e.state().theta_rad, 1e-15);
  CHECK((e4.covariance() - e.covariance()).cwiseAbs().maxCoeff() < 1e-18);
  // AND a scale that is not positive and finite is refused as invalid input
  const Matrix3 p = e.covariance();
  CHECK(e.update_vision(motion, 0.0).status == VisionStatus::kInvalidInput);
  CHECK(e.update_vision(motion, std::numeric_limits<double>::infinity()).status ==
        VisionStatus::kInvalidInput);
  CHECK(p == e.covariance());
  LONGS_EQUAL(2, e.counters().vision_invalid);
}
