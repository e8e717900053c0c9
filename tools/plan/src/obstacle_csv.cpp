#include "tools/plan/obstacle_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "fsw/geometry/pose2.hpp"
#include "tools/common/csv.hpp"

namespace rovernav::tools::plan {

namespace {

const char* const kHeader = "kind,x_m,y_m,a_m,b_m,tilt_deg";
const char* const kColumns[] = {"kind", "x_m", "y_m", "a_m", "b_m", "tilt_deg"};

}  // namespace

bool parse_obstacles_csv(const std::string& text, const std::string& name,
                         std::vector<ObstacleRow>* rows, std::string* error) {
  rows->clear();
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  bool header_seen = false;
  auto fail = [&](const std::string& what) {
    *error = name + ":" + std::to_string(line_no) + ": " + what;
    rows->clear();
    return false;
  };
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') {
      continue;
    }
    if (!header_seen) {
      if (line != kHeader) {
        return fail(std::string("the header must be '") + kHeader + "', got '" + line + "'");
      }
      header_seen = true;
      continue;
    }
    std::vector<std::string> f = split_fields(line);
    for (std::string& field : f) {
      field = trim(field);
    }
    if (f.size() != 6) {
      return fail("expected 6 comma-separated fields (" + std::string(kHeader) + "), got " +
                  std::to_string(f.size()));
    }
    double v[6] = {0, 0, 0, 0, 0, 0};
    const bool cylinder = f[0] == "cylinder";
    if (!cylinder && f[0] != "ellipse") {
      return fail("unknown kind '" + f[0] + "' (expected cylinder or ellipse)");
    }
    for (int c = 1; c < 6; ++c) {
      const bool optional = cylinder && c >= 4;  // a cylinder's b_m and tilt_deg may be empty
      if (optional && f[c].empty()) {
        continue;
      }
      if (!parse_number(f[c], &v[c])) {
        return fail(std::string(kColumns[c]) + " '" + f[c] + "' is not a finite number");
      }
    }
    for (int c = 3; c <= 4; ++c) {
      if (v[c] < 0.0) {
        return fail(std::string(kColumns[c]) + " is negative (" + f[c] +
                    "): sizes are semi-axes in metres, > 0");
      }
    }
    if (!(v[3] > 0.0)) {
      return fail("a_m must be > 0 (got " + f[3] + ")");
    }
    planning::Obstacle o{};
    if (cylinder) {
      o = planning::make_cylinder(v[1], v[2], v[3]);
    } else {
      if (!(v[4] > 0.0)) {
        return fail("b_m must be > 0 for an ellipse (got " + f[4] + ")");
      }
      if (v[4] > v[3]) {
        return fail("b_m (" + f[4] + ") > a_m (" + f[3] +
                    "): a_m is the semi-major axis, so a_m >= b_m");
      }
      // Whole turns dropped first (exact), so that no finite tilt overflows in radians.
      const double tilt_deg = std::fmod(v[5], 360.0);
      o = planning::make_ellipse(v[1], v[2], v[3], v[4], tilt_deg * geometry::kPi / 180.0);
    }
    rows->push_back(ObstacleRow{o, line_no});
  }
  if (!header_seen) {
    line_no = 1;
    return fail(std::string("empty file: the header must be '") + kHeader + "'");
  }
  return true;
}

bool read_obstacles_csv(const std::string& path, std::vector<ObstacleRow>* rows,
                        std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot open " + path + ": " + std::strerror(errno);
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    *error = "cannot read " + path;
    return false;
  }
  return parse_obstacles_csv(text.str(), path, rows, error);
}

}  // namespace rovernav::tools::plan
