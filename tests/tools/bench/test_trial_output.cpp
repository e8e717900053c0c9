#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tools/bench/trial_output.hpp"

// CppUTest last: its leak detector redefines operator new for what follows.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::bench;
namespace fs = std::filesystem;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A made-up trial: truth along a curve, the filter 5 cm off, dead reckoning drifting away.
std::vector<TrialRecord> sample_records(int n) {
  std::vector<TrialRecord> records;
  for (int i = 0; i <= n; ++i) {
    const double s = 0.2 * i;
    const geometry::Pose2 truth{1.0 + s, 1.0 + 0.5 * std::sin(s), 0.1 * i};
    const geometry::Pose2 filter{truth.x_m + 0.03, truth.y_m - 0.04, truth.theta_rad};
    const geometry::Pose2 dr{truth.x_m + 0.02 * i, truth.y_m + 0.01 * i, truth.theta_rad};
    records.push_back(TrialRecord{i, truth, filter, dr, 1e-3, 2e-3, 1e-4,
                                  i % 3 == 0 ? "forward" : "turn_left", i == 4 ? "failed" : "ok"});
  }
  return records;
}

class Scratch {
 public:
  Scratch() {
    std::string pattern = (fs::temp_directory_path() / "bench-out-XXXXXX").string();
    std::vector<char> buf(pattern.begin(), pattern.end());
    buf.push_back('\0');
    path_ = mkdtemp(buf.data());
  }
  ~Scratch() { fs::remove_all(path_); }
  std::string file(const char* name) const { return (fs::path(path_) / name).string(); }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(path_), {}));
  }

 private:
  std::string path_;
};

bool is_png(const std::string& path, std::size_t min_bytes) {
  const std::string data = read_text(path);
  return data.size() >= min_bytes && data.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

}  // namespace

TEST_GROUP(BenchTrialOutput){};

TEST(BenchTrialOutput, TrialCsvHasTheHeaderAndOneLinePerIteration) {
  Scratch dir;
  std::string error;
  auto records = sample_records(5);
  // iteration 2 measured a motion: registration's pairs and the filter's scale on R end its line
  records[2].motion_measured = true;
  records[2].registration_matches = 812;
  records[2].vision_noise_scale = 0.379;
  // and a lost filter fixed its heading and position on a wall
  records[2].landmark_fixes = 2;
  records[2].relocalised = true;
  CHECK_TRUE(write_trial_csv(dir.file("trial.csv"), records, &error));
  std::istringstream lines(read_text(dir.file("trial.csv")));
  std::string line;
  std::getline(lines, line);
  STRCMP_EQUAL(
      "iteration,true_x_m,true_y_m,true_theta_rad,filter_x_m,filter_y_m,filter_theta_rad,dr_x_m,"
      "dr_y_m,dr_theta_rad,p_xx_m2,p_yy_m2,p_tt_rad2,step,vision,vision_dx_m,vision_dy_m,"
      "vision_dtheta_rad,wheel_dx_m,wheel_dy_m,wheel_dtheta_rad,true_dx_m,true_dy_m,"
      "true_dtheta_rad,registration_matches,vision_noise_scale,landmark_fixes,relocalised",
      line.c_str());
  int count = 0;
  while (std::getline(lines, line)) {
    ++count;
    if (count == 3) {
      CHECK_TRUE(line.size() > 10);
      STRCMP_EQUAL(",812,0.379,2,1", line.substr(line.size() - 14).c_str());
    }
    if (count == 5) {
      // iteration 4: truth x = 1.8, filter x = 1.83, dr x = 1.88, vision failed
      STRCMP_CONTAINS("4,1.800000,", line.c_str());
      STRCMP_CONTAINS(",1.830000,", line.c_str());
      // and no motion was measured: eleven empty fields, then no landmark fixes, no relocalisation
      STRCMP_CONTAINS(",0.001,0.002,0.0001,turn_left,failed,,,,,,,,,,,,0,0", line.c_str());
    }
  }
  LONGS_EQUAL(6, count);
  LONGS_EQUAL(1, dir.entries());  // no temp file left behind
}

