// bench-calibrate: the operator's calibration of the filter's wheel model (paper section 3.2)
// from trial CSVs that rovernav-bench wrote: for every step between two consecutive records it
// compares the dead-reckoned motion (the wheels' own, eqs. (8)-(12)) with the true motion (the
// sky camera) and prints the sand's mean slip (FilterConfig::drive_slip, veer_rad_per_m,
// turn_slip) and the wheels' error about that mean as Q per unit psi (q_per_psi, q_turn_per_psi).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fsw/estimation/estimator.hpp"
#include "fsw/geometry/pose2.hpp"
#include "tools/common/csv.hpp"

namespace {

using namespace rovernav;

void usage(FILE* out) {
  std::fprintf(
      out,
      "usage: bench-calibrate TRIAL_CSV...\n"
      "  TRIAL_CSV  a per-trial CSV of rovernav-bench (DIR/seed-N/<trial>.csv), one or more\n"
      "For every forward step and turn in place between consecutive records (records whose\n"
      "iterations are not consecutive are skipped and counted), compares the dead-reckoned\n"
      "motion (the wheels, no slip) with the true motion and prints:\n"
      "  drive_slip, veer_rad_per_m (per metre realised, + = left) and turn_slip, the mean slip\n"
      "  the filter takes out of its prediction; the rms error per step about that mean along\n"
      "  and across the track (m) and in heading (rad); and Q per unit psi (the error's\n"
      "  variance over the steps' psi, eq. (13)) for drives and for turns in place\n"
      "  (FilterConfig::q_per_psi and q_turn_per_psi; the errors are along and across the\n"
      "  track, while the filter applies Q along world X and Y).\n"
      "Calibrate on seeds the bench does not report (it reports 1-10 and 21-40).\n"
      "Exit status: 0 done, 1 a file could not be read, is not a trial CSV or holds no forward\n"
      "step or turn, 2 usage.\n");
}

struct Row {
  int iteration = 0;
  geometry::Pose2 truth{};
  geometry::Pose2 dead_reckoned{};
  std::string step;
};

// Reads the columns the calibration needs; on failure *error names the file and the problem.
bool read_trial(const std::string& path, std::vector<Row>* rows, std::string* error) {
  tools::CsvTable table;
  if (!tools::read_csv_table(path, &table, error)) {
    return false;
  }
  const char* const names[] = {"iteration", "true_x_m", "true_y_m",     "true_theta_rad",
                               "dr_x_m",    "dr_y_m",   "dr_theta_rad", "step"};
  constexpr int kColumns = 8;
  int column[kColumns];
  for (int k = 0; k < kColumns; ++k) {
    column[k] = tools::column_index(table, names[k]);
    if (column[k] < 0) {
      *error = path + ": no column '" + names[k] + "' (not a rovernav-bench trial CSV)";
      return false;
    }
  }
  for (const tools::CsvRow& line : table.rows) {
    const std::vector<std::string>& cells = line.fields;
    double v[kColumns - 1];
    for (int k = 0; k < kColumns; ++k) {
      if (static_cast<std::size_t>(column[k]) >= cells.size() ||
          (k < kColumns - 1 &&
           !tools::parse_number(cells[static_cast<std::size_t>(column[k])], &v[k]))) {
        *error = path + ":" + std::to_string(line.line) + ": column '" + names[k] +
                 "' is missing or not a number";
        return false;
      }
    }
    if (!(v[0] >= 0.0 && v[0] <= 1.0e9 && v[0] == std::floor(v[0]))) {
      *error = path + ":" + std::to_string(line.line) + ": iteration '" +
               cells[static_cast<std::size_t>(column[0])] + "' is not a whole number";
      return false;
    }
    Row row;
    row.iteration = static_cast<int>(v[0]);
    row.truth = {v[1], v[2], v[3]};
    row.dead_reckoned = {v[4], v[5], v[6]};
    row.step = cells[static_cast<std::size_t>(column[kColumns - 1])];
    rows->push_back(row);
  }
  return true;
}

// The chord of an arc of length s turning by phi, in the arc's start frame.
geometry::Pose2 arc(double s_m, double phi_rad) {
  if (std::fabs(phi_rad) < 1e-9) {
    return {s_m, 0.0, phi_rad};
  }
  return {s_m * std::sin(phi_rad) / phi_rad, s_m * (1.0 - std::cos(phi_rad)) / phi_rad, phi_rad};
}

struct Step {
  geometry::Pose2 wheels;  // dead reckoning, the wheels' own motion
  geometry::Pose2 truth;
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    }
    if (a.size() > 1 && a[0] == '-') {
      std::fprintf(stderr, "bench-calibrate: unknown option '%s'\n", argv[i]);
      usage(stderr);
      return 2;
    }
    paths.push_back(a);
  }
  if (paths.empty()) {
    std::fprintf(stderr, "bench-calibrate: no trial CSV given\n");
    usage(stderr);
    return 2;
  }
  std::vector<Step> drives;
  std::vector<Step> turns;
  std::size_t gaps = 0;
  for (const std::string& path : paths) {
    std::vector<Row> rows;
    std::string error;
    if (!read_trial(path, &rows, &error)) {
      std::fprintf(stderr, "bench-calibrate: %s\n", error.c_str());
      return 1;
    }
    const std::size_t before = drives.size() + turns.size();
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const Row& a = rows[i - 1];
      const Row& b = rows[i];
      if (b.iteration != a.iteration + 1) {
        ++gaps;
        continue;
      }
      const Step s{geometry::relative_pose(a.dead_reckoned, b.dead_reckoned),
                   geometry::relative_pose(a.truth, b.truth)};
      if (a.step == "forward") {
        drives.push_back(s);
      } else if (a.step == "turn_left" || a.step == "turn_right") {
        turns.push_back(s);
      }
    }
    if (drives.size() + turns.size() == before) {
      std::fprintf(stderr,
                   "bench-calibrate: %s: no forward step or turn between consecutive "
                   "records\n",
                   path.c_str());
      return 1;
    }
  }
  if (drives.empty() || turns.empty()) {
    std::fprintf(stderr,
                 "bench-calibrate: the files hold %zu forward steps and %zu turns; "
                 "both are needed\n",
                 drives.size(), turns.size());
    return 1;
  }
  // The mean slip: what the drives realise of the wheels' travel and their extra yaw per metre
  // realised; what the turns realise of the wheels' rotation.
  double wheel_m = 0.0;
  double true_m = 0.0;
  double extra_yaw_rad = 0.0;
  for (const Step& s : drives) {
    wheel_m += s.wheels.x_m;
    true_m += s.truth.x_m;
    extra_yaw_rad += geometry::wrap_angle_rad(s.truth.theta_rad - s.wheels.theta_rad);
  }
  double wheel_rad = 0.0;
  double true_rad = 0.0;
  for (const Step& s : turns) {
    wheel_rad += std::fabs(s.wheels.theta_rad);
    true_rad += std::fabs(s.truth.theta_rad);
  }
  if (!(wheel_m > 0.0) || !(wheel_rad > 0.0)) {
    std::fprintf(stderr, "bench-calibrate: the wheels did not move\n");
    return 1;
  }
  const double drive_realised = true_m / wheel_m;
  const double veer_rad_per_m = extra_yaw_rad / true_m;
  const double turn_realised = true_rad / wheel_rad;

  // The error about that mean (the filter's prediction of each step) and Q per unit psi.
  const estimation::FilterConfig filter = estimation::default_filter_config();
  const double r_m = filter.wheel_radius_m;  // psi as the filter counts it
  const double b_m = filter.half_base_m;
  double drive_sq[3] = {0.0, 0.0, 0.0};
  double drive_psi_rad = 0.0;
  for (const Step& s : drives) {
    const double ds_m = s.wheels.x_m * drive_realised;
    const geometry::Pose2 predicted =
        arc(ds_m, s.wheels.theta_rad + veer_rad_per_m * std::fabs(ds_m));
    const geometry::Pose2 e{s.truth.x_m - predicted.x_m, s.truth.y_m - predicted.y_m,
                            geometry::wrap_angle_rad(s.truth.theta_rad - predicted.theta_rad)};
    drive_sq[0] += e.x_m * e.x_m;
    drive_sq[1] += e.y_m * e.y_m;
    drive_sq[2] += e.theta_rad * e.theta_rad;
    drive_psi_rad += std::fabs(s.wheels.x_m) / r_m;
  }
  double turn_sq[3] = {0.0, 0.0, 0.0};
  double turn_psi_rad = 0.0;
  for (const Step& s : turns) {
    const double e_theta_rad =
        geometry::wrap_angle_rad(s.truth.theta_rad - turn_realised * s.wheels.theta_rad);
    turn_sq[0] += s.truth.x_m * s.truth.x_m;  // a turn in place predicts no travel
    turn_sq[1] += s.truth.y_m * s.truth.y_m;
    turn_sq[2] += e_theta_rad * e_theta_rad;
    turn_psi_rad += std::fabs(s.wheels.theta_rad) * b_m / r_m;
  }
  const double nd = static_cast<double>(drives.size());
  const double nt = static_cast<double>(turns.size());
  std::printf(
      "# bench-calibrate: %zu files, %zu forward steps, %zu turns in place, %zu gaps skipped\n",
      paths.size(), drives.size(), turns.size(), gaps);
  std::printf("drive_slip       %.3f   (drives realise %.1f %% of the wheels' travel)\n",
              1.0 - drive_realised, 100.0 * drive_realised);
  std::printf("veer_rad_per_m   %.4f  (per metre realised, + = left)\n", veer_rad_per_m);
  std::printf("turn_slip        %.3f   (turns realise %.1f %% of the wheels' rotation)\n",
              1.0 - turn_realised, 100.0 * turn_realised);
  std::printf(
      "drive error rms  along %.4f m, across %.4f m, heading %.4f rad per step "
      "(psi %.2f rad)\n",
      std::sqrt(drive_sq[0] / nd), std::sqrt(drive_sq[1] / nd), std::sqrt(drive_sq[2] / nd),
      drive_psi_rad / nd);
  std::printf(
      "turn error rms   along %.4f m, across %.4f m, heading %.4f rad per step "
      "(psi %.2f rad)\n",
      std::sqrt(turn_sq[0] / nt), std::sqrt(turn_sq[1] / nt), std::sqrt(turn_sq[2] / nt),
      turn_psi_rad / nt);
  std::printf("q_per_psi        %.3g %.3g %.3g  (m^2, m^2, rad^2 per rad of psi)\n",
              drive_sq[0] / drive_psi_rad, drive_sq[1] / drive_psi_rad,
              drive_sq[2] / drive_psi_rad);
  std::printf("q_turn_per_psi   %.3g %.3g %.3g  (m^2, m^2, rad^2 per rad of psi)\n",
              turn_sq[0] / turn_psi_rad, turn_sq[1] / turn_psi_rad, turn_sq[2] / turn_psi_rad);
  return 0;
}
