#include <Eigen/Cholesky>
#include <cmath>
#include <cstdint>

#include "estimation_test_support.hpp"
#include "fsw/estimation/estimator.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::estimation;

namespace {

constexpr double kR = 0.065;
constexpr double kB = 0.20;
constexpr int kRuns = 400;
constexpr int kTruthSlices = 20;  // the truth's slip is injected at the midpoints of 20 slices

struct WheelStep {
  double dl_rad;
  double dr_rad;
};

// 20 cm forward, 10-degree turns, arcs and a reverse, as the navigation sequencer drives.
constexpr double kForwardRad = 0.20 / kR;
constexpr double kTurnRad = 0.17453292519943295 * kB / kR;
constexpr WheelStep kProgram[] = {{kForwardRad, kForwardRad},
                                  {-kTurnRad, kTurnRad},
                                  {kForwardRad, kForwardRad},
                                  {2.5, 3.5},
                                  {kTurnRad, -kTurnRad},
                                  {kForwardRad, kForwardRad},
                                  {-1.5, -1.5},
                                  {3.5, 2.0},
                                  {kForwardRad, kForwardRad},
                                  {-kTurnRad, kTurnRad},
                                  {kForwardRad, kForwardRad},
                                  {1.0, 3.0}};
constexpr int kProgramSteps = sizeof(kProgram) / sizeof(kProgram[0]);
constexpr int kLaps = 2;

// The truth: the rover's wheels turn by what the encoders say, and the ground adds white slip
// of covariance Q per unit psi in the world frame (the model of eq. (8)).
geometry::Pose2 true_step(const geometry::Pose2& start, const WheelStep& s, const Vector3& q,
                          test::Gaussian& g) {
  const bool opposite = s.dl_rad * s.dr_rad < 0.0;
  const double psi = 0.5 * std::fabs(opposite ? s.dr_rad - s.dl_rad : s.dr_rad + s.dl_rad);
  const double slice_psi = psi / kTruthSlices;
  const double dl = s.dl_rad / (2.0 * kTruthSlices);
  const double dr = s.dr_rad / (2.0 * kTruthSlices);
  geometry::Pose2 p = start;
  for (int k = 0; k < kTruthSlices; ++k) {
    p = test::true_motion(p, dl, dr, kR, kB);
    p.x_m += std::sqrt(q(0) * slice_psi) * g();
    p.y_m += std::sqrt(q(1) * slice_psi) * g();
    p.theta_rad += std::sqrt(q(2) * slice_psi) * g();
    p = test::true_motion(p, dl, dr, kR, kB);
  }
  return p;
}

double nees(const Estimator& e, const geometry::Pose2& truth) {
  Vector3 err(e.state().x_m - truth.x_m, e.state().y_m - truth.y_m,
              geometry::wrap_angle_rad(e.state().theta_rad - truth.theta_rad));
  const Eigen::LLT<Matrix3> llt(e.covariance());
  return err.dot(llt.solve(err));
}

// Average NEES at the end of `runs` seeded runs of the program with vision after most steps.
double average_final_nees(UpdateForm form, int runs, std::uint32_t* rejected) {
  FilterConfig c = default_filter_config();
  c.wheel_radius_m = kR;
  c.half_base_m = kB;
  c.q_per_psi = Vector3(1.6e-4, 1.6e-4, 8e-5);
  c.r_spec = MeasurementNoiseSpec::kVariances;
  c.r_diag = Vector3(4e-4, 2e-4, 1e-4);  // registration: forward worse than lateral
  c.p0_diag = Vector3(1e-4, 1e-4, 3e-5);
  c.update_form = form;
  test::Gaussian g(1999);
  double sum = 0.0;
  *rejected = 0;
  for (int run = 0; run < runs; ++run) {
    geometry::Pose2 truth{std::sqrt(c.p0_diag(0)) * g(), std::sqrt(c.p0_diag(1)) * g(),
                          std::sqrt(c.p0_diag(2)) * g()};
    Estimator e;
    CHECK(e.configure(c));
    geometry::Pose2 truth_ref = truth;
    for (int step = 0; step < kLaps * kProgramSteps; ++step) {
      const WheelStep& s = kProgram[step % kProgramSteps];
      truth = true_step(truth, s, c.q_per_psi, g);
      for (int tick = 0; tick < 4; ++tick) {
        e.propagate(0.25 * s.dl_rad, 0.25 * s.dr_rad);
      }
      if (step % 5 == 4) {
        continue;  // no vision this time: the next motion spans two steps
      }
      geometry::Pose2 m = geometry::relative_pose(truth_ref, truth);
      m.x_m += std::sqrt(c.r_diag(0)) * g();
      m.y_m += std::sqrt(c.r_diag(1)) * g();
      m.theta_rad += std::sqrt(c.r_diag(2)) * g();
      const VisionOutcome out = e.update_vision(m);
      if (out.status == VisionStatus::kRejected) {
        ++*rejected;
        e.set_vision_reference();  // what the sequencer does: the current map is the reference
      }
      truth_ref = truth;
    }
    sum += nees(e, truth);
  }
  return sum / runs;
}

}  // namespace

TEST_GROUP(EstimatorConsistency){};

TEST(EstimatorConsistency, AverageNeesIsInsideIts95PercentInterval) {
  // GIVEN 400 seeded runs of 24 motion steps with Gaussian slip (Q per psi) and Gaussian vision
  // noise (R), the filter told the true Q and R
  std::uint32_t rejected = 0;
  const double avg = average_final_nees(UpdateForm::kReferenceCorrelated, kRuns, &rejected);
  // THEN N * average NEES is chi-square with 3N dof: the average lies in its 95 % interval
  const double dof = 3.0 * kRuns;
  const double low = test::chi_square_quantile(0.025, dof) / kRuns;
  const double high = test::chi_square_quantile(0.975, dof) / kRuns;
  CHECK(low > 2.7 && high < 3.3);  // the interval for 400 runs
  CHECK_TEXT(avg > low && avg < high, "average NEES outside its 95 % interval");
  // AND the gate (p = 0.001) rejected about as many consistent motions as it should (of 7600)
  CHECK(rejected < 30);
}

TEST(EstimatorConsistency, PaperFormIsOverconfidentOverManyUpdates) {
  // GIVEN 100 of the same runs with the paper's update (reference taken as exact)
  const int runs = 100;
  std::uint32_t rejected = 0;
  const double avg = average_final_nees(UpdateForm::kPaper, runs, &rejected);
  // THEN its average NEES is far above its 95 % interval: this is why the default form carries
  // the reference's cross-covariance
  const double high = test::chi_square_quantile(0.975, 3.0 * runs) / runs;
  CHECK(avg > 2.0 * high);
}