TEST(BenchTrialOutput, MotionErrorsCountOnlyTheRegistrationsTheFilterUsed) {
  // GIVEN three records with measured motions: two used (vision 3 cm and 4 cm long, 0.01 rad
  // left; wheels 6 cm long), one rejected (wildly off), and one record without a motion
  std::vector<TrialRecord> records = sample_records(3);
  const geometry::Pose2 truth{0.14, 0.0, 0.2};
  for (int i = 1; i <= 3; ++i) {
    records[i].motion_measured = true;
    records[i].true_motion = truth;
    records[i].vision = i == 3 ? "rejected" : "used";
    records[i].vision_motion = {0.14 + (i == 1 ? 0.03 : 0.04), 0.0, 0.21};
    records[i].wheel_motion = {0.20, 0.0, 0.2};
  }
  records[3].vision_motion = {1.0, 1.0, 1.0};
  // WHEN they are summarised  THEN only the two used ones count
  const MotionErrorStats m = summarize_motion_errors(records);
  LONGS_EQUAL(2, m.steps);
  DOUBLES_EQUAL(std::sqrt((0.03 * 0.03 + 0.04 * 0.04) / 2.0), m.vision_dx_rms_m, 1e-12);
  DOUBLES_EQUAL(0.0, m.vision_dy_rms_m, 1e-12);
  DOUBLES_EQUAL(0.01, m.vision_dtheta_rms_rad, 1e-12);
  DOUBLES_EQUAL(0.06, m.wheel_dx_rms_m, 1e-12);
  // AND the heading bias is kept by the step before: record 0 drove, record 1 turned left
  LONGS_EQUAL(1, m.kind_steps[0]);
  DOUBLES_EQUAL(0.01, m.vision_dtheta_mean_rad[0], 1e-12);
  LONGS_EQUAL(1, m.kind_steps[1]);
  DOUBLES_EQUAL(0.01, m.vision_dtheta_mean_rad[1], 1e-12);
  LONGS_EQUAL(0, m.kind_steps[2]);
  // AND both used ones fall in the first capture bin: the wheels' heading was exact
  LONGS_EQUAL(2, m.miss_steps[0]);
  DOUBLES_EQUAL(0.01, m.miss_vision_dtheta_rms_rad[0], 1e-12);
  LONGS_EQUAL(0, m.miss_steps[1]);
  LONGS_EQUAL(0, m.miss_steps[2]);
  // and the CSV holds the header and one line per trial
  Scratch dir;
  std::string error;
  CHECK_TRUE(write_motion_error_csv(dir.file("m.csv"), {{"reactive", m}}, &error));
  const std::string text = read_text(dir.file("m.csv"));
  STRCMP_CONTAINS(
      "trial,steps,vision_dx_rms_m,vision_dy_rms_m,vision_dtheta_rms_rad,wheel_dx_rms_m,"
      "wheel_dy_rms_m,wheel_dtheta_rms_rad,forward_steps,forward_vision_dtheta_mean_rad,"
      "turn_left_steps,turn_left_vision_dtheta_mean_rad,turn_right_steps,"
      "turn_right_vision_dtheta_mean_rad,miss_below_0.04_rad_steps,"
      "miss_below_0.04_rad_vision_dtheta_rms_rad,miss_0.04_to_0.08_rad_steps,"
      "miss_0.04_to_0.08_rad_vision_dtheta_rms_rad,miss_from_0.08_rad_steps,"
      "miss_from_0.08_rad_vision_dtheta_rms_rad\nreactive,2,0.03536,0.00000,0.01000,0.06000,",
      text.c_str());
  STRCMP_CONTAINS(",1,0.010000,1,0.010000,0,,2,0.01000,0,,0,\n", text.c_str());
  CHECK_FALSE(write_motion_error_csv(dir.file("bad.csv"), {{"a,b", m}}, &error));
  STRCMP_CONTAINS("a,b", error.c_str());
  LONGS_EQUAL(1, dir.entries());
}

