// The bench's fault injection without the loop: the --faults SPEC parser, each trial's plan, the
// fault table's matching of the flight software's events, and the fault CSVs.
#include <string>
#include <vector>

#include "tools/bench/faults.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::bench;

namespace {

std::string parse_error(const std::string& spec) {
  FaultSpec parsed;
  std::string error;
  CHECK_FALSE_TEXT(parse_fault_spec(spec, &parsed, &error), spec.c_str());
  CHECK(parsed.empty());
  return error;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TrialRecord record(int iteration, double error_x_m, double p_xx_m2) {
  TrialRecord r;
  r.iteration = iteration;
  r.truth = geometry::Pose2{1.0, 1.0, 0.0};
  r.filter = geometry::Pose2{1.0 + error_x_m, 1.0, 0.0};
  r.dead_reckoned = r.filter;
  r.p_xx_m2 = p_xx_m2;
  r.p_yy_m2 = p_xx_m2;
  r.p_tt_rad2 = 1e-4;
  return r;
}

}  // namespace

TEST_GROUP(BenchFaults){};

TEST(BenchFaults, GoodSpecsParse) {
  FaultSpec spec;
  std::string error;
  CHECK_TEXT(parse_fault_spec("camera_timeout@3,slide:0.25,link_silence@12", &spec, &error),
             error.c_str());
  LONGS_EQUAL(3, spec.items.size());
  CHECK(spec.items[0].kind == FaultKind::kCameraTimeout);
  CHECK(spec.items[0].once);
  LONGS_EQUAL(3, spec.items[0].iteration);
  CHECK(spec.items[1].kind == FaultKind::kSlide);
  CHECK_FALSE(spec.items[1].once);
  DOUBLES_EQUAL(0.25, spec.items[1].rate, 0.0);
  CHECK(spec.items[2].kind == FaultKind::kLinkSilence);
  LONGS_EQUAL(12, spec.items[2].iteration);
  // AND every kind's name parses, and random is every kind at its default rate
  for (std::size_t k = 0; k < kFaultKindCount; ++k) {
    const auto kind = static_cast<FaultKind>(k);
    FaultKind parsed{};
    CHECK(parse_fault_kind(fault_kind_name(kind), &parsed));
    CHECK(parsed == kind);
  }
  CHECK(parse_fault_spec("random", &spec, &error));
  LONGS_EQUAL(kFaultKindCount, spec.items.size());
  for (const FaultItem& item : spec.items) {
    CHECK_FALSE(item.once);
    DOUBLES_EQUAL(fault_kind_info(item.kind).default_rate, item.rate, 0.0);
  }
}

TEST(BenchFaults, BadSpecsNameTheBadItem) {
  CHECK(contains(parse_error("camera_timeout@3,bogus@4"), "'bogus@4'"));
  CHECK(contains(parse_error("camera_timeout@3,bogus@4"), "unknown kind 'bogus'"));
  CHECK(contains(parse_error("slide:1.5"), "'slide:1.5'"));
  CHECK(contains(parse_error("slide:-0.1"), "'slide:-0.1'"));
  CHECK(contains(parse_error("slide:nan"), "'slide:nan'"));
  CHECK(contains(parse_error("motor_fault@0"), "'motor_fault@0'"));
  CHECK(contains(parse_error("motor_fault@x"), "'motor_fault@x'"));
  CHECK(contains(parse_error("motor_fault@-2"), "'motor_fault@-2'"));
  CHECK(contains(parse_error("motor_fault@99999999999"), "'motor_fault@99999999999'"));
  CHECK(contains(parse_error("wheel_stall"), "'wheel_stall'"));
  CHECK(contains(parse_error("slide@2:0.1"), "'slide@2:0.1'"));
  CHECK(contains(parse_error("slide@2,"), "''"));
  CHECK(contains(parse_error("random,slide@2"), "'random'"));
  CHECK(contains(parse_error(""), "''"));
}

TEST(BenchFaults, ThePlanIsSeededPerTrialAndOnceItemsLandOnce) {
  FaultSpec spec;
  std::string error;
  CHECK(parse_fault_spec("random", &spec, &error));
  const FaultPlan a = make_fault_plan(spec, 5, 0, 200);
  const FaultPlan b = make_fault_plan(spec, 5, 0, 200);
  const FaultPlan c = make_fault_plan(spec, 5, 1, 200);
  CHECK(a.active);
  LONGS_EQUAL(a.faults.size(), b.faults.size());
  bool same_as_other_trial = a.faults.size() == c.faults.size();
  for (std::size_t i = 0; i < a.faults.size(); ++i) {
    CHECK(a.faults[i].kind == b.faults[i].kind);
    LONGS_EQUAL(a.faults[i].iteration, b.faults[i].iteration);
    CHECK(a.faults[i].side == b.faults[i].side);
    same_as_other_trial = same_as_other_trial && i < c.faults.size() &&
                          a.faults[i].kind == c.faults[i].kind &&
                          a.faults[i].iteration == c.faults[i].iteration;
  }
  CHECK_FALSE(same_as_other_trial);
  // AND at 0.05 per kind and iteration a 200-iteration trial has about 10 of each (Poisson:
  // between 2 and 25 holds by a wide margin), none before iteration 1
  for (std::size_t k = 0; k < kFaultKindCount; ++k) {
    int n = 0;
    for (const PlannedFault& f : a.faults) {
      n += f.kind == static_cast<FaultKind>(k) ? 1 : 0;
      CHECK(f.iteration >= 1U && f.iteration < 200U);
    }
    CHECK(n >= 2 && n <= 25);
  }
  // AND KIND@ITER lands once, only when the trial has that iteration
  CHECK(parse_fault_spec("motor_fault@7,slide@80", &spec, &error));
  const FaultPlan once = make_fault_plan(spec, 5, 0, 80);
  LONGS_EQUAL(1, once.faults.size());
  CHECK(once.faults[0].kind == FaultKind::kMotorFault);
  LONGS_EQUAL(7, once.faults[0].iteration);
  // AND no spec, no plan
  CHECK_FALSE(make_fault_plan(FaultSpec{}, 5, 0, 80).active);
}

TEST(BenchFaults, TheResponsesAreTheFlightTables) {
  STRCMP_EQUAL("retry", default_response(1));
  STRCMP_EQUAL("inflate", default_response(3));
  STRCMP_EQUAL("end_step", default_response(5));
  STRCMP_EQUAL("safe_mode", default_response(6));
  STRCMP_EQUAL("dead_reckoning", default_response(7));
  STRCMP_EQUAL("stop", default_response(8));
  STRCMP_EQUAL("?", default_response(0));
  STRCMP_EQUAL("gate", default_response(12));
  STRCMP_EQUAL("?", default_response(13));
}

TEST(BenchFaults, TheTableMatchesEventsToInjections) {
  CHECK(detects(FaultKind::kSlide, 12));
  CHECK(detects(FaultKind::kSlide, 7));
  CHECK_FALSE(detects(FaultKind::kSlide, 5));
  CHECK(detects(FaultKind::kWheelStall, 5));
  CHECK(detects(FaultKind::kWheelStall, 3));
  CHECK(detects(FaultKind::kBlankFrame, 2));
  CHECK(detects(FaultKind::kSaturatedFrame, 2));
  CHECK(detects(FaultKind::kEncoderTimeout, 4));
  CHECK(detects(FaultKind::kCameraTimeout, 1));
  CHECK(detects(FaultKind::kEncoderStuck, 3));
  CHECK(detects(FaultKind::kMotorFault, 6));
  CHECK(detects(FaultKind::kLinkSilence, 10));
  CHECK_FALSE(detects(FaultKind::kCameraTimeout, 2));
  CHECK_FALSE(detects(FaultKind::kEncoderStuck, 4));
  CHECK_FALSE(detects(FaultKind::kSlide, 0));
  std::vector<FaultRow> rows(3);
  rows[0].kind = FaultKind::kBlankFrame;
  rows[0].injected_iteration = 4;
  rows[1].kind = FaultKind::kSaturatedFrame;
  rows[1].injected_iteration = 6;
  rows[2].kind = FaultKind::kMotorFault;
  rows[2].injected_iteration = 6;
  // WHEN an unrelated event, then a bad frame before any injection's iteration, come
  CHECK_FALSE(match_fault_event(0x0901, 2, 5, &rows));
  CHECK_FALSE(match_fault_event(kEventFaultDetected, 2, 3, &rows));
  // THEN nothing is detected; a bad frame at 5 is the blank's, one at 6 the saturated's
  CHECK(match_fault_event(kEventFaultDetected, 2, 5, &rows));
  CHECK(rows[0].detected);
  LONGS_EQUAL(5, rows[0].detected_iteration);
  LONGS_EQUAL(2, rows[0].fault_id_seen);
  STRCMP_EQUAL("retry", rows[0].response.c_str());  // fsw/health's first answer to a bad frame
  CHECK_FALSE(rows[1].detected);
  CHECK(match_fault_event(kEventFaultDetected, 2, 6, &rows));
  CHECK(rows[1].detected);
  // AND a safe mode for that fault at the same iteration makes its response safe_mode
  CHECK(match_fault_event(kEventSafeModeEntered, 2, 6, &rows));
  STRCMP_EQUAL("safe_mode", rows[1].response.c_str());
  // AND a motor fault reported beyond the window is not this injection's detection
  CHECK_FALSE(match_fault_event(kEventFaultDetected, 6, 6 + kDetectionWindowIterations + 1, &rows));
  CHECK_FALSE(rows[2].detected);
  CHECK(match_fault_event(kEventSafeModeEntered, 6, 7, &rows));
  STRCMP_EQUAL("safe_mode", rows[2].response.c_str());
  LONGS_EQUAL(7, rows[2].detected_iteration);
  // AND a safe mode two iterations after a detection, with no other row for it, escalates it
  std::vector<FaultRow> later(1);
  later[0].kind = FaultKind::kEncoderTimeout;
  later[0].injected_iteration = 3;
  CHECK(match_fault_event(kEventFaultDetected, 4, 3, &later));
  STRCMP_EQUAL("inflate", later[0].response.c_str());
  CHECK(match_fault_event(kEventSafeModeEntered, 4, 5, &later));
  STRCMP_EQUAL("safe_mode", later[0].response.c_str());
  LONGS_EQUAL(3, later[0].detected_iteration);
  // AND a link silence's detection counts however late, the others' only within their window
  std::vector<FaultRow> silent(1);
  silent[0].kind = FaultKind::kLinkSilence;
  silent[0].injected_iteration = 3;
  CHECK(match_fault_event(kEventFaultDetected, 10, 3 + 40, &silent));
  CHECK(silent[0].detected);
  LONGS_EQUAL(10, fault_kind_info(FaultKind::kSlide).window_iterations);
  // AND a safe mode for another fault id leaves it alone
  CHECK_FALSE(match_fault_event(kEventSafeModeEntered, 9, 5, &rows));
}

TEST(BenchFaults, TheSummaryCountsUnreportedThreeSigmaAndNonFiniteRecords) {
  std::vector<FaultRow> rows(2);
  rows[0].detected = true;
  rows[0].injected_iteration = 2;
  rows[0].detected_iteration = 5;
  rows[1].injected_iteration = 3;
  // error 0.1 m against sigma 0.01 m: beyond 3 sigma, except where pose_lost was reported (3-4)
  std::vector<TrialRecord> records;
  records.push_back(record(0, 0.0, 0.0));  // exact start, sure of it: within
  records.push_back(record(1, 0.01, 1e-4));
  for (int k = 2; k < 6; ++k) {
    records.push_back(record(k, 0.1, 1e-4));
  }
  records.push_back(record(6, 0.1, std::nan("")));
  const FaultSummary s = summarize_faults(rows, records, {{3U, 4U}}, 1, 2, 1);
  LONGS_EQUAL(2, s.faults_injected);
  LONGS_EQUAL(1, s.faults_detected);
  LONGS_EQUAL(3, s.max_latency_iterations);
  LONGS_EQUAL(2, s.unreported_3sigma_iterations);  // iterations 2 and 5
  CHECK(s.nan_seen);
  LONGS_EQUAL(1, s.rock_contacts);
  LONGS_EQUAL(2, s.safe_mode_entries);
  LONGS_EQUAL(1, s.recoveries);
  // AND the CSVs: a detected row in full, an undetected one with its detection columns empty
  rows[0].kind = FaultKind::kSlide;
  rows[0].injected_time_s = 12.25;
  rows[0].fault_id_seen = 7;
  rows[0].response = "dead_reckoning";
  rows[1].kind = FaultKind::kMotorFault;
  rows[1].injected_time_s = 20.0;
  STRCMP_EQUAL(
      "trial,seed,kind,injected_iteration,injected_time_s,detected,detected_iteration,"
      "detection_latency_iterations,fault_id_seen,response,masked\n",
      fault_csv_header().c_str());
  STRCMP_EQUAL(
      "reactive,4,slide,2,12.25,1,5,3,7,dead_reckoning,0\n"
      "reactive,4,motor_fault,3,20.00,0,,,,,0\n",
      fault_csv_rows("reactive", 4, rows).c_str());
  STRCMP_EQUAL(
      "trial,seed,faults_injected,faults_detected,faults_masked,max_latency_iterations,"
      "rock_contacts,nan_seen,unreported_3sigma_iterations,safe_mode_entries,recoveries\n",
      fault_summary_csv_header().c_str());
  STRCMP_EQUAL("reactive,4,2,1,0,3,1,1,2,2,1\n", fault_summary_csv_row("reactive", 4, s).c_str());
}

TEST(BenchFaults, AMaskedRowIsCountedAndWrittenAsMasked) {
  // GIVEN stuck encoders that met no step (masked, undetected) and encoder timeouts that did
  // (detected)
  std::vector<FaultRow> rows(2);
  rows[0].kind = FaultKind::kEncoderStuck;
  rows[0].injected_iteration = 5;
  rows[0].injected_time_s = 30.5;
  rows[0].masked = true;
  rows[1].kind = FaultKind::kEncoderTimeout;
  rows[1].injected_iteration = 8;
  rows[1].injected_time_s = 41.0;
  rows[1].detected = true;
  rows[1].detected_iteration = 8;
  rows[1].fault_id_seen = 4;
  rows[1].response = "end_step";
  // WHEN they are summarised and written
  const FaultSummary s = summarize_faults(rows, {}, {}, 0, 1, 1);
  // THEN the masked one is counted as such, and still as injected and undetected
  LONGS_EQUAL(2, s.faults_injected);
  LONGS_EQUAL(1, s.faults_detected);
  LONGS_EQUAL(1, s.faults_masked);
  // AND faults.csv ends its row with masked 1, the other's with 0
  STRCMP_EQUAL(
      "goal,9,encoder_stuck,5,30.50,0,,,,,1\n"
      "goal,9,encoder_timeout,8,41.00,1,8,0,4,end_step,0\n",
      fault_csv_rows("goal", 9, rows).c_str());
  // AND faults_summary.csv has it after faults_detected
  STRCMP_EQUAL("goal,9,2,1,1,0,0,0,0,1,1\n", fault_summary_csv_row("goal", 9, s).c_str());
}

TEST(BenchFaults, AMaskedRowTakesNoDetection) {
  // GIVEN stuck encoders masked at 5 and stuck encoders again at 7, both in the window of 8
  std::vector<FaultRow> rows(2);
  rows[0].kind = FaultKind::kEncoderStuck;
  rows[0].injected_iteration = 5;
  rows[0].masked = true;
  rows[1].kind = FaultKind::kEncoderStuck;
  rows[1].injected_iteration = 7;
  // WHEN a stuck-encoder detection comes at 8
  CHECK(match_fault_event(kEventFaultDetected, static_cast<std::int32_t>(FaultId::kEncoderStuck), 8,
                          &rows));
  // THEN it is the later fault's: the masked one met no step to be detected in
  CHECK_FALSE(rows[0].detected);
  CHECK(rows[1].detected);
  LONGS_EQUAL(8, rows[1].detected_iteration);
}
