#include "tools/bench/faults.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "fsw/health/fault_protection.hpp"
#include "host_sim/sim/random.hpp"

namespace rovernav::bench {
namespace {

// The default rate of every kind for `--faults random`: 0.05 per iteration, 4 expected per kind in
// a reactive trial's 80 iterations and 10 in a goal trial's 200. This is a stress campaign, not
// the flight's rates (a camera times out once in thousands of frames, a wheel stalls on a rock a
// few times a kilometre): each detector must be exercised several times in every trial for its
// latency to be measured, while the 20 iterations between two faults of one kind (about 4 m of
// driving, or a full turn in place) are enough for the filter to recover its pose on vision and
// for a detection to be told apart from the next injection's (kDetectionWindowIterations is
// half of that).
constexpr double kDefaultRate = 0.05;

using Ids = std::array<FaultId, 2>;
constexpr FaultId kNo = FaultId::kNone;

const FaultKindInfo kTable[kFaultKindCount] = {
    {FaultKind::kCameraTimeout, "camera_timeout", Ids{FaultId::kCameraTimeout, kNo}, kDefaultRate,
     kDetectionWindowIterations},
    {FaultKind::kBlankFrame, "blank_frame", Ids{FaultId::kBadFrame, kNo}, kDefaultRate,
     kDetectionWindowIterations},
    {FaultKind::kSaturatedFrame, "saturated_frame", Ids{FaultId::kBadFrame, kNo}, kDefaultRate,
     kDetectionWindowIterations},
    {FaultKind::kEncoderStuck, "encoder_stuck", Ids{FaultId::kEncoderStuck, kNo}, kDefaultRate,
     kDetectionWindowIterations},
    {FaultKind::kEncoderTimeout, "encoder_timeout", Ids{FaultId::kEncoderFault, kNo}, kDefaultRate,
     kDetectionWindowIterations},
    // A blocked side stops its encoders too: a stuck-encoder detection is one of a stall.
    {FaultKind::kWheelStall, "wheel_stall", Ids{FaultId::kWheelStall, FaultId::kEncoderStuck},
     kDefaultRate, kDetectionWindowIterations},
    {FaultKind::kMotorFault, "motor_fault", Ids{FaultId::kMotorFault, kNo}, kDefaultRate,
     kDetectionWindowIterations},
    // A slide is a motion the wheels did not make: vision measures it beyond what they allow, or
    // (measured badly) it diverges.
    {FaultKind::kSlide, "slide", Ids{FaultId::kMotionBeyondWheels, FaultId::kVisionDivergence},
     kDefaultRate, kDetectionWindowIterations},
    {FaultKind::kLinkSilence, "link_silence", Ids{FaultId::kLinkSilent, kNo}, kDefaultRate,
     kLinkSilenceWindowIterations},
};

bool parse_uint32(const std::string& text, std::uint32_t* value) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
    return false;
  }
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno != 0 || v > 0xFFFFFFFFULL) {
    return false;
  }
  *value = static_cast<std::uint32_t>(v);
  return true;
}