TEST(BenchTrialOutput, MotionErrorsBinTheRegistrationsByHowFarThePredictionMissedTheTurn) {
  // GIVEN seven used registrations of a true heading change 0 (one of +3.13 rad), whose
  // predictions missed it by 0.01, 0.0399, a wrapped 0.0232 (-3.13 against +3.13), exactly
  // 0.04, -0.07, exactly 0.08 and -0.09 rad, and whose registrations erred by the values below
  std::vector<TrialRecord> records = sample_records(7);
  const double true_rad[7] = {0.0, 0.0, 3.13, 0.0, 0.0, 0.0, 0.0};
  const double prediction_rad[7] = {0.01, 0.0399, -3.13, 0.04, -0.07, 0.08, -0.09};
  const double vision_error_rad[7] = {0.002, 0.004, -0.003, 0.01, 0.03, 0.05, -0.07};
  for (int i = 1; i <= 7; ++i) {
    records[i].motion_measured = true;
    records[i].vision = "used";
    records[i].true_motion = {0.14, 0.0, true_rad[i - 1]};
    records[i].wheel_motion = {0.14, 0.0, prediction_rad[i - 1]};
    records[i].vision_motion = {0.14, 0.0, true_rad[i - 1] + vision_error_rad[i - 1]};
  }
  // WHEN they are summarised  THEN three fall under 0.04 rad, two at 0.04-0.08 (0.04 itself
  // included), two from 0.08 (0.08 itself included), each bin with the rms of its errors
  const MotionErrorStats m = summarize_motion_errors(records);
  LONGS_EQUAL(3, m.miss_steps[0]);
  DOUBLES_EQUAL(std::sqrt((0.002 * 0.002 + 0.004 * 0.004 + 0.003 * 0.003) / 3.0),
                m.miss_vision_dtheta_rms_rad[0], 1e-9);
  LONGS_EQUAL(2, m.miss_steps[1]);
  DOUBLES_EQUAL(std::sqrt((0.01 * 0.01 + 0.03 * 0.03) / 2.0), m.miss_vision_dtheta_rms_rad[1],
                1e-9);
  LONGS_EQUAL(2, m.miss_steps[2]);
  DOUBLES_EQUAL(std::sqrt((0.05 * 0.05 + 0.07 * 0.07) / 2.0), m.miss_vision_dtheta_rms_rad[2],
                1e-9);
}

TEST(BenchTrialOutput, BadFieldsAndBadPathsFailClearlyWithoutPartialFiles) {
  Scratch dir;
  std::string error;
  auto records = sample_records(2);
  records[1].step = "turn,left";
  CHECK_FALSE(write_trial_csv(dir.file("trial.csv"), records, &error));
  STRCMP_CONTAINS("iteration 1", error.c_str());
  LONGS_EQUAL(0, dir.entries());
  CHECK_FALSE(write_trial_csv("/nonexistent-dir/trial.csv", sample_records(1), &error));
  STRCMP_CONTAINS("/nonexistent-dir/trial.csv", error.c_str());
}

TEST(BenchTrialOutput, SummaryComputesErrorsAndDistance) {
  // GIVEN three iterations with known errors: filter 5 cm each time, DR 0, 0.5, 1.0 m
  std::vector<TrialRecord> r(3);
  for (int i = 0; i < 3; ++i) {
    r[i].iteration = i;
    r[i].truth = geometry::Pose2{1.0 + 0.2 * i, 2.0, 0.0};
    r[i].filter = geometry::Pose2{r[i].truth.x_m + 0.03, 2.04, 0.0};
    r[i].dead_reckoned = geometry::Pose2{r[i].truth.x_m, 2.0 + 0.5 * i, 0.0};
  }
  const TableRow row = summarize_trial("reactive", r, "n/a", 0);
  LONGS_EQUAL(2, row.iterations);
  DOUBLES_EQUAL(0.4, row.distance_m, 1e-12);
  DOUBLES_EQUAL(0.05, row.filter_max_m, 1e-12);
  DOUBLES_EQUAL(0.05, row.filter_mean_m, 1e-12);
  DOUBLES_EQUAL(1.0, row.dr_max_m, 1e-12);
  DOUBLES_EQUAL(0.5, row.dr_mean_m, 1e-12);
  DOUBLES_EQUAL(1.0, row.final_dr_m, 1e-12);
  DOUBLES_EQUAL(0.05, row.final_filter_m, 1e-12);
}

TEST(BenchTrialOutput, TableCsvAndTerminalTableShowThePaperBeside) {
  Scratch dir;
  std::string error;
  std::vector<TableRow> rows = {
      summarize_trial("reactive", sample_records(80), "n/a", 0),
      summarize_trial("obstructed", sample_records(69), "yes", 1),
  };
  CHECK_TRUE(write_table_csv(dir.file("table.csv"), rows, &error));
  const std::string text = read_text(dir.file("table.csv"));
  STRCMP_CONTAINS(
      "trial,iterations,distance_m,filter_max_m,filter_mean_m,dr_max_m,dr_mean_m,final_filter_m,"
      "final_dr_m,goal_reached,collisions\nreactive,80,",
      text.c_str());
  STRCMP_CONTAINS(",yes,1\n", text.c_str());
  // The terminal table carries the paper's figures for the same trials.
  std::FILE* f = std::tmpfile();
  print_table(f, rows);
  std::rewind(f);
  char buf[4096] = {};
  const std::size_t n = std::fread(buf, 1, sizeof(buf) - 1, f);
  std::fclose(f);
  const std::string printed(buf, n);
  STRCMP_CONTAINS("0.68/0.38", printed.c_str());
  STRCMP_CONTAINS("2.83/1.34", printed.c_str());
  STRCMP_CONTAINS("1.09/0.59", printed.c_str());
  STRCMP_CONTAINS("0.05/0.05", printed.c_str());
}

