// The replay command's input reader (steps_csv.hpp).
#include "replay/steps_csv.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>

#include "fsw/config/estimation_config.hpp"
#include "tools/common/csv.hpp"

namespace rovernav::replay {

namespace {

constexpr const char* kProgram = "rovernav-replay";

using tools::trim;

// A finite number written out in full (blanks around it aside), or nothing.
std::optional<double> parse_cell(const std::string& text) {
  double v = 0.0;
  if (!tools::parse_number(trim(text), &v)) {
    return std::nullopt;
  }
  return v;
}

std::optional<long long> parse_integer(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty()) {
    return std::nullopt;
  }
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(t.c_str(), &end, 10);
  if (end != t.c_str() + t.size() || errno == ERANGE) {
    return std::nullopt;
  }
  return v;
}

}  // namespace

bool read_steps(std::istream& in, const std::string& name, std::vector<Step>* steps,
                std::ostream& err) {
  std::string line;
  long long line_no = 0;
  auto fail = [&](const std::string& what) {
    err << kProgram << ": " << name << ":" << line_no << ": " << what << "\n";
    return false;
  };
  if (!std::getline(in, line)) {
    line_no = 1;
    return fail("empty file; expected the header " + std::string(kStepsHeader));
  }
  line_no = 1;
  if (trim(line) != kStepsHeader) {
    return fail("header must be exactly " + std::string(kStepsHeader) + ", got '" + trim(line) +
                "'");
  }
  static const std::array<const char*, 6> kColumns = {
      "step", "dphi_left_rad", "dphi_right_rad", "vision_dx_m", "vision_dy_m", "vision_dtheta_rad"};
  const double limit_rad = config::kEstimationMaxWheelRotationPerCallRad;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) {
      continue;  // blank lines (e.g. at the end) carry nothing
    }
    const std::vector<std::string> cells = tools::split_fields(trim(line));
    if (cells.size() != kColumns.size()) {
      return fail("expected " + std::to_string(kColumns.size()) + " columns, found " +
                  std::to_string(cells.size()));
    }
    Step s{};
    const std::optional<long long> step = parse_integer(cells[0]);
    if (!step) {
      return fail("column step: not an integer: '" + trim(cells[0]) + "'");
    }
    if (!steps->empty() && *step <= steps->back().step) {
      return fail("column step: " + std::to_string(*step) + " does not increase");
    }
    s.step = *step;
    for (std::size_t c = 1; c <= 2; ++c) {
      const std::optional<double> v = parse_cell(cells[c]);
      if (!v) {
        return fail(std::string("column ") + kColumns[c] + ": not a number: '" + trim(cells[c]) +
                    "'");
      }
      if (std::fabs(*v) > limit_rad) {
        return fail(std::string("column ") + kColumns[c] + ": more than " +
                    std::to_string(limit_rad) + " rad in one step");
      }
      (c == 1 ? s.dphi_left_rad : s.dphi_right_rad) = *v;
    }
    int empty = 0;
    double vision[3] = {0.0, 0.0, 0.0};
    for (std::size_t c = 3; c < 6; ++c) {
      if (trim(cells[c]).empty()) {
        ++empty;
        continue;
      }
      const std::optional<double> v = parse_cell(cells[c]);
      if (!v) {
        return fail(std::string("column ") + kColumns[c] + ": not a number: '" + trim(cells[c]) +
                    "'");
      }
      vision[c - 3] = *v;
    }
    if (empty != 0 && empty != 3) {
      return fail("the three vision cells must all be numbers or all be empty");
    }
    s.has_vision = empty == 0;
    s.vision = geometry::Pose2{vision[0], vision[1], vision[2]};
    steps->push_back(s);
  }
  if (in.bad()) {
    return fail("read error");
  }
  return true;
}

bool read_steps_file(const std::string& path, std::vector<Step>* steps, std::ostream& err) {
  std::ifstream in(path);
  if (!in) {
    err << kProgram << ": " << path << ": cannot open for reading\n";
    return false;
  }
  return read_steps(in, path, steps, err);
}

}  // namespace rovernav::replay