bool parse_rate(const std::string& text, double* value) {
  if (text.empty() || text.find_first_not_of("0123456789.eE+-") != std::string::npos) {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (errno != 0 || *end != '\0' || !std::isfinite(v) || v < 0.0 || v > 1.0) {
    return false;
  }
  *value = v;
  return true;
}

std::string number(double v, const char* format) {
  char text[48];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

}  // namespace

const char* fault_id_name(std::int32_t id) {
  if (id < 0 || id >= static_cast<std::int32_t>(health::Fault::kCount)) {
    return "?";
  }
  return health::fault_name(static_cast<health::Fault>(id));
}

const char* default_response(std::int32_t id) {
  // The flight software's own table (fsw/health): its first response to one occurrence.
  if (id <= 0 || id >= static_cast<std::int32_t>(health::Fault::kCount)) {
    return "?";
  }
  return health::response_name(health::fault_entry(static_cast<health::Fault>(id)).response);
}

const FaultKindInfo& fault_kind_info(FaultKind kind) {
  return kTable[std::min(static_cast<std::size_t>(kind), kFaultKindCount - 1U)];
}

const char* fault_kind_name(FaultKind kind) {
  return kind < FaultKind::kCount ? fault_kind_info(kind).name : "?";
}

bool parse_fault_kind(const std::string& name, FaultKind* kind) {
  for (const FaultKindInfo& info : kTable) {
    if (name == info.name) {
      *kind = info.kind;
      return true;
    }
  }
  return false;
}

bool detects(FaultKind kind, std::int32_t id) {
  if (kind >= FaultKind::kCount || id == 0) {
    return false;
  }
  for (FaultId f : fault_kind_info(kind).detected_by) {
    if (static_cast<std::int32_t>(f) == id) {
      return true;
    }
  }
  return false;
}

bool parse_fault_spec(const std::string& text, FaultSpec* spec, std::string* error) {
  spec->items.clear();
  if (text == "random") {
    for (const FaultKindInfo& info : kTable) {
      spec->items.push_back(FaultItem{info.kind, false, 0, info.default_rate});
    }
    return true;
  }
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::string item =
        text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    const std::size_t at = item.find('@');
    const std::size_t colon = item.find(':');
    const auto fail = [&](const char* why) {
      *error = "bad --faults item '" + item + "': " + why;
      spec->items.clear();
      return false;
    };
    if (at == std::string::npos && colon == std::string::npos) {
      return fail("expected KIND@ITER or KIND:RATE, or the whole spec 'random'");
    }
    if (at != std::string::npos && colon != std::string::npos) {
      return fail("one of @ITER and :RATE, not both");
    }
    const std::size_t split = at != std::string::npos ? at : colon;
    FaultItem f{};
    if (!parse_fault_kind(item.substr(0, split), &f.kind)) {
      std::string kinds;
      for (const FaultKindInfo& info : kTable) {
        kinds += kinds.empty() ? "" : ", ";
        kinds += info.name;
      }
      *error = "bad --faults item '" + item + "': unknown kind '" + item.substr(0, split) +
               "' (kinds: " + kinds + ")";
      spec->items.clear();
      return false;
    }
    const std::string value = item.substr(split + 1U);
    if (at != std::string::npos) {
      f.once = true;
      if (!parse_uint32(value, &f.iteration) || f.iteration == 0U) {
        return fail("ITER must be a whole number from 1 (faults land before an iteration)");
      }
    } else if (!parse_rate(value, &f.rate)) {
      return fail("RATE must be a probability per iteration from 0 to 1");
    }
    spec->items.push_back(f);
    if (comma == std::string::npos) {
      return true;
    }
    begin = comma + 1U;
  }
}

FaultPlan make_fault_plan(const FaultSpec& spec, std::uint64_t seed, std::uint32_t trial_index,
                          std::uint32_t max_iterations) {
  FaultPlan plan;
  plan.active = !spec.empty();
  sim::Rng rng(sim::mix64(seed * 0x9E3779B97F4A7C15ULL + trial_index * 0xFA17ULL + 0xB3ULL));
  for (std::uint32_t k = 1; k < max_iterations; ++k) {
    for (const FaultItem& item : spec.items) {
      // Every rate item draws at every iteration, so that one item's draws do not depend on the
      // others'; the side is drawn with it.
      bool inject = item.once && item.iteration == k;
      if (!item.once) {
        inject = rng.uniform01() < item.rate;
      }
      const hal::Side side = rng.uniform01() < 0.5 ? hal::Side::kLeft : hal::Side::kRight;
      if (inject) {
        plan.faults.push_back(PlannedFault{item.kind, k, side});
      }
    }
  }
  return plan;
}

bool match_fault_event(std::uint16_t event_id, std::int32_t fault_id, std::uint32_t iteration,
                       std::vector<FaultRow>* rows) {
  if (event_id != kEventFaultDetected && event_id != kEventSafeModeEntered) {
    return false;
  }
  if (event_id == kEventSafeModeEntered) {
    for (FaultRow& r : *rows) {
      if (r.detected && r.fault_id_seen == fault_id && r.detected_iteration == iteration) {
        r.response = "safe_mode";
        return true;
      }
    }
  }
  for (FaultRow& r : *rows) {
    if (!r.detected && !r.masked && detects(r.kind, fault_id) &&
        r.injected_iteration <= iteration &&
        iteration - r.injected_iteration <= fault_kind_info(r.kind).window_iterations) {
      r.detected = true;
      r.detected_iteration = iteration;
      r.fault_id_seen = fault_id;
      r.response = event_id == kEventSafeModeEntered ? "safe_mode" : default_response(fault_id);
      return true;
    }
  }
  if (event_id == kEventSafeModeEntered) {
    // A safe mode after the detection (the response escalated, e.g. after retries).
    for (auto r = rows->rbegin(); r != rows->rend(); ++r) {
      if (r->detected && r->fault_id_seen == fault_id && r->detected_iteration <= iteration &&
          iteration - r->detected_iteration <= kDetectionWindowIterations) {
        r->response = "safe_mode";
        return true;
      }
    }
  }
  return false;
}

