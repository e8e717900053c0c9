// bench-refilter: runs the flight Kalman filter (fsw/estimation) again over trial CSVs that
// rovernav-bench wrote, with the bench's tuning changed, and compares its position error with the
// recorded filter's. Each record's wheel rotations are recovered from its dead-reckoned motion,
// and its registration (the motion, the scale on R) is fused as the sequencer fused it. The
// motions are the recorded ones: the rover's path does not change with the tuning, so the
// comparison holds everything but the filter fixed (in the closed loop a different estimate
// steers a different path, and ten seeds do not separate a 10 % change from that).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fsw/estimation/estimator.hpp"
#include "fsw/geometry/pose2.hpp"
#include "tools/bench/trial_output.hpp"
#include "tools/bench/trials.hpp"
#include "tools/common/csv.hpp"

namespace {

using namespace rovernav;

void usage(FILE* out) {
  std::fprintf(
      out,
      "usage: bench-refilter [--r-scale SX,SY,ST] [--gate-chi2 V | --no-gate] TRIAL_CSV...\n"
      "  TRIAL_CSV        a per-trial CSV of rovernav-bench (DIR/seed-N/<trial>.csv)\n"
      "  --r-scale S      multiplies the bench's R (its diagonal: forward, sideways, heading)\n"
      "                   by SX, SY, ST, each > 0 (default 1,1,1: the recorded filter)\n"
      "  --gate-chi2 V    the Mahalanobis gate's threshold, > 0 (default the bench's, %.3f)\n"
      "  --no-gate        fuse every registration\n"
      "Runs the flight filter with the bench's tuning (tools/bench/src/trials.cpp), so changed,\n"
      "over each trial's recorded steps: the wheel rotations recovered from the dead-reckoned\n"
      "motion, then the registration fused with the recorded scale on R, the vision reference\n"
      "renewed as the sequencer renews it. Prints per file the replayed and the recorded\n"
      "filter's mean and max position error against the truth (m) and its final heading error\n"
      "(rad), the registrations fused and rejected; then per trial name the medians, and on how\n"
      "many files the replay's mean error is lower and higher (by more than 0.5 mm). With the\n"
      "default tuning the replay reproduces the recorded filter (to the CSV's rounding).\n"
      "Exit status: 0 done, 1 a file could not be read or is not a trial CSV, 2 usage.\n",
      estimation::default_filter_config().gate_chi2);
}

// The trial CSV's columns this tool reads, in this order.
const char* const kColumns[] = {"iteration",
                                "true_x_m",
                                "true_y_m",
                                "true_theta_rad",
                                "filter_x_m",
                                "filter_y_m",
                                "filter_theta_rad",
                                "dr_x_m",
                                "dr_y_m",
                                "dr_theta_rad",
                                "vision",
                                "vision_dx_m",
                                "vision_dy_m",
                                "vision_dtheta_rad",
                                "vision_noise_scale"};
constexpr int kColumnCount = static_cast<int>(sizeof(kColumns) / sizeof(kColumns[0]));
constexpr int kVisionColumn = 10;

bool read_trial(const std::string& path, std::vector<bench::TrialRecord>* rows,
                std::string* error) {
  tools::CsvTable table;
  if (!tools::read_csv_table(path, &table, error)) {
    return false;
  }
  int column[kColumnCount];
  for (int k = 0; k < kColumnCount; ++k) {
    column[k] = tools::column_index(table, kColumns[k]);
    if (column[k] < 0) {
      *error = path + ": no column '" + kColumns[k] + "' (not a rovernav-bench trial CSV)";
      return false;
    }
  }
  // Trials run with landmarks have fixes this replay cannot repeat (it has no range maps).
  const int fixes_column = tools::column_index(table, "landmark_fixes");
  for (const tools::CsvRow& line : table.rows) {
    const std::vector<std::string>& cells = line.fields;
    const std::string where = path + ":" + std::to_string(line.line);
    const std::size_t fc = static_cast<std::size_t>(fixes_column);
    if (fixes_column >= 0 && fc < cells.size() && !cells[fc].empty() && cells[fc] != "0") {
      *error = where +
               ": the trial fused landmark sightings, which the replay cannot repeat "
               "(run the bench with --landmarks 0)";
      return false;
    }
    double v[kColumnCount] = {};
    bench::TrialRecord row;
    for (int k = 0; k < kColumnCount; ++k) {
      const std::size_t c = static_cast<std::size_t>(column[k]);
      const bool motion_column = k > kVisionColumn && k < kColumnCount - 1;
      const bool optional = k > kVisionColumn;  // empty when no motion was measured
      bool ok = c < cells.size();
      if (ok && k == kVisionColumn) {
        row.vision = cells[c];
      } else if (ok && optional && cells[c].empty()) {
        v[k] = k == kColumnCount - 1 ? 1.0 : 0.0;
      } else if (ok) {
        ok = tools::parse_number(cells[c], &v[k]);
        row.motion_measured = row.motion_measured || motion_column;
      }
      if (!ok) {
        *error = where + ": column '" + kColumns[k] + "' is missing or not a number";
        return false;
      }
    }
    if (!(v[0] >= 0.0 && v[0] <= 1.0e9 && v[0] == std::floor(v[0]))) {
      *error = where + ": iteration is not a whole number";
      return false;
    }
    row.iteration = static_cast<int>(v[0]);
    row.truth = {v[1], v[2], v[3]};
    row.filter = {v[4], v[5], v[6]};
    row.dead_reckoned = {v[7], v[8], v[9]};
    row.vision_motion = {v[11], v[12], v[13]};
    row.vision_noise_scale = v[14];
    if (!rows->empty() && row.iteration != rows->back().iteration + 1) {
      *error = where + ": iteration " + std::to_string(row.iteration) + " does not follow " +
               std::to_string(rows->back().iteration);
      return false;
    }
    if (row.motion_measured && !(row.vision_noise_scale > 0.0)) {
      *error = where + ": vision_noise_scale must be > 0";
      return false;
    }
    rows->push_back(row);
  }
  if (rows->empty()) {
    *error = path + ": no records";
    return false;
  }
  return true;
}

// The mean wheel rotations per side that move the rover by `m` (rover frame at the start) along
// one arc of constant curvature, as eqs. (8)-(12) integrate them.
void wheel_rotations(const geometry::Pose2& m, const estimation::FilterConfig& f, double* left,
                     double* right) {
  const double chord_m = std::hypot(m.x_m, m.y_m);
  const double half_rad = 0.5 * m.theta_rad;
  double arc_m = std::fabs(half_rad) < 1e-9 ? chord_m : chord_m * half_rad / std::sin(half_rad);
  arc_m = m.x_m < 0.0 ? -arc_m : arc_m;
  const double mean_rad = arc_m / f.wheel_radius_m;
  const double half_difference_rad = m.theta_rad * f.half_base_m / f.wheel_radius_m;
  *left = mean_rad - half_difference_rad;
  *right = mean_rad + half_difference_rad;
}

struct Outcome {
  bench::TableRow replayed;  // errors of the replayed filter (summarize_trial)
  bench::TableRow recorded;  // errors of the filter the trial recorded
  double final_heading_rad = 0.0;
  double recorded_final_heading_rad = 0.0;
  int fused = 0;
  int rejected = 0;
};

//! Mean errors closer than this count as the same (the CSV's rounding).
constexpr double kSameM = 5e-4;

bool replay(const std::vector<bench::TrialRecord>& rows, const estimation::FilterConfig& tuning,
            Outcome* out) {
  estimation::FilterConfig config = tuning;
  config.initial_pose = rows.front().filter;
  estimation::Estimator filter;
  if (!filter.configure(config)) {
    return false;
  }
  std::vector<bench::TrialRecord> replayed = rows;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const bench::TrialRecord& r = rows[i];
    if (i > 0) {
      double left = 0.0;
      double right = 0.0;
      wheel_rotations(geometry::relative_pose(rows[i - 1].dead_reckoned, r.dead_reckoned), config,
                      &left, &right);
      filter.propagate(left, right);
    }
    // As the sequencer: a measured motion is fused (unless it was implausible); a rejection or
    // a failed registration renews the reference; the first map becomes the reference; a
    // missing or thin map leaves the reference where it was.
    if (r.motion_measured && r.vision != "failed_implausible") {
      const estimation::VisionOutcome o =
          filter.update_vision(r.vision_motion, r.vision_noise_scale);
      if (o.status == estimation::VisionStatus::kUsed) {
        ++out->fused;
      } else {
        ++out->rejected;
        filter.set_vision_reference();
      }
    } else if (r.vision == "none" || r.vision == "failed_registration" ||
               r.vision == "failed_implausible") {
      filter.set_vision_reference();
    }
    replayed[i].filter = filter.state();
  }
  out->replayed = bench::summarize_trial("replayed", replayed, "n/a", 0);
  out->recorded = bench::summarize_trial("recorded", rows, "n/a", 0);
  const double truth_theta_rad = rows.back().truth.theta_rad;
  out->final_heading_rad = geometry::wrap_angle_rad(filter.state().theta_rad - truth_theta_rad);
  out->recorded_final_heading_rad =
      geometry::wrap_angle_rad(rows.back().filter.theta_rad - truth_theta_rad);
  return true;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2U == 1U ? v[n / 2U] : 0.5 * (v[n / 2U - 1U] + v[n / 2U]);
}

