#include "tools/ground/script.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fsw/config/navigation_config.hpp"
#include "fsw/estimation/estimator.hpp"

namespace rovernav::ground {
namespace {

using commanding::Function;

bool parse_real(const std::string& text, double* value) {
  if (text.empty()) {
    return false;
  }
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  // NaN and infinity are accepted here on purpose: the flight side's refusal of them is tested.
  return end != nullptr && *end == '\0';
}

bool parse_count(const std::string& text, std::uint32_t* value) {
  if (text.empty() || text[0] == '-') {
    return false;
  }
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (end == nullptr || *end != '\0' || v > 0xFFFFFFFFULL) {
    return false;
  }
  *value = static_cast<std::uint32_t>(v);
  return true;
}

struct Usage {
  Function function;
  const char* words;
};

constexpr Usage kUsage[] = {
    {Function::kNoOp, "no_op"},
    {Function::kSetGoal, "set_goal X_M Y_M"},
    {Function::kAddObstacle,
     "add_obstacle cylinder X_M Y_M RADIUS_M | ellipse X_M Y_M A_M B_M TILT_RAD"},
    {Function::kClearObstacles, "clear_obstacles"},
    {Function::kListObstacles, "list_obstacles"},
    {Function::kSetMode, "set_mode idle|reactive|go_to_goal [MAX_ITERATIONS]"},
    {Function::kStop, "stop"},
    {Function::kSetFilter,
     "set_filter [NAME=VALUE...]  (q_per_psi=A,B,C q_turn_per_psi=A,B,C r_diag=A,B,C "
     "gains=A,B,C drive_slip= turn_slip= veer_rad_per_m= gate_chi2= gate=0|1 turn_separate=0|1 "
     "r_from_gains=0|1 noise_reference_matches=N; the rest are the flight defaults)"},
    {Function::kSetRangeMap, "set_range_map LEVEL_PX DANGER_DISTANCE_M"},
    {Function::kSetLandmarks, "set_landmarks MIN_SIGHTINGS"},
    {Function::kRequestRangeMap, "request_range_map"},
    {Function::kSetPose, "set_pose X_M Y_M THETA_RAD [P_XX_M2 P_YY_M2 P_TT_RAD2]"},
    {Function::kSetWorkspace, "set_workspace X_MIN_M Y_MIN_M X_MAX_M Y_MAX_M"},
    {Function::kAddLandmark, "add_landmark X_M Y_M RADIUS_M"},
    {Function::kAddLineLandmark, "add_line_landmark X0_M Y0_M X1_M Y1_M [RADIUS_M]"},
    {Function::kClearLandmarks, "clear_landmarks"},
    {Function::kClearSafeMode, "clear_safe_mode"},
    {Function::kSetPoseMargin, "set_pose_margin SIGMAS"},
};

const char* usage_of(Function f) {
  for (const Usage& u : kUsage) {
    if (u.function == f) {
      return u.words;
    }
  }
  return "?";
}

bool parse_triple(const std::string& text, double* out) {
  std::stringstream in(text);
  std::string item;
  for (int i = 0; i < 3; ++i) {
    if (!std::getline(in, item, ',') || !parse_real(item, &out[i])) {
      return false;
    }
  }
  return !std::getline(in, item, ',');
}

bool parse_filter(const std::vector<std::string>& args, commanding::FilterArgs* f,
                  std::string* error) {
  const estimation::FilterConfig d = estimation::default_filter_config();
  for (int i = 0; i < 3; ++i) {
    f->q_per_psi[i] = d.q_per_psi[i];
    f->q_turn_per_psi[i] = d.q_turn_per_psi[i];
    f->r_diag[i] = d.r_diag[i];
    f->gains[i] = d.gains[i];
  }
  f->turn_noise_separate = d.turn_noise_separate;
  f->r_from_gains = d.r_spec == estimation::MeasurementNoiseSpec::kGains;
  f->drive_slip = d.drive_slip;
  f->turn_slip = d.turn_slip;
  f->veer_rad_per_m = d.veer_rad_per_m;
  f->gate_enabled = d.gate_enabled;
  f->gate_chi2 = d.gate_chi2;
  f->noise_reference_matches = 0;
  for (const std::string& a : args) {
    const std::size_t eq = a.find('=');
    const std::string name = a.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : a.substr(eq + 1);
    double v = 0.0;
    std::uint32_t n = 0;
    bool ok = true;
    if (name == "q_per_psi") {
      ok = parse_triple(value, f->q_per_psi);
    } else if (name == "q_turn_per_psi") {
      ok = parse_triple(value, f->q_turn_per_psi);
    } else if (name == "r_diag") {
      ok = parse_triple(value, f->r_diag);
    } else if (name == "gains") {
      ok = parse_triple(value, f->gains);
    } else if (name == "drive_slip" && (ok = parse_real(value, &v))) {
      f->drive_slip = v;
    } else if (name == "turn_slip" && (ok = parse_real(value, &v))) {
      f->turn_slip = v;
    } else if (name == "veer_rad_per_m" && (ok = parse_real(value, &v))) {
      f->veer_rad_per_m = v;
    } else if (name == "gate_chi2" && (ok = parse_real(value, &v))) {
      f->gate_chi2 = v;
    } else if (name == "gate" && (ok = (value == "0" || value == "1"))) {
      f->gate_enabled = value == "1";
    } else if (name == "turn_separate" && (ok = (value == "0" || value == "1"))) {
      f->turn_noise_separate = value == "1";
    } else if (name == "r_from_gains" && (ok = (value == "0" || value == "1"))) {
      f->r_from_gains = value == "1";
    } else if (name == "noise_reference_matches" && (ok = parse_count(value, &n))) {
      f->noise_reference_matches = n;
    } else if (ok) {
      *error = "set_filter: unknown setting '" + name + "'";
      return false;
    }
    if (!ok) {
      *error = "set_filter: cannot read '" + a + "'";
      return false;
    }
  }
  return true;
}

bool parse_fault(const std::string& word, Fault* fault) {
  for (Fault f : {Fault::kBadCrc, Fault::kBadMac, Fault::kReplay, Fault::kTruncated,
                  Fault::kUnknownFunction, Fault::kWrongApid, Fault::kGarbage}) {
    if (word == fault_name(f)) {
      *fault = f;
      return true;
    }
  }
  return false;
}

}  // namespace

const char* fault_name(Fault fault) {
  switch (fault) {
    case Fault::kNone:
      return "none";
    case Fault::kBadCrc:
      return "bad_crc";
    case Fault::kBadMac:
      return "bad_mac";
    case Fault::kReplay:
      return "replay";
    case Fault::kTruncated:
      return "truncated";
    case Fault::kUnknownFunction:
      return "unknown_function";
    case Fault::kWrongApid:
      return "wrong_apid";
    case Fault::kGarbage:
      return "garbage";
  }
  return "?";
}

const char* command_usage() {
  static std::string text;
  if (text.empty()) {
    for (const Usage& u : kUsage) {
      text += "  ";
      text += u.words;
      text += "\n";
    }
    text +=
        "  malformed bad_crc|bad_mac|replay|truncated|unknown_function|wrong_apid|garbage "
        "COMMAND...\n";
  }
  return text.c_str();
}

bool parse_command_words(const std::vector<std::string>& words, ScriptedCommand* out,
                         std::string* error) {
  std::vector<std::string> w = words;
  out->fault = Fault::kNone;
  if (!w.empty() && w[0] == "malformed") {
    if (w.size() < 2 || !parse_fault(w[1], &out->fault)) {
      *error =
          "malformed: say how (bad_crc, bad_mac, replay, truncated, unknown_function, "
          "wrong_apid, garbage), then the command";
      return false;
    }
    w.erase(w.begin(), w.begin() + 2);
    if (w.empty()) {
      w.push_back("no_op");  // the fault alone: a no-op carries it
    }
  }
  if (w.empty()) {
    *error = "no command";
    return false;
  }
  Function f{};
  if (!commanding::parse_function_name(w[0].c_str(), &f)) {
    *error = "unknown command '" + w[0] + "'";
    return false;
  }
  commanding::Command c = commanding::make_command(f);
  const std::vector<std::string> args(w.begin() + 1, w.end());
  const auto reals = [&](std::size_t from, std::size_t count) {
    if (args.size() < from + count) {
      return false;
    }
    for (std::size_t i = 0; i < count; ++i) {
      if (!parse_real(args[from + i], &c.values[i])) {
        return false;
      }
    }
    return true;
  };
  bool ok = true;
  std::size_t used = 0;
  switch (f) {
    case Function::kSetGoal:
      ok = reals(0, 2);
      used = 2;
      break;
    case Function::kAddObstacle:
      if (!args.empty() && args[0] == "cylinder") {
        c.obstacle_kind = 0;
        ok = reals(1, 3);
        c.values[3] = c.values[2];
        used = 4;
      } else if (!args.empty() && args[0] == "ellipse") {
        c.obstacle_kind = 1;
        ok = reals(1, 5);
        used = 6;
      } else {
        ok = false;
      }
      break;
    case Function::kSetMode:
      c.count = config::kDefaultNavigationIterations;
      if (args.empty()) {
        ok = false;
      } else if (args[0] == "idle" || args[0] == "reactive" || args[0] == "go_to_goal") {
        c.mode = args[0] == "idle" ? 0U : (args[0] == "reactive" ? 1U : 2U);
        ok = args.size() < 2 || parse_count(args[1], &c.count);
        used = args.size() < 2 ? 1 : 2;
      } else {
        ok = false;
      }
      break;
    case Function::kSetFilter:
      if (!parse_filter(args, &c.filter, error)) {
        return false;
      }
      used = args.size();
      break;
    case Function::kSetRangeMap: {
      std::uint32_t level = 0;
      ok = args.size() >= 2 && parse_count(args[0], &level) && level <= 255U &&
           parse_real(args[1], &c.values[0]);
      c.level_px = static_cast<std::uint8_t>(level);
      used = 2;
      break;
    }
    case Function::kSetLandmarks:
      ok = !args.empty() && parse_count(args[0], &c.count);
      used = 1;
      break;
    case Function::kSetPoseMargin:
      ok = reals(0, 1);
      used = 1;
      break;
    case Function::kSetPose:
      ok = reals(0, 3) && (args.size() == 3 || (args.size() == 6 && reals(0, 6)));
      used = args.size();
      break;
    case Function::kSetWorkspace:
      ok = reals(0, 4);
      used = 4;
      break;
    case Function::kAddLandmark:
      ok = reals(0, 3);
      used = 3;
      break;
    case Function::kAddLineLandmark:
      ok = reals(0, 4) && (args.size() == 4 || (args.size() == 5 && reals(0, 5)));
      used = args.size();
      break;
    case Function::kNoOp:
    case Function::kClearObstacles:
    case Function::kListObstacles:
    case Function::kStop:
    case Function::kRequestRangeMap:
    case Function::kClearLandmarks:
    case Function::kClearSafeMode:
      break;
  }
  if (!ok || used != args.size()) {
    *error = std::string("usage: ") + usage_of(f);
    return false;
  }
  out->command = c;
  return true;
}

bool parse_script_text(const std::string& text, const std::string& name,
                       std::vector<ScriptedCommand>* out, std::string* error) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  double last_s = 0.0;
  std::vector<ScriptedCommand> parsed;
  while (std::getline(in, line)) {
    ++number;
    const std::size_t hash = line.find('#');
    std::istringstream words_in(line.substr(0, hash));
    std::vector<std::string> words;
    for (std::string w; words_in >> w;) {
      words.push_back(w);
    }
    if (words.empty()) {
      continue;
    }
    ScriptedCommand c;
    const std::string where = name + ":" + std::to_string(number) + ": ";
    if (!parse_real(words[0], &c.time_s) || !std::isfinite(c.time_s) || c.time_s < 0.0) {
      *error = where + "a line starts with its time in seconds (>= 0), not '" + words[0] + "'";
      return false;
    }
    if (c.time_s < last_s) {
      *error = where + "times must not decrease";
      return false;
    }
    last_s = c.time_s;
    std::string problem;
    if (!parse_command_words(std::vector<std::string>(words.begin() + 1, words.end()), &c,
                             &problem)) {
      *error = where + problem;
      return false;
    }
    c.text = line;
    c.line = number;
    parsed.push_back(c);
  }
  *out = parsed;
  return true;
}

bool parse_script(const std::string& path, std::vector<ScriptedCommand>* out, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open the script";
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  return parse_script_text(text.str(), path, out, error);
}

}  // namespace rovernav::ground
