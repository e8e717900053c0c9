// The fault protection's detections of injected faults in the closed loop (fsw/health raises
// 0x0C01 safe mode entered, 0x0C02 fault detected, 0x0C03 safe mode left, arg0 the fault id).
// Each case injects one kind and checks that the fault table (tools/bench/faults.hpp) saw it
// detected under its ids, within kMaxLatencyIterations, and that the trial went on to its end.
#include <string>

#include "tools/bench/trials.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::bench;

namespace {

constexpr std::uint32_t kIterations = 10;
constexpr std::uint8_t kQuickLevelPx = 4;
//! A detection is due in the iteration the fault lands in, or the next (the vision of the step
//! after a slide, the acquisition after a timed-out one).
constexpr std::uint32_t kMaxLatencyIterations = 1;
//! A link silence is detected by time: the trial must outlast the monitor's bound
//! (config::kLinkSilenceBoundTicks, 60 s) after the silence begins; 100 iterations are some 95 s
//! of roaming, and the recovery after the 120 s silence adds the rest.
constexpr std::uint32_t kLinkIterations = 100;

TrialResult run_faulty(const std::string& spec_text, std::uint32_t iterations = kIterations) {
  TrialOptions options;
  options.seed = 1;
  options.iterations = iterations;
  options.level_px = kQuickLevelPx;
  TrialSetup setup = make_trial(Scenario::kReactive, options);
  FaultSpec spec;
  std::string error;
  CHECK_TEXT(parse_fault_spec(spec_text, &spec, &error), error.c_str());
  setup.faults = make_fault_plan(spec, options.seed, 0, setup.max_iterations);
  TrialResult result;
  CHECK_TEXT(run_trial(setup, nullptr, &result, &error), error.c_str());
  return result;
}

void check_detected(const std::string& spec) {
  const TrialResult r = run_faulty(spec);
  CHECK_TEXT(!r.faults.rows.empty(), spec.c_str());
  for (const FaultRow& row : r.faults.rows) {
    CHECK_TEXT(row.detected, spec.c_str());
    CHECK_TEXT(detects(row.kind, row.fault_id_seen), spec.c_str());
    CHECK_TEXT(row.detected_iteration - row.injected_iteration <= kMaxLatencyIterations,
               spec.c_str());
    CHECK_TEXT(!row.response.empty(), spec.c_str());
  }
  // The operator recovers whatever stopped the mission: the trial has all its iterations.
  CHECK_TEXT(r.faults.recovery_error.empty(), r.faults.recovery_error.c_str());
  LONGS_EQUAL(kIterations, r.records.size());
  CHECK_FALSE(r.faults.summary.nan_seen);
}

}  // namespace

TEST_GROUP(BenchFaultsHealth){};

TEST(BenchFaultsHealth, ACameraTimeoutIsDetected) {
  check_detected("camera_timeout@3");
}

TEST(BenchFaultsHealth, BlankAndSaturatedFramesAreDetectedAsBadFrames) {
  check_detected("blank_frame@3,saturated_frame@6");
}

TEST(BenchFaultsHealth, StuckEncodersAreDetected) {
  check_detected("encoder_stuck@3");
}

TEST(BenchFaultsHealth, EncoderTimeoutsAndMotorFaultsAreDetected) {
  check_detected("encoder_timeout@3,motor_fault@6");
}

TEST(BenchFaultsHealth, AWheelStallIsDetected) {
  check_detected("wheel_stall@3");
}

// Not yet: registration starts from the wheels' prediction and converges near it, so a 0.25 m
// slide is measured as a few centimetres and the gate takes it (seed 1, level 4: true dy
// -0.261 m, measured +0.043 m). It needs the capture stage of issue 32; until then the slide
// goes unseen and the filter's error grows by it.
IGNORE_TEST(BenchFaultsHealth, ASlideIsDetectedAsMotionBeyondTheWheelsOrDivergence) {
  check_detected("slide@3");
}

TEST(BenchFaultsHealth, ALinkSilenceIsDetectedAndTheOperatorRecovers) {
  const TrialResult r = run_faulty("link_silence@2", kLinkIterations);
  LONGS_EQUAL(1, r.faults.rows.size());
  CHECK(r.faults.rows[0].detected);
  LONGS_EQUAL(static_cast<int>(FaultId::kLinkSilent), r.faults.rows[0].fault_id_seen);
  // AND when the monitor stopped the mission, the operator recovered it after the silence
  CHECK(r.faults.recovery_error.empty());
  LONGS_EQUAL(kLinkIterations, r.records.size());
}

TEST(BenchFaultsHealth, NoFaultNoReportAndNoUnreportedLoss) {
  // A clean trial with the operator on (a spec whose one fault lands after the trial): the fault
  // protection reports nothing, and the filter's error never leaves 3 sigma unreported.
  const TrialResult r = run_faulty("slide@500");
  LONGS_EQUAL(0, r.faults.rows.size());
  LONGS_EQUAL(0, r.faults.safe_mode_entries);
  LONGS_EQUAL(0, r.faults.summary.unreported_3sigma_iterations);
}
