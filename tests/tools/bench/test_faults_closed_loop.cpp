// Faults injected in the closed loop (rovernav-bench --faults): each lands in the iteration the
// spec names, the devices show it happened, the flight software's existing responses follow
// (retried acquisitions, a step ended by a motor or encoder fault, a safe mode the operator
// recovers), and the fault table has its rows. The fault protection's detections (fsw/health)
// are checked in test_faults_health.cpp.
#include <cmath>
#include <string>
#include <vector>

#include "fsw/motion/step.hpp"
#include "fsw/navigation/mission.hpp"
#include "tools/bench/trials.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::bench;

namespace {

constexpr std::uint32_t kIterations = 14;
constexpr std::uint8_t kQuickLevelPx = 4;  // the checks here are not of the map's accuracy

TrialResult run_faulty(const std::string& spec_text, std::uint64_t seed = 1) {
  TrialOptions options;
  options.seed = seed;
  options.iterations = kIterations;
  options.level_px = kQuickLevelPx;
  TrialSetup setup = make_trial(Scenario::kReactive, options);
  if (!spec_text.empty()) {
    FaultSpec spec;
    std::string error;
    CHECK_TEXT(parse_fault_spec(spec_text, &spec, &error), error.c_str());
    setup.faults = make_fault_plan(spec, seed, 0, setup.max_iterations);
  }
  TrialResult result;
  std::string error;
  CHECK_TEXT(run_trial(setup, nullptr, &result, &error), error.c_str());
  return result;
}

//! The position of the first event `id` in the event stream, -1 when none.
int first_event(const TrialResult& r, std::uint16_t id) {
  for (std::size_t i = 0; i < r.faults.events.size(); ++i) {
    if (r.faults.events[i].event.id == id) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

//! The position of the navigation's event for `iteration` (raised as its record is made).
int iteration_event(const TrialResult& r, std::uint32_t iteration) {
  for (std::size_t i = 0; i < r.faults.events.size(); ++i) {
    const TrialEvent& e = r.faults.events[i];
    if (e.event.id == navigation::kEventIteration &&
        static_cast<std::uint32_t>(e.event.arg0) + e.iteration_offset == iteration) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace

TEST_GROUP(BenchFaultsClosedLoop){};

TEST(BenchFaultsClosedLoop, EachFaultLandsInItsIterationAndTheTableHasItsRow) {
  // GIVEN a reactive roam with a camera timeout before iteration 2, a motor fault before 4 and
  // encoder timeouts before 6
  const TrialResult r = run_faulty("camera_timeout@2,motor_fault@4,encoder_timeout@6");
  // THEN the trial ran to its end, every fault was injected once, in its iteration
  LONGS_EQUAL(kIterations, r.records.size());
  LONGS_EQUAL(3, r.faults.rows.size());
  LONGS_EQUAL(0, r.faults.not_injected);
  CHECK(r.faults.rows[0].kind == FaultKind::kCameraTimeout);
  LONGS_EQUAL(2, r.faults.rows[0].injected_iteration);
  CHECK(r.faults.rows[1].kind == FaultKind::kMotorFault);
  LONGS_EQUAL(4, r.faults.rows[1].injected_iteration);
  CHECK(r.faults.rows[2].kind == FaultKind::kEncoderTimeout);
  LONGS_EQUAL(6, r.faults.rows[2].injected_iteration);
  for (std::size_t i = 1; i < r.faults.rows.size(); ++i) {
    CHECK(r.faults.rows[i].injected_time_s > r.faults.rows[i - 1].injected_time_s);
  }
  // AND the grabber timed out twice, both in iteration 2: one acquisition per iteration and two
  // more there, where the sequencer retried (config::kCameraAttemptsPerIteration is 3), so that
  // its vision still worked
  LONGS_EQUAL(2, r.faults.camera_timeouts);
  LONGS_EQUAL(r.records.size() + 2U, r.faults.camera_attempts);
  CHECK(r.records[2].vision.rfind("failed", 0) != 0);
  // AND the motors refused one command, in iteration 4's step: the motion component's motor
  // fault event comes after iteration 4's record and before iteration 5's
  LONGS_EQUAL(1, r.faults.motor_faults);
  const int motor = first_event(r, motion::kEventMotorFault);
  CHECK(motor > iteration_event(r, 4));
  CHECK(motor < iteration_event(r, 5));
  // AND the encoders timed out in iteration 6's step, ending it (and no other)
  CHECK(r.faults.encoder_timeouts >= 1U);
  const int encoder = first_event(r, motion::kEventEncoderFault);
  CHECK(encoder > iteration_event(r, 6));
  CHECK(encoder < iteration_event(r, 7));
  // AND the operator kept the link alive (a no_op every 10 s of a trial of more than 10 s)
  CHECK(r.sim_time_s > 10.0);
  CHECK(r.faults.keep_alives >= 1U);
  CHECK(r.faults.keep_alives <= static_cast<std::uint32_t>(r.sim_time_s / kKeepAliveS));
  // AND the summary counts what was injected; detection is fsw/health's (not asserted here)
  LONGS_EQUAL(3, r.faults.summary.faults_injected);
  // AND the motor fault's safe mode (fsw/health's table) was recovered by the operator: the
  // trial went on to its end, its iterations numbered on across the new mission
  CHECK(r.faults.safe_mode_entries >= 1U);
  LONGS_EQUAL(r.faults.safe_mode_entries, r.faults.recoveries);
  CHECK(r.faults.recovery_error.empty());
  for (std::size_t i = 0; i < r.records.size(); ++i) {
    LONGS_EQUAL(i, r.records[i].iteration);
  }
}

TEST(BenchFaultsClosedLoop, StuckAndStalledSidesAndASlideLandInTheirSteps) {
  // GIVEN stuck encoders before iteration 2, a stall before 4 and a slide before 6
  const TrialResult r = run_faulty("encoder_stuck@2,wheel_stall@4,slide@6");
  const TrialResult clean = run_faulty("");
  // THEN each was injected in its iteration
  LONGS_EQUAL(3, r.faults.rows.size());
  LONGS_EQUAL(2, r.faults.rows[0].injected_iteration);
  LONGS_EQUAL(4, r.faults.rows[1].injected_iteration);
  LONGS_EQUAL(6, r.faults.rows[2].injected_iteration);
  // AND until iteration 2 the run is the clean run's; then the truth parts from it
  for (std::uint32_t k = 0; k <= 2; ++k) {
    CHECK(r.records[k].truth.x_m == clean.records[k].truth.x_m);
  }
  CHECK(r.records[3].truth.x_m != clean.records[3].truth.x_m ||
        r.records[3].truth.y_m != clean.records[3].truth.y_m);
  // AND the slide moved the rover sideways as no step does: in the frame of iteration 6's pose
  // the true motion to 7 is 0.25 m to a side (a step drifts a few cm), where the clean run's
  // was not
  const geometry::Pose2 slid = geometry::relative_pose(r.records[6].truth, r.records[7].truth);
  const geometry::Pose2 stepped =
      geometry::relative_pose(clean.records[6].truth, clean.records[7].truth);
  CHECK(std::fabs(slid.y_m) > 0.2);
  CHECK(std::fabs(stepped.y_m) < 0.05);
  // AND no fault, no rows in the clean run (its keep-alives are every trial's)
  CHECK(clean.faults.rows.empty());
  CHECK(clean.faults.keep_alives >= 1U);
}

TEST(BenchFaultsClosedLoop, ALinkSilenceStopsTheKeepAlives) {
  // GIVEN a link silence from iteration 1 (120 s, longer than the 14-iteration trial)
  const TrialResult r = run_faulty("link_silence@1");
  LONGS_EQUAL(1, r.faults.rows.size());
  LONGS_EQUAL(kIterations, r.records.size());
  // THEN the ground sent no keep-alive after it: at most one, at 10 s, if the silence began later
  CHECK(r.faults.rows[0].injected_time_s < kKeepAliveS);
  LONGS_EQUAL(0, r.faults.keep_alives);
}

TEST(BenchFaultsClosedLoop, AnEncoderFaultInjectedAsTheRoverEntersSafeModeIsMasked) {
  // GIVEN every acquisition of iterations 2 to 9 failing (two timeouts, then a blank pair), so
  // that the camera's run of failures puts the rover in safe mode in iteration 9's acquisition,
  // with stuck encoders landing in that iteration and again in 12, after the operator's recovery
  std::string spec;
  for (std::uint32_t k = 2; k <= 9; ++k) {
    spec += "camera_timeout@" + std::to_string(k) + ",blank_frame@" + std::to_string(k) + ",";
  }
  const TrialResult r = run_faulty(spec + "encoder_stuck@9,encoder_stuck@12");
  const FaultRow* standing = nullptr;
  const FaultRow* driving = nullptr;
  for (const FaultRow& row : r.faults.rows) {
    if (row.kind == FaultKind::kEncoderStuck) {
      (row.injected_iteration == 9 ? standing : driving) = &row;
    }
    // the camera's rows all met their acquisitions
    CHECK(row.kind == FaultKind::kEncoderStuck || !row.masked);
  }
  CHECK(standing != nullptr);
  CHECK(driving != nullptr);
  LONGS_EQUAL(12, driving->injected_iteration);
  // THEN the rover entered safe mode in iteration 9 and the operator recovered it
  LONGS_EQUAL(1, r.faults.safe_mode_entries);
  LONGS_EQUAL(1, r.faults.recoveries);
  const int safe = first_event(r, kEventSafeModeEntered);
  CHECK(safe >= 0);
  const TrialEvent& entered = r.faults.events[static_cast<std::size_t>(safe)];
  LONGS_EQUAL(9, static_cast<std::uint32_t>(entered.event.arg1) + entered.iteration_offset);
  // AND the stuck encoders of 9 met no step before the recovered mission's acquisition cleared
  // them: masked, and undetected
  CHECK(standing->masked);
  CHECK_FALSE(standing->detected);
  // AND those of 12 met their step: detected there, not masked
  CHECK_FALSE(driving->masked);
  CHECK(driving->detected);
  LONGS_EQUAL(12, driving->detected_iteration);
  LONGS_EQUAL(1, r.faults.summary.faults_masked);
}

TEST(BenchFaultsClosedLoop, AnEncoderFaultStillArmedAtTheTrialsEndWithNoStepIsMasked) {
  // GIVEN stuck encoders before iteration 3 and encoder timeouts before the last, 13, whose
  // mission ends without a step
  const TrialResult r = run_faulty("encoder_stuck@3,encoder_timeout@13");
  LONGS_EQUAL(2, r.faults.rows.size());
  LONGS_EQUAL(13, r.faults.rows[1].injected_iteration);
  // THEN the timeouts, armed when the trial ended, are masked; the stuck encoders met a step
  CHECK_FALSE(r.faults.rows[0].masked);
  CHECK(r.faults.rows[0].detected);
  CHECK(r.faults.rows[1].masked);
  CHECK_FALSE(r.faults.rows[1].detected);
  LONGS_EQUAL(1, r.faults.summary.faults_masked);
}