TEST(BenchTrialOutput, PlotsArePngFilesMadeByGnuplot) {
  Scratch dir;
  std::string error;
  TrajectoryPlot plot;
  plot.title = "test trajectory (it's to scale)";
  plot.rocks = {sim::Rock{3.0, 2.0, 0.3, 0.2}, sim::Rock{5.0, 1.0, 0.1, 0.03}};
  plot.obstacles = {ObstacleEllipse{3.0, 2.0, 0.5, 0.35, 0.4}};
  plot.has_goal = true;
  plot.goal_x_m = 8.0;
  plot.goal_y_m = 3.0;
  const auto records = sample_records(30);
  const bool made = plot_trajectories(dir.file("trajectory.png"), records, plot, &error);
  if (!made) {
    FAIL(error.c_str());
  }
  CHECK_TRUE(is_png(dir.file("trajectory.png"), 10000));
  CHECK_TRUE(plot_errors(dir.file("error.png"), records, "position error", &error));
  CHECK_TRUE(is_png(dir.file("error.png"), 5000));
  LONGS_EQUAL(2, dir.entries());
  // An unwritable destination fails with its name and leaves nothing.
  CHECK_FALSE(plot_errors("/nonexistent-dir/e.png", records, "x", &error));
  STRCMP_CONTAINS("/nonexistent-dir/e.png", error.c_str());
  CHECK_FALSE(plot_errors(dir.file("empty.png"), {}, "x", &error));
  STRCMP_CONTAINS("no records", error.c_str());
  // The capture plot needs a measured motion; with one used and one rejected it is drawn.
  CHECK_FALSE(plot_capture(dir.file("capture.png"), records, "x", &error));
  STRCMP_CONTAINS("measured no motion", error.c_str());
  STRCMP_CONTAINS(dir.file("capture.png").c_str(), error.c_str());
  auto measured = records;
  for (int i : {3, 4}) {
    measured[i].motion_measured = true;
    measured[i].vision = i == 3 ? "used" : "rejected";
    measured[i].true_motion = {0.14, 0.0, 0.05};
    measured[i].wheel_motion = {0.14, 0.0, 0.01};
    measured[i].vision_motion = {0.14, 0.0, 0.03};
  }
  CHECK_TRUE(plot_capture(dir.file("capture.png"), measured, "capture", &error));
  CHECK_TRUE(is_png(dir.file("capture.png"), 5000));
  LONGS_EQUAL(3, dir.entries());
  CHECK_FALSE(plot_capture("/nonexistent-dir/c.png", measured, "x", &error));
  STRCMP_CONTAINS("/nonexistent-dir/c.png", error.c_str());
}

TEST(BenchTrialOutput, RockObstaclesAreTheTallRocksInflated) {
  sim::WorldConfig c;
  c.random_rock_count = 0;
  c.placed_rocks = {sim::Rock{2.0, 2.0, 0.2, 0.15}, sim::Rock{4.0, 2.0, 0.1, 0.05}};
  const sim::World w(c);
  const std::vector<ObstacleEllipse> o = rock_obstacles(w, 0.3);
  LONGS_EQUAL(1, o.size());
  DOUBLES_EQUAL(2.0, o[0].x_m, 0.0);
  DOUBLES_EQUAL(0.5, o[0].a_m, 1e-12);
  DOUBLES_EQUAL(0.5, o[0].b_m, 1e-12);
}

namespace {

// True when every point of the circle's outline lies in one of `ellipses`.
bool circle_covered(const ObstacleEllipse& circle, const std::vector<ObstacleEllipse>& ellipses) {
  for (int k = 0; k < 360; ++k) {
    const double a = k * 3.14159265358979323846 / 180.0;
    const double x = circle.x_m + circle.a_m * std::cos(a);
    const double y = circle.y_m + circle.a_m * std::sin(a);
    bool inside = false;
    for (const ObstacleEllipse& e : ellipses) {
      // A hair of slack: the outline's own points lie on the bounding ellipse.
      const ObstacleEllipse grown{e.x_m, e.y_m, e.a_m + 1e-9, e.b_m + 1e-9, e.tilt_rad};
      inside = inside || ellipse_contains(grown, x, y);
    }
    if (!inside) {
      return false;
    }
  }
  return true;
}

}  // namespace