FaultSummary summarize_faults(const std::vector<FaultRow>& rows,
                              const std::vector<TrialRecord>& records,
                              const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pose_lost,
                              std::uint32_t rock_contacts, std::uint32_t safe_mode_entries,
                              std::uint32_t recoveries) {
  FaultSummary s;
  s.faults_injected = static_cast<std::uint32_t>(rows.size());
  for (const FaultRow& r : rows) {
    s.faults_masked += r.masked ? 1U : 0U;
    if (r.detected) {
      ++s.faults_detected;
      s.max_latency_iterations =
          std::max(s.max_latency_iterations, static_cast<std::int32_t>(r.detected_iteration) -
                                                 static_cast<std::int32_t>(r.injected_iteration));
    }
  }
  constexpr double kVarianceFloorM2 = 1e-12;
  for (const TrialRecord& r : records) {
    const bool finite = std::isfinite(r.filter.x_m) && std::isfinite(r.filter.y_m) &&
                        std::isfinite(r.filter.theta_rad) && std::isfinite(r.p_xx_m2) &&
                        std::isfinite(r.p_yy_m2) && std::isfinite(r.p_tt_rad2);
    if (!finite) {
      s.nan_seen = true;
      continue;  // no error to compare: the non-finite value is its own finding
    }
    const double ex = r.filter.x_m - r.truth.x_m;
    const double ey = r.filter.y_m - r.truth.y_m;
    const double d2 = ex * ex / std::max(r.p_xx_m2, kVarianceFloorM2) +
                      ey * ey / std::max(r.p_yy_m2, kVarianceFloorM2);
    bool reported = false;
    for (const auto& range : pose_lost) {
      const auto it = static_cast<std::uint32_t>(r.iteration);
      reported = reported || (it >= range.first && it <= range.second);
    }
    if (d2 > 9.0 && !reported) {
      ++s.unreported_3sigma_iterations;
    }
  }
  s.rock_contacts = rock_contacts;
  s.safe_mode_entries = safe_mode_entries;
  s.recoveries = recoveries;
  return s;
}

std::string fault_csv_header() {
  return "trial,seed,kind,injected_iteration,injected_time_s,detected,detected_iteration,"
         "detection_latency_iterations,fault_id_seen,response,masked\n";
}

std::string fault_csv_rows(const std::string& trial, std::uint64_t seed,
                           const std::vector<FaultRow>& rows) {
  std::string out;
  for (const FaultRow& r : rows) {
    out += trial + "," + std::to_string(seed) + "," + fault_kind_name(r.kind) + "," +
           std::to_string(r.injected_iteration) + "," + number(r.injected_time_s, "%.2f") + ",";
    if (r.detected) {
      out += "1," + std::to_string(r.detected_iteration) + "," +
             std::to_string(r.detected_iteration - r.injected_iteration) + "," +
             std::to_string(r.fault_id_seen) + "," + r.response + ",";
    } else {
      out += "0,,,,,";
    }
    out += r.masked ? "1\n" : "0\n";
  }
  return out;
}

std::string fault_summary_csv_header() {
  return "trial,seed,faults_injected,faults_detected,faults_masked,max_latency_iterations,"
         "rock_contacts,nan_seen,unreported_3sigma_iterations,safe_mode_entries,recoveries\n";
}

std::string fault_summary_csv_row(const std::string& trial, std::uint64_t seed,
                                  const FaultSummary& s) {
  return trial + "," + std::to_string(seed) + "," + std::to_string(s.faults_injected) + "," +
         std::to_string(s.faults_detected) + "," + std::to_string(s.faults_masked) + "," +
         (s.max_latency_iterations >= 0 ? std::to_string(s.max_latency_iterations) : "") + "," +
         std::to_string(s.rock_contacts) + "," + (s.nan_seen ? "1" : "0") + "," +
         std::to_string(s.unreported_3sigma_iterations) + "," +
         std::to_string(s.safe_mode_entries) + "," + std::to_string(s.recoveries) + "\n";
}

}  // namespace rovernav::bench
