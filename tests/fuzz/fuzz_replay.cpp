// libFuzzer target: arbitrary text through the replay command's input reader
// (replay::read_steps, which read_steps_file calls on the opened file). Asserted for every input:
// - a refusal writes one line "rovernav-replay: in.csv:<line>: <problem>" naming a line the text
//   has;
// - an acceptance writes nothing, gives at most one step per line after the header, steps that
//   increase, finite wheel rotations within kEstimationMaxWheelRotationPerCallRad, finite vision
//   motions (zero where a step has none), and the same steps again from a CSV of them written
//   in full precision.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "fsw/config/estimation_config.hpp"
#include "fuzz_require.hpp"
#include "replay/steps_csv.hpp"

namespace {

using rovernav::replay::Step;

bool same(const std::vector<Step>& a, const std::vector<Step>& b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Step& s = a[i];
    const Step& t = b[i];
    if (s.step != t.step || s.dphi_left_rad != t.dphi_left_rad ||
        s.dphi_right_rad != t.dphi_right_rad || s.has_vision != t.has_vision ||
        s.vision.x_m != t.vision.x_m || s.vision.y_m != t.vision.y_m ||
        s.vision.theta_rad != t.vision.theta_rad) {
      return false;
    }
  }
  return true;
}

std::string csv_of(const std::vector<Step>& steps) {
  std::string out = std::string(rovernav::replay::kStepsHeader) + "\n";
  char line[160];
  for (const Step& s : steps) {
    if (s.has_vision) {
      std::snprintf(line, sizeof line, "%lld,%.17g,%.17g,%.17g,%.17g,%.17g\n", s.step,
                    s.dphi_left_rad, s.dphi_right_rad, s.vision.x_m, s.vision.y_m,
                    s.vision.theta_rad);
    } else {
      std::snprintf(line, sizeof line, "%lld,%.17g,%.17g,,,\n", s.step, s.dphi_left_rad,
                    s.dphi_right_rad);
    }
    out += line;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::size_t lines = 1;
  for (char c : text) {
    lines += c == '\n' ? 1U : 0U;
  }
  std::istringstream in(text);
  std::ostringstream err;
  std::vector<Step> steps;
  if (!rovernav::replay::read_steps(in, "in.csv", &steps, err)) {
    const std::string message = err.str();
    const std::string prefix = "rovernav-replay: in.csv:";
    FUZZ_REQUIRE(message.compare(0, prefix.size(), prefix) == 0);
    FUZZ_REQUIRE(message.find('\n') == message.size() - 1);
    const unsigned long line = std::strtoul(message.c_str() + prefix.size(), nullptr, 10);
    FUZZ_REQUIRE(line >= 1 && line <= lines);
    return 0;
  }
  FUZZ_REQUIRE(err.str().empty());
  FUZZ_REQUIRE(steps.size() < lines);
  const double limit = rovernav::config::kEstimationMaxWheelRotationPerCallRad;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Step& s = steps[i];
    FUZZ_REQUIRE(i == 0 || s.step > steps[i - 1].step);
    FUZZ_REQUIRE(std::isfinite(s.dphi_left_rad) && std::fabs(s.dphi_left_rad) <= limit);
    FUZZ_REQUIRE(std::isfinite(s.dphi_right_rad) && std::fabs(s.dphi_right_rad) <= limit);
    FUZZ_REQUIRE(std::isfinite(s.vision.x_m) && std::isfinite(s.vision.y_m) &&
                 std::isfinite(s.vision.theta_rad));
    FUZZ_REQUIRE(s.has_vision ||
                 (s.vision.x_m == 0.0 && s.vision.y_m == 0.0 && s.vision.theta_rad == 0.0));
  }

  std::istringstream again_in(csv_of(steps));
  std::vector<Step> again;
  FUZZ_REQUIRE(rovernav::replay::read_steps(again_in, "again.csv", &again, err));
  FUZZ_REQUIRE(same(again, steps));
  return 0;
}
