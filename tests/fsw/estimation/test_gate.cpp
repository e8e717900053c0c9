#include <cmath>

#include "fsw/estimation/estimator.hpp"
#include "fsw/events/events.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::estimation;

namespace {

// A filter whose innovation covariance S is diagonal and known: P0 = 0, reference at the origin
// heading 0, then a turn in place (F = 0) so that P = Q psi and S = Q psi + R.
struct Fixture {
  Estimator e;
  Vector3 sigma;  // sqrt(diag S)
  Vector3 predicted;
};

void make(Fixture& f, bool gate_enabled) {
  FilterConfig c = default_filter_config();
  c.q_per_psi = Vector3(1e-4, 2e-4, 5e-5);
  c.r_spec = MeasurementNoiseSpec::kVariances;
  c.r_diag = Vector3(4e-4, 1e-4, 1e-4);
  c.gate_enabled = gate_enabled;
  c.gate_chi2 = 11.34;  // chi-square 3 dof, p = 0.01
  CHECK(f.e.configure(c));
  const double psi = 2.0;
  f.e.propagate(-psi, psi);
  f.predicted = f.e.state_vector();
  for (int j = 0; j < 3; ++j) {
    f.sigma(j) = std::sqrt(c.q_per_psi(j) * psi + c.r_diag(j));
  }
}

}  // namespace

TEST_GROUP(EstimatorGate){void setup() override{events::log().clear();
}
}
;

TEST(EstimatorGate, RejectsATenSigmaOutlier) {
  // GIVEN a filter with known S  WHEN the vision motion is 10 sigma off in x
  Fixture f;
  make(f, true);
  const VisionOutcome out = f.e.update_vision({10.0 * f.sigma(kX), 0.0, f.predicted(kTheta)});
  // THEN it is rejected with d^2 = 100, counted and raised, and the state is the prediction
  CHECK(out.status == VisionStatus::kRejected);
  DOUBLES_EQUAL(100.0, out.mahalanobis_sq, 1e-9);
  LONGS_EQUAL(1, f.e.counters().vision_rejected);
  LONGS_EQUAL(1, f.e.counters().rejections_in_a_row);
  LONGS_EQUAL(1, events::log().count_of(kEventVisionRejected));
  LONGS_EQUAL(100000, events::log().at(0).arg0);  // d^2 x 1000
  LONGS_EQUAL(1, events::log().at(0).arg1);
  CHECK(f.predicted == f.e.state_vector());
  // AND a 10-sigma heading outlier likewise
  const VisionOutcome turn =
      f.e.update_vision({0.0, 0.0, f.predicted(kTheta) - 10.0 * f.sigma(kTheta)});
  CHECK(turn.status == VisionStatus::kRejected);
  DOUBLES_EQUAL(100.0, turn.mahalanobis_sq, 1e-9);
  LONGS_EQUAL(2, f.e.counters().rejections_in_a_row);
}

TEST(EstimatorGate, AcceptsAOneSigmaMotion) {
  // GIVEN the same filter  WHEN the vision motion is 1 sigma off in y
  Fixture f;
  make(f, true);
  const VisionOutcome out = f.e.update_vision({0.0, -f.sigma(kY), f.predicted(kTheta)});
  // THEN it is used with d^2 = 1 and nothing is raised
  CHECK(out.status == VisionStatus::kUsed);
  DOUBLES_EQUAL(1.0, out.mahalanobis_sq, 1e-9);
  LONGS_EQUAL(0, f.e.counters().vision_rejected);
  LONGS_EQUAL(0, events::log().count_of(kEventVisionRejected));
  // AND one sigma on every axis at once (d^2 = 3) is used too
  Fixture g;
  make(g, true);
  const VisionOutcome all =
      g.e.update_vision({g.sigma(kX), g.sigma(kY), g.predicted(kTheta) + g.sigma(kTheta)});
  CHECK(all.status == VisionStatus::kUsed);
  DOUBLES_EQUAL(3.0, all.mahalanobis_sq, 1e-9);
}

TEST(EstimatorGate, UsedUpdateEndsTheRejectionRun) {
  Fixture f;
  make(f, true);
  CHECK(f.e.update_vision({10.0 * f.sigma(kX), 0.0, f.predicted(kTheta)}).status ==
        VisionStatus::kRejected);
  CHECK(f.e.update_vision({0.5 * f.sigma(kX), 0.0, f.predicted(kTheta)}).status ==
        VisionStatus::kUsed);
  LONGS_EQUAL(0, f.e.counters().rejections_in_a_row);
  LONGS_EQUAL(1, f.e.counters().vision_rejected);
}

TEST(EstimatorGate, DisabledGateUsesTheOutlier) {
  // GIVEN the gate disabled  WHEN the 10-sigma outlier arrives  THEN it is used (and pulls the
  // state), with its d^2 still reported
  Fixture f;
  make(f, false);
  const VisionOutcome out = f.e.update_vision({10.0 * f.sigma(kX), 0.0, f.predicted(kTheta)});
  CHECK(out.status == VisionStatus::kUsed);
  DOUBLES_EQUAL(100.0, out.mahalanobis_sq, 1e-9);
  CHECK(f.e.state().x_m > 1.0 * f.sigma(kX));
}
