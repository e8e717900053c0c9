#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fsw/config/config.hpp"
#include "replay/replay.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

namespace {

const std::string kExample = std::string(ROVERNAV_TEST_DATA_DIR) + "/replay/steps.csv";
const char* const kHeader =
    "step,dphi_left_rad,dphi_right_rad,vision_dx_m,vision_dy_m,vision_dtheta_rad\n";

struct Result {
  int status;
  std::string out;
  std::string err;
};

Result replay(std::vector<std::string> args) {
  args.insert(args.begin(), "rovernav-replay");
  std::vector<const char*> argv;
  for (const std::string& a : args) {
    argv.push_back(a.c_str());
  }
  std::ostringstream out, err;
  const int status = rovernav::replay::run(static_cast<int>(argv.size()), argv.data(), out, err);
  return {status, out.str(), err.str()};
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

bool exists(const std::string& path) {
  return std::ifstream(path).good();
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      cells.push_back(cell);
    }
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST_GROUP(ReplayCommand) {
  std::string dir;
  void setup() override {
    char pattern[] = "/tmp/rovernav_replay_test_XXXXXX";
    const char* made = mkdtemp(pattern);
    CHECK(made != nullptr);
    dir = made;
  }
  void teardown() override {
    const std::string cmd = "rm -rf '" + dir + "'";
    CHECK(std::system(cmd.c_str()) == 0);
  }
  std::string path(const char* name) const {
    return dir + "/" + name;
  }
  // A steps file of the header and the given rows.
  std::string steps(const std::string& rows) const {
    const std::string p = path("steps.csv");
    write_file(p, std::string(kHeader) + rows);
    return p;
  }
};

TEST(ReplayCommand, ExampleDriveFollowsVisionAndRejectsTheOutlier) {
  // GIVEN the example: 12 steps (20 cm drives, 10-degree turns) whose wheels report 10 % more
  // than the rover moved, exact vision motions, one 0.5 m outlier at step 8, none at 4 and 10
  const std::string out = path("states.csv");
  // WHEN replayed with gains that trust vision (G = 0.3)
  const Result r = replay({"--input", kExample, "--gains", "0.3,0.3,0.3", "--out", out});
  LONGS_EQUAL(0, r.status);
  // THEN the output has the header and one row per step with the vision outcome
  const auto rows = read_csv(out);
  LONGS_EQUAL(13, rows.size());
  STRCMP_EQUAL("step,x_m,y_m,theta_rad,p_xx,p_yy,p_tt,dr_x_m,dr_y_m,dr_theta_rad,vision",
               read_file(out).substr(0, read_file(out).find('\n')).c_str());
  const char* expected_vision[12] = {"used", "used",     "used", "none", "used", "used",
                                     "used", "rejected", "used", "none", "used", "used"};
  for (int i = 1; i <= 12; ++i) {
    LONGS_EQUAL(11, rows[i].size());
    LONGS_EQUAL(i, std::atoi(rows[i][0].c_str()));
    STRCMP_EQUAL(expected_vision[i - 1], rows[i][10].c_str());
  }
  // AND the filter ends near the truth (1.516210, 0.406267, 0.349066; tests/data/README.md); the
  // remaining error is mostly step 8's slip, which the rejected outlier could not correct
  const double x = std::atof(rows[12][1].c_str());
  const double y = std::atof(rows[12][2].c_str());
  const double filter_error_m = std::hypot(x - 1.516210, y - 0.406267);
  CHECK(filter_error_m < 0.03);
  // AND dead reckoning is the wheel integration alone (drives and turns in place only here)
  const double r_m = rovernav::config::kWheelRadiusM;
  const double b_m = rovernav::config::kHalfWheelBaseM;
  const auto input = read_csv(kExample);
  double dx = 0.0, dy = 0.0, dt = 0.0;
  for (std::size_t i = 1; i < input.size(); ++i) {
    const double dl = std::atof(input[i][1].c_str());
    const double dr = std::atof(input[i][2].c_str());
    if (dl == dr) {
      dx += r_m * dl * std::cos(dt);
      dy += r_m * dl * std::sin(dt);
    } else {
      dt += r_m * (dr - dl) / (2.0 * b_m);
    }
  }
  DOUBLES_EQUAL(dx, std::atof(rows[12][7].c_str()), 1e-8);
  DOUBLES_EQUAL(dy, std::atof(rows[12][8].c_str()), 1e-8);
  DOUBLES_EQUAL(dt, std::atof(rows[12][9].c_str()), 1e-8);
  CHECK(std::hypot(dx - 1.516210, dy - 0.406267) > 4.0 * filter_error_m);
  // AND the summary line says so
  CHECK(r.out.find("vision used 9, rejected 1") != std::string::npos);
}

TEST(ReplayCommand, NoGateUsesTheOutlier) {
  const std::string out = path("states.csv");
  const Result r = replay({"--input", kExample, "--no-gate", "--out", out});
  LONGS_EQUAL(0, r.status);
  const auto rows = read_csv(out);
  STRCMP_EQUAL("used", rows[8][10].c_str());
}

TEST(ReplayCommand, VarianceAndCovarianceColumnsFollowTheOptions) {
  // GIVEN one turn in place of psi = 2 rad and no vision  WHEN replayed with --q, --p0, --start
  const std::string in = steps("0,-2,2,,,\n");
  const std::string out = path("states.csv");
  const Result r = replay({"--input", in, "--q", "0.001,0.002,0.003", "--p0", "0.1,0.2,0.3",
                           "--start", "1,2,0.5", "--r", "1e-4,1e-4,1e-4", "--out", out});
  LONGS_EQUAL(0, r.status);
  // THEN the pose turned in place and P = P0 + Q psi (F = 0 for a turn in place)
  const auto rows = read_csv(out);
  DOUBLES_EQUAL(1.0, std::atof(rows[1][1].c_str()), 1e-12);
  DOUBLES_EQUAL(2.0, std::atof(rows[1][2].c_str()), 1e-12);
  DOUBLES_EQUAL(0.5 + 2.0 * rovernav::config::kWheelRadiusM / rovernav::config::kHalfWheelBaseM,
                std::atof(rows[1][3].c_str()), 1e-9);
  DOUBLES_EQUAL(0.102, std::atof(rows[1][4].c_str()), 1e-12);
  DOUBLES_EQUAL(0.204, std::atof(rows[1][5].c_str()), 1e-12);
  DOUBLES_EQUAL(0.306, std::atof(rows[1][6].c_str()), 1e-12);
  STRCMP_EQUAL("none", rows[1][10].c_str());
}

TEST(ReplayCommand, BadRowsExitNonZeroNamingTheLineAndWriteNothing) {
  // GIVEN an existing output file and, one at a time, inputs broken on line 3
  const std::string out = path("states.csv");
  const char* broken[] = {
      "1,1,1,,,\n2,1,1,0.1,0.0\n",        // a missing column
      "1,1,1,,,\n2,1,abc,,,\n",           // not a number
      "1,1,1,,,\n2,1,1,0.1,,\n",          // vision cells half empty
      "1,1,1,,,\n2,1,nan,,,\n",           // not finite
      "1,1,1,,,\n1,1,1,,,\n",             // step does not increase
      "1,1,1,,,\nx,1,1,,,\n",             // step not an integer
      "1,1,1,,,\n2,1,1,0.1,0.1,0.1,7\n",  // an extra column
  };
  for (const char* rows : broken) {
    write_file(out, "old\n");
    const std::string in = steps(rows);
    const Result r = replay({"--input", in, "--out", out});
    // THEN the exit status is 1, the message names file and line, and the output is untouched
    LONGS_EQUAL(rovernav::replay::kExitBadInput, r.status);
    CHECK_TEXT(r.err.find(in + ":3:") != std::string::npos, r.err.c_str());
    STRCMP_EQUAL("old\n", read_file(out).c_str());
  }
}

TEST(ReplayCommand, BadHeaderAndMissingFileAreInputErrors) {
  const std::string out = path("states.csv");
  const std::string in = path("steps.csv");
  write_file(in, "step,dphi_left_rad,dphi_right_rad\n1,1,1\n");
  Result r = replay({"--input", in, "--out", out});
  LONGS_EQUAL(rovernav::replay::kExitBadInput, r.status);
  CHECK(r.err.find(in + ":1:") != std::string::npos);
  r = replay({"--input", path("absent.csv"), "--out", out});
  LONGS_EQUAL(rovernav::replay::kExitBadInput, r.status);
  CHECK(r.err.find("absent.csv") != std::string::npos);
  CHECK_FALSE(exists(out));
}

TEST(ReplayCommand, BadOptionsAreUsageErrors) {
  // GIVEN a valid input  WHEN an option is bad  THEN exit 2, a message, and no output file
  const std::string in = steps("1,1,1,,,\n");
  const std::string out = path("states.csv");
  const std::vector<std::vector<std::string>> bad = {
      {"--wheel-radius", "0"},
      {"--wheel-radius", "-0.1"},
      {"--half-base", "x"},
      {"--q", "1e-4,-1e-4,1e-4"},
      {"--r", "1e-4,1e-4,-1e-4"},
      {"--p0", "-1,0,0"},
      {"--gains", "1,2"},
      {"--r", "1e-4,1e-4,1e-4", "--gains", "1,1,1"},
      {"--q", "0,1e-4,1e-4"},  // with the default gains, R_X = G^2 * 0 = 0
      {"--bogus"},
  };
  for (const auto& extra : bad) {
    std::vector<std::string> args = {"--input", in, "--out", out};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = replay(args);
    LONGS_EQUAL(rovernav::replay::kExitUsage, r.status);
    CHECK(!r.err.empty());
    CHECK_FALSE(exists(out));
  }
  LONGS_EQUAL(rovernav::replay::kExitUsage, replay({"--input", in}).status);
  LONGS_EQUAL(rovernav::replay::kExitUsage, replay({"--out", out}).status);
}

TEST(ReplayCommand, HelpDescribesEveryOptionAndBothFormats) {
  const Result r = replay({"--help"});
  LONGS_EQUAL(0, r.status);
  for (const char* word :
       {"--input", "--out", "--wheel-radius", "--half-base", "--q", "--r", "--gains", "--start",
        "--p0", "--no-gate", kHeader,
        "step,x_m,y_m,theta_rad,p_xx,p_yy,p_tt,dr_x_m,dr_y_m,dr_theta_rad,vision", "used",
        "rejected", "none"}) {
    std::string w = word;
    if (!w.empty() && w.back() == '\n') {
      w.pop_back();
    }
    CHECK_TEXT(r.out.find(w) != std::string::npos, w.c_str());
  }
  LONGS_EQUAL(0, replay({"-h"}).status);
}

TEST(ReplayCommand, UnwritableOutputLeavesNothingBehind) {
  const std::string in = steps("1,1,1,,,\n");
  const Result r = replay({"--input", in, "--out", path("no_such_dir/states.csv")});
  LONGS_EQUAL(rovernav::replay::kExitOutputFailed, r.status);
  CHECK(r.err.find("no_such_dir/states.csv") != std::string::npos);
}
