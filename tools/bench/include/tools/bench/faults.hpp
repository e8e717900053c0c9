#pragma once
// Fault injection on the bench (rovernav-bench --faults): the kinds of fault the bench can inject
// in the simulated devices and world, the table that says which of the flight software's fault
// ids count as each kind's detection, the --faults SPEC, each trial's plan of injections, and the
// fault table the run writes (faults.csv, faults_summary.csv).
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fsw/health/fault_protection.hpp"
#include "hal/motor_drive.hpp"
#include "tools/bench/trial_output.hpp"

namespace rovernav::bench {

//! What the bench can inject. Each lands in one iteration (see FaultPlan).
enum class FaultKind : std::uint8_t {
  kCameraTimeout,   //!< 2 acquisitions time out
  kBlankFrame,      //!< the next pair is all 0, delivered as good
  kSaturatedFrame,  //!< the next pair is all 255, delivered as good
  kEncoderStuck,    //!< one side's three encoders frozen for the next step
  kEncoderTimeout,  //!< every encoder read times out during the next step
  kWheelStall,      //!< one side's wheels blocked for kWheelStallS during the next step
  kMotorFault,      //!< the next motor command fails
  kSlide,           //!< the body slides kSlideSidewaysM and turns kSlideTurnRad in the next step
  kLinkSilence,     //!< the ground sends nothing for kLinkSilenceS
  kCount,
};
constexpr std::size_t kFaultKindCount = static_cast<std::size_t>(FaultKind::kCount);

constexpr std::uint32_t kCameraTimeoutAcquisitions = 2;
constexpr double kWheelStallS = 3.0;
constexpr double kSlideSidewaysM = 0.25;
constexpr double kSlideTurnRad = 0.15;
constexpr double kLinkSilenceS = 120.0;

//! The flight software's fault ids (event arg0): fsw/health's own.
using FaultId = health::Fault;
//! "camera_timeout", "bad_frame", ...; "?" for an unknown id.
const char* fault_id_name(std::int32_t id);
//! The flight software's response to one occurrence of a fault id, from its own table
//! (fsw/health: "retry", "dead_reckoning", "inflate", "end_step", "stop", "safe_mode"); "?" for
//! an unknown id.
const char* default_response(std::int32_t id);

//! The fault protection's events (fsw/health): arg0 fault id (0 for kEventSafeModeLeft), arg1
//! the iteration.
constexpr std::uint16_t kEventSafeModeEntered = 0x0C01;
constexpr std::uint16_t kEventFaultDetected = 0x0C02;
constexpr std::uint16_t kEventSafeModeLeft = 0x0C03;

//! One row of the bench's fault table: an injected kind and what counts as its detection.
struct FaultKindInfo {
  FaultKind kind;
  const char* name;                    //!< as in --faults
  std::array<FaultId, 2> detected_by;  //!< kNone pads
  double default_rate;                 //!< per iteration, for --faults random
  //! A detection counts for an injection at most this many iterations after it.
  std::uint32_t window_iterations;
};
//! The table's row of `kind`.
const FaultKindInfo& fault_kind_info(FaultKind kind);
//! The kind's name; "?" for kCount.
const char* fault_kind_name(FaultKind kind);
//! Parses a kind's name; false when unknown.
bool parse_fault_kind(const std::string& name, FaultKind* kind);
//! True when the flight's fault `id` counts as a detection of `kind`.
bool detects(FaultKind kind, std::int32_t id);

//! One item of --faults: inject `kind` once before `iteration`, or with `rate` per iteration.
struct FaultItem {
  FaultKind kind;
  bool once;  //!< KIND@ITER
  std::uint32_t iteration;
  double rate;  //!< KIND:RATE
};
//! A parsed --faults SPEC; empty: no injection.
struct FaultSpec {
  std::vector<FaultItem> items;
  bool empty() const { return items.empty(); }
};
//! Parses SPEC: "random" (every kind at its default rate) or a comma list of KIND@ITER (ITER >= 1)
//! and KIND:RATE (0 <= RATE <= 1). False with a message naming the bad item.
bool parse_fault_spec(const std::string& text, FaultSpec* spec, std::string* error);

//! One planned injection: `kind` lands in iteration `iteration` (its acquisition or its step);
//! `side` for the kinds that hit a side (stuck encoders, a stall, the slide's direction: left is
//! +y and a left turn).
struct PlannedFault {
  FaultKind kind;
  std::uint32_t iteration;
  hal::Side side;
};
//! A trial's injections, in order of iteration (then of the spec's items); `active` when --faults
//! was given (the bench's operator then also keeps the link alive and recovers from safe mode).
struct FaultPlan {
  bool active = false;
  std::vector<PlannedFault> faults;
};
//! The plan of a trial: KIND@ITER items once each (when ITER < max_iterations), KIND:RATE items
//! drawn per iteration 1..max_iterations-1 from a stream seeded by `seed` and `trial_index`.
FaultPlan make_fault_plan(const FaultSpec& spec, std::uint64_t seed, std::uint32_t trial_index,
                          std::uint32_t max_iterations);

//! One injected fault and what the flight software made of it (a row of faults.csv).
struct FaultRow {
  FaultKind kind;
  std::uint32_t injected_iteration;
  double injected_time_s;  //!< simulated time of the injection
  bool detected = false;
  std::uint32_t detected_iteration = 0;
  std::int32_t fault_id_seen = 0;
  std::string response;  //!< "safe_mode", or the table's default for the fault id; "" undetected
  //! No motion step ran while the fault was armed, so no detector could see it.
  bool masked = false;
};

//! A detection counts for an injection at most this many iterations after it: half the mean
//! spacing of one kind's faults under `random`. A link silence's is a whole trial: its monitor
//! counts time, and the rover goes on iterating while the ground is silent.
constexpr std::uint32_t kDetectionWindowIterations = 10;
constexpr std::uint32_t kLinkSilenceWindowIterations = 1000;

//! Matches one fault-protection event (kEventFaultDetected or kEventSafeModeEntered) to the
//! earliest undetected, unmasked row it detects (within its kind's window_iterations of its
//! injection). A safe mode entered for the fault id a row was detected by, at its iteration or
//! (when no undetected row takes it) within kDetectionWindowIterations after it, makes that row's
//! response "safe_mode". True when a row took it.
bool match_fault_event(std::uint16_t event_id, std::int32_t fault_id, std::uint32_t iteration,
                       std::vector<FaultRow>* rows);

//! A trial's fault figures (a row of faults_summary.csv).
struct FaultSummary {
  std::uint32_t faults_injected = 0;
  std::uint32_t faults_detected = 0;
  std::uint32_t faults_masked = 0;           //!< rows marked masked
  std::int32_t max_latency_iterations = -1;  //!< -1: none detected
  std::uint32_t rock_contacts = 0;
  bool nan_seen = false;  //!< a non-finite filtered pose or covariance in the records
  //! Iterations whose true position error exceeded 3 sigma of the filter's own covariance
  //! (ex^2 / p_xx + ey^2 / p_yy > 9, the variances floored at 1e-12 m^2) while no pose_lost was
  //! reported.
  std::uint32_t unreported_3sigma_iterations = 0;
  std::uint32_t safe_mode_entries = 0;
  std::uint32_t recoveries = 0;
};

//! The summary of a trial's rows and records; `pose_lost` are the iteration ranges [first, last]
//! during which the flight had reported its pose lost.
FaultSummary summarize_faults(const std::vector<FaultRow>& rows,
                              const std::vector<TrialRecord>& records,
                              const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pose_lost,
                              std::uint32_t rock_contacts, std::uint32_t safe_mode_entries,
                              std::uint32_t recoveries);

//! faults.csv's header and rows of one trial (no header).
std::string fault_csv_header();
std::string fault_csv_rows(const std::string& trial, std::uint64_t seed,
                           const std::vector<FaultRow>& rows);
//! faults_summary.csv's header and one trial's row.
std::string fault_summary_csv_header();
std::string fault_summary_csv_row(const std::string& trial, std::uint64_t seed,
                                  const FaultSummary& s);

}  // namespace rovernav::bench