// The trial's name from its file name: ".../unobstructed.csv" -> "unobstructed".
std::string trial_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1U);
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

bool parse_scales(const std::string& text, double s[3]) {
  const std::vector<std::string> fields = tools::split_fields(text);
  if (fields.size() != 3U) {
    return false;
  }
  for (std::size_t k = 0; k < 3U; ++k) {
    if (!tools::parse_number(tools::trim(fields[k]), &s[k]) || !(s[k] > 0.0)) {
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  double scale[3] = {1.0, 1.0, 1.0};
  bool gate = true;
  double gate_chi2 = 0.0;  // 0: the bench's
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    }
    if (a == "--r-scale" && i + 1 < argc) {
      if (!parse_scales(argv[++i], scale)) {
        std::fprintf(stderr, "bench-refilter: --r-scale wants three numbers > 0, got '%s'\n",
                     argv[i]);
        return 2;
      }
    } else if (a == "--gate-chi2" && i + 1 < argc) {
      if (!tools::parse_number(argv[++i], &gate_chi2) || !(gate_chi2 > 0.0)) {
        std::fprintf(stderr, "bench-refilter: --gate-chi2 wants a number > 0, got '%s'\n", argv[i]);
        return 2;
      }
    } else if (a == "--no-gate") {
      gate = false;
    } else if (a.size() > 1 && a[0] == '-') {
      std::fprintf(stderr, "bench-refilter: unknown option or missing value '%s'\n", argv[i]);
      usage(stderr);
      return 2;
    } else {
      paths.push_back(a);
    }
  }
  if (paths.empty()) {
    std::fprintf(stderr, "bench-refilter: no trial CSV given\n");
    usage(stderr);
    return 2;
  }
  if (!gate && gate_chi2 > 0.0) {
    std::fprintf(stderr, "bench-refilter: --gate-chi2 and --no-gate exclude each other\n");
    return 2;
  }
  estimation::FilterConfig tuning =
      bench::make_trial(bench::Scenario::kReactive, bench::TrialOptions{}).filter;
  for (int k = 0; k < 3; ++k) {
    tuning.r_diag(k) *= scale[k];
  }
  tuning.gate_enabled = gate;
  if (gate_chi2 > 0.0) {
    tuning.gate_chi2 = gate_chi2;
  }

  std::printf(
      "file,replay_mean_m,replay_max_m,replay_final_heading_rad,recorded_mean_m,"
      "recorded_max_m,recorded_final_heading_rad,fused,rejected\n");
  std::vector<std::string> names;
  std::vector<Outcome> outcomes;
  for (const std::string& path : paths) {
    std::vector<bench::TrialRecord> rows;
    std::string error;
    if (!read_trial(path, &rows, &error)) {
      std::fprintf(stderr, "bench-refilter: %s\n", error.c_str());
      return 1;
    }
    Outcome o;
    if (!replay(rows, tuning, &o)) {
      std::fprintf(stderr, "bench-refilter: %s: the filter refused its start pose\n", path.c_str());
      return 1;
    }
    std::printf("%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%d\n", path.c_str(), o.replayed.filter_mean_m,
                o.replayed.filter_max_m, o.final_heading_rad, o.recorded.filter_mean_m,
                o.recorded.filter_max_m, o.recorded_final_heading_rad, o.fused, o.rejected);
    names.push_back(trial_name(path));
    outcomes.push_back(o);
  }
  std::vector<std::string> seen;
  for (const std::string& name : names) {
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
      continue;
    }
    seen.push_back(name);
    std::vector<double> mean;
    std::vector<double> max;
    std::vector<double> recorded_mean;
    std::vector<double> recorded_max;
    int lower = 0;
    int higher = 0;
    int rejected = 0;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] != name) {
        continue;
      }
      const Outcome& o = outcomes[i];
      mean.push_back(o.replayed.filter_mean_m);
      max.push_back(o.replayed.filter_max_m);
      recorded_mean.push_back(o.recorded.filter_mean_m);
      recorded_max.push_back(o.recorded.filter_max_m);
      lower += o.replayed.filter_mean_m < o.recorded.filter_mean_m - kSameM ? 1 : 0;
      higher += o.replayed.filter_mean_m > o.recorded.filter_mean_m + kSameM ? 1 : 0;
      rejected += o.rejected;
    }
    std::printf(
        "# %s: %zu files, median mean error %.3f m (recorded %.3f), median max error %.3f m "
        "(recorded %.3f), mean error lower on %d, higher on %d, %d rejected\n",
        name.c_str(), mean.size(), median(mean), median(recorded_mean), median(max),
        median(recorded_max), lower, higher, rejected);
  }
  return 0;
}