TEST(BenchTrialOutput, ARowOfRocksIsHeldByAnEllipseOfItsLength) {
  // GIVEN a row of five circles of 0.5 m, 0.3 m apart along Y, 2.2 m long end to end
  std::vector<ObstacleEllipse> row;
  for (int i = 0; i < 5; ++i) {
    row.push_back(ObstacleEllipse{4.0, 1.4 + 0.3 * i, 0.5, 0.5, 0.0});
  }
  // WHEN it is bounded by an ellipse along Y 5 cm longer than the row
  const ObstacleEllipse e = ellipse_of_length(row, 4.0, 2.0, 1.5707963267948966, 1.15);
  // THEN every circle is inside, and the ellipse is wider than a circle, as it must be to hold
  // the end ones: the ellipse of semi-axes (1.1, 0.5) would leave them out
  CHECK(circle_covered(row[0], {e}));
  CHECK(circle_covered(row[2], {e}));
  CHECK(circle_covered(row[4], {e}));
  CHECK_FALSE(circle_covered(row[4], {ObstacleEllipse{4.0, 2.0, 1.1, 0.5, 1.5707963267948966}}));
  CHECK(e.b_m > 0.5);
  // and no wider than it must be: 2 % narrower leaves an end circle out
  CHECK_FALSE(
      circle_covered(row[0], {ObstacleEllipse{e.x_m, e.y_m, e.a_m, 0.98 * e.b_m, e.tilt_rad}}));
  // AND no ellipse of the row's own length holds it
  CHECK(std::isinf(ellipse_of_length(row, 4.0, 2.0, 1.5707963267948966, 1.1).b_m));
}

TEST(BenchTrialOutput, CrowdedRocksAreBoundedByOneEllipse) {
  // GIVEN two circles 5 cm apart edge to edge, a third 3 cm from the second, and one far away
  const std::vector<ObstacleEllipse> circles{{2.0, 2.0, 0.4, 0.4, 0.0},
                                             {2.8, 2.3, 0.4, 0.4, 0.0},
                                             {3.4, 2.9, 0.42, 0.42, 0.0},
                                             {6.0, 1.0, 0.5, 0.5, 0.0}};
  // WHEN an operator bounds those closer than 10 cm
  const std::vector<ObstacleEllipse> merged = merge_crowded(circles, 0.10, {});
  // THEN the first three become one ellipse holding all of them, the far one stays a circle
  LONGS_EQUAL(2, merged.size());
  CHECK(merged[0].a_m >= merged[0].b_m);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(circle_covered(circles[i], {merged[0]}));
  }
  // and it is not much bigger than it must be: the group spans about 2.4 m end to end
  CHECK(merged[0].a_m < 1.6);
  DOUBLES_EQUAL(6.0, merged[1].x_m, 1e-12);
  DOUBLES_EQUAL(0.5, merged[1].a_m, 1e-12);
  DOUBLES_EQUAL(0.5, merged[1].b_m, 1e-12);
}

TEST(BenchTrialOutput, CrowdedRocksStayCirclesWhenTheirEllipseWouldCoverTheGoal) {
  // GIVEN two circles close together and a goal in the notch between their outlines
  const std::vector<ObstacleEllipse> circles{{2.0, 2.0, 0.4, 0.4, 0.0}, {2.85, 2.0, 0.4, 0.4, 0.0}};
  const FreePoint goal{2.425, 2.38};
  CHECK_FALSE(ellipse_contains(circles[0], goal.x_m, goal.y_m));
  CHECK_FALSE(ellipse_contains(circles[1], goal.x_m, goal.y_m));
  // WHEN they are merged with the goal kept free  THEN both stay as they were
  const std::vector<ObstacleEllipse> merged = merge_crowded(circles, 0.10, {goal});
  LONGS_EQUAL(2, merged.size());
  DOUBLES_EQUAL(2.0, merged[0].x_m, 1e-12);
  DOUBLES_EQUAL(2.85, merged[1].x_m, 1e-12);
  // and without the goal to keep free they merge
  LONGS_EQUAL(1, merge_crowded(circles, 0.10, {}).size());
}
