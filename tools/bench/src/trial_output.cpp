#include "tools/bench/trial_output.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "fsw/motion/step.hpp"
#include "tools/common/file_io.hpp"

namespace rovernav::bench {

const char* const kTrialCsvHeader =
    "iteration,true_x_m,true_y_m,true_theta_rad,filter_x_m,filter_y_m,filter_theta_rad,dr_x_m,"
    "dr_y_m,dr_theta_rad,p_xx_m2,p_yy_m2,p_tt_rad2,step,vision,vision_dx_m,vision_dy_m,"
    "vision_dtheta_rad,wheel_dx_m,wheel_dy_m,wheel_dtheta_rad,true_dx_m,true_dy_m,"
    "true_dtheta_rad,registration_matches,vision_noise_scale,landmark_fixes,relocalised";
const char* const kMotionErrorCsvHeader =
    "trial,steps,vision_dx_rms_m,vision_dy_rms_m,vision_dtheta_rms_rad,wheel_dx_rms_m,"
    "wheel_dy_rms_m,wheel_dtheta_rms_rad,forward_steps,forward_vision_dtheta_mean_rad,"
    "turn_left_steps,turn_left_vision_dtheta_mean_rad,turn_right_steps,"
    "turn_right_vision_dtheta_mean_rad,miss_below_0.04_rad_steps,"
    "miss_below_0.04_rad_vision_dtheta_rms_rad,miss_0.04_to_0.08_rad_steps,"
    "miss_0.04_to_0.08_rad_vision_dtheta_rms_rad,miss_from_0.08_rad_steps,"
    "miss_from_0.08_rad_vision_dtheta_rms_rad";
static_assert(MotionErrorStats::kMissEdgesRad[0] == 0.04 &&
                  MotionErrorStats::kMissEdgesRad[1] == 0.08,
              "kMotionErrorCsvHeader and rovernav-bench --help name the capture bins' edges");
const char* const kTableCsvHeader =
    "trial,iterations,distance_m,filter_max_m,filter_mean_m,dr_max_m,dr_mean_m,final_filter_m,"
    "final_dr_m,goal_reached,collisions";

namespace {

namespace fs = std::filesystem;

bool write_atomically(const std::string& path, const std::string& text, std::string* error) {
  return tools::write_file_atomically(path, text, error);
}

// A CSV field: no commas, quotes or line breaks allowed in step/vision/trial names.
bool plain_field(const std::string& s) {
  return s.find_first_of(",\"\n\r") == std::string::npos;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

// A gnuplot single-quoted string ('' stands for one quote).
std::string gp_string(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    q += c;
    if (c == '\'') {
      q += '\'';
    }
  }
  return q + "'";
}

// A scratch folder that removes itself.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "rovernav-plot-XXXXXX").string();
    std::vector<char> buf(pattern.begin(), pattern.end());
    buf.push_back('\0');
    if (mkdtemp(buf.data()) != nullptr) {
      path_ = buf.data();
    }
  }
  ~ScratchDir() {
    if (!path_.empty()) {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
  }
  bool ok() const { return !path_.empty(); }
  std::string file(const std::string& name) const { return (fs::path(path_) / name).string(); }

 private:
  std::string path_;
};

bool gnuplot_available() {
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

// Runs gnuplot on `script` (which writes `png_path`.tmp.png), then renames the PNG into place.
bool run_gnuplot(const ScratchDir& dir, const std::string& script, const std::string& png_tmp,
                 const std::string& png_path, std::string* error) {
  if (!gnuplot_available()) {
    *error = "gnuplot not found on PATH: install the Debian package gnuplot-nox to get plots";
    return false;
  }
  const std::string script_path = dir.file("plot.gp");
  const std::string log_path = dir.file("gnuplot.log");
  if (!write_atomically(script_path, script, error)) {
    return false;
  }
  const std::string command =
      "gnuplot " + shell_quote(script_path) + " >" + shell_quote(log_path) + " 2>&1";
  const int status = std::system(command.c_str());
  std::error_code ec;
  const bool made = fs::exists(png_tmp, ec) && fs::file_size(png_tmp, ec) > 0;
  if (status != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || !made) {
    std::ifstream log(log_path);
    std::stringstream text;
    text << log.rdbuf();
    *error = "gnuplot failed to make '" + png_path + "': " + text.str();
    fs::remove(png_tmp, ec);
    return false;
  }
  if (std::rename(png_tmp.c_str(), png_path.c_str()) != 0) {
    *error = "cannot rename '" + png_tmp + "' to '" + png_path + "': " + std::strerror(errno);
    fs::remove(png_tmp, ec);
    return false;
  }
  return true;
}

}  // namespace

double position_error_m(const geometry::Pose2& estimate, const geometry::Pose2& truth) {
  return std::hypot(estimate.x_m - truth.x_m, estimate.y_m - truth.y_m);
}

bool write_trial_csv(const std::string& path, const std::vector<TrialRecord>& records,
                     std::string* error) {
  std::string text = std::string(kTrialCsvHeader) + "\n";
  char buffer_line[512];
  for (const TrialRecord& r : records) {
    if (!plain_field(r.step) || !plain_field(r.vision)) {
      *error = "trial CSV '" + path + "': step/vision of iteration " + std::to_string(r.iteration) +
               " contains a comma, quote or line break";
      return false;
    }
    std::snprintf(buffer_line, sizeof(buffer_line),
                  "%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6g,%.6g,%.6g,", r.iteration,
                  r.truth.x_m, r.truth.y_m, r.truth.theta_rad, r.filter.x_m, r.filter.y_m,
                  r.filter.theta_rad, r.dead_reckoned.x_m, r.dead_reckoned.y_m,
                  r.dead_reckoned.theta_rad, r.p_xx_m2, r.p_yy_m2, r.p_tt_rad2);
    text += buffer_line + r.step + "," + r.vision;
    if (r.motion_measured) {
      std::snprintf(buffer_line, sizeof(buffer_line),
                    ",%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%u,%.4g,", r.vision_motion.x_m,
                    r.vision_motion.y_m, r.vision_motion.theta_rad, r.wheel_motion.x_m,
                    r.wheel_motion.y_m, r.wheel_motion.theta_rad, r.true_motion.x_m,
                    r.true_motion.y_m, r.true_motion.theta_rad, r.registration_matches,
                    r.vision_noise_scale);
      text += buffer_line;
    } else {
      text += ",,,,,,,,,,,,";
    }
    text += std::to_string(r.landmark_fixes) + (r.relocalised ? ",1\n" : ",0\n");
  }
  return write_atomically(path, text, error);
}

MotionErrorStats summarize_motion_errors(const std::vector<TrialRecord>& records) {
  MotionErrorStats s;
  double sums[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  static constexpr motion::StepKind kinds[MotionErrorStats::kStepKinds] = {
      motion::StepKind::kForward, motion::StepKind::kTurnLeft, motion::StepKind::kTurnRight};
  for (std::size_t i = 0; i < records.size(); ++i) {
    const TrialRecord& r = records[i];
    if (!r.motion_measured || r.vision != "used") {
      continue;
    }
    const geometry::Pose2& t = r.true_motion;
    const double e[6] = {r.vision_motion.x_m - t.x_m,
                         r.vision_motion.y_m - t.y_m,
                         geometry::wrap_angle_rad(r.vision_motion.theta_rad - t.theta_rad),
                         r.wheel_motion.x_m - t.x_m,
                         r.wheel_motion.y_m - t.y_m,
                         geometry::wrap_angle_rad(r.wheel_motion.theta_rad - t.theta_rad)};
    for (int k = 0; k < 6; ++k) {
      sums[k] += e[k] * e[k];
    }
    ++s.steps;
    const double miss_rad = std::fabs(e[5]);
    const int bin = miss_rad < MotionErrorStats::kMissEdgesRad[0]   ? 0
                    : miss_rad < MotionErrorStats::kMissEdgesRad[1] ? 1
                                                                    : 2;
    ++s.miss_steps[bin];
    s.miss_vision_dtheta_rms_rad[bin] += e[2] * e[2];
    // The record before chose the step that made this motion.
    for (int k = 0; i > 0 && k < MotionErrorStats::kStepKinds; ++k) {
      if (records[i - 1].step == motion::step_name(kinds[k])) {
        ++s.kind_steps[k];
        s.vision_dtheta_mean_rad[k] += e[2];
      }
    }
  }
  for (int k = 0; k < MotionErrorStats::kStepKinds; ++k) {
    if (s.kind_steps[k] > 0) {
      s.vision_dtheta_mean_rad[k] /= static_cast<double>(s.kind_steps[k]);
    }
  }
  for (int k = 0; k < MotionErrorStats::kMissBins; ++k) {
    if (s.miss_steps[k] > 0) {
      s.miss_vision_dtheta_rms_rad[k] =
          std::sqrt(s.miss_vision_dtheta_rms_rad[k] / static_cast<double>(s.miss_steps[k]));
    }
  }
  if (s.steps > 0) {
    const double n = static_cast<double>(s.steps);
    s.vision_dx_rms_m = std::sqrt(sums[0] / n);
    s.vision_dy_rms_m = std::sqrt(sums[1] / n);
    s.vision_dtheta_rms_rad = std::sqrt(sums[2] / n);
    s.wheel_dx_rms_m = std::sqrt(sums[3] / n);
    s.wheel_dy_rms_m = std::sqrt(sums[4] / n);
    s.wheel_dtheta_rms_rad = std::sqrt(sums[5] / n);
  }
  return s;
}

bool write_obstacle_csv(const std::string& path, const std::vector<ObstacleEllipse>& obstacles,
                        std::string* error) {
  std::string text = "kind,x_m,y_m,a_m,b_m,tilt_deg\n";
  char line[200];
  for (const ObstacleEllipse& e : obstacles) {
    if (std::fabs(e.a_m - e.b_m) < 1e-9) {
      std::snprintf(line, sizeof line, "cylinder,%.6f,%.6f,%.6f,,\n", e.x_m, e.y_m, e.a_m);
    } else {
      std::snprintf(line, sizeof line, "ellipse,%.6f,%.6f,%.6f,%.6f,%.6f\n", e.x_m, e.y_m, e.a_m,
                    e.b_m, e.tilt_rad * 180.0 / geometry::kPi);
    }
    text += line;
  }
  return write_atomically(path, text, error);
}

bool write_motion_error_csv(const std::string& path,
                            const std::vector<std::pair<std::string, MotionErrorStats>>& rows,
                            std::string* error) {
  std::string text = std::string(kMotionErrorCsvHeader) + "\n";
  char line[256];
  for (const auto& row : rows) {
    if (!plain_field(row.first)) {
      *error = "motion-error CSV '" + path + "': trial name '" + row.first +
               "' contains a comma, quote or line break";
      return false;
    }
    const MotionErrorStats& m = row.second;
    std::snprintf(line, sizeof(line), ",%d,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f", m.steps,
                  m.vision_dx_rms_m, m.vision_dy_rms_m, m.vision_dtheta_rms_rad, m.wheel_dx_rms_m,
                  m.wheel_dy_rms_m, m.wheel_dtheta_rms_rad);
    text += row.first + line;
    for (int k = 0; k < MotionErrorStats::kStepKinds; ++k) {
      if (m.kind_steps[k] > 0) {
        std::snprintf(line, sizeof(line), ",%d,%.6f", m.kind_steps[k], m.vision_dtheta_mean_rad[k]);
      } else {
        std::snprintf(line, sizeof(line), ",0,");
      }
      text += line;
    }
    for (int k = 0; k < MotionErrorStats::kMissBins; ++k) {
      if (m.miss_steps[k] > 0) {
        std::snprintf(line, sizeof(line), ",%d,%.5f", m.miss_steps[k],
                      m.miss_vision_dtheta_rms_rad[k]);
      } else {
        std::snprintf(line, sizeof(line), ",0,");
      }
      text += line;
    }
    text += "\n";
  }
  return write_atomically(path, text, error);
}

std::vector<ObstacleEllipse> rock_obstacles(const sim::World& world, double inflate_m) {
  std::vector<ObstacleEllipse> out;
  for (const sim::Rock& r : world.rocks()) {
    if (r.height_m > world.config().rock_clearance_m) {
      out.push_back(
          ObstacleEllipse{r.x_m, r.y_m, r.radius_m + inflate_m, r.radius_m + inflate_m, 0.0});
    }
  }
  return out;
}

bool ellipse_contains(const ObstacleEllipse& e, double x_m, double y_m) {
  const double c = std::cos(e.tilt_rad);
  const double s = std::sin(e.tilt_rad);
  const double u = (x_m - e.x_m) * c + (y_m - e.y_m) * s;
  const double v = -(x_m - e.x_m) * s + (y_m - e.y_m) * c;
  return (u * u) / (e.a_m * e.a_m) + (v * v) / (e.b_m * e.b_m) <= 1.0;
}

namespace {

// The ellipse along the principal axes of the circles' outlines that holds every circle.
ObstacleEllipse bounding_ellipse(const std::vector<ObstacleEllipse>& circles,
                                 const std::vector<std::size_t>& members) {
  constexpr int kSamples = 64;
  constexpr double kPi = geometry::kPi;
  // The vertices of polygons circumscribing the circles: an ellipse (convex) that holds every
  // vertex holds every polygon, so every circle.
  std::vector<Eigen::Vector2d> outline;
  for (std::size_t m : members) {
    const ObstacleEllipse& c = circles[m];
    const double r_m = c.a_m / std::cos(kPi / kSamples);
    for (int k = 0; k < kSamples; ++k) {
      const double a = 2.0 * kPi * k / kSamples;
      outline.emplace_back(c.x_m + r_m * std::cos(a), c.y_m + r_m * std::sin(a));
    }
  }
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : outline) {
    mean += p;
  }
  mean /= static_cast<double>(outline.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : outline) {
    scatter += (p - mean) * (p - mean).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
  const Eigen::Vector2d major = eigen.eigenvectors().col(1);
  const Eigen::Vector2d minor(-major.y(), major.x());
  // The box of the outline in those axes, then the ellipse through its corners' worst point.
  double u_lo = 1e9, u_hi = -1e9, v_lo = 1e9, v_hi = -1e9;
  for (const Eigen::Vector2d& p : outline) {
    u_lo = std::min(u_lo, (p - mean).dot(major));
    u_hi = std::max(u_hi, (p - mean).dot(major));
    v_lo = std::min(v_lo, (p - mean).dot(minor));
    v_hi = std::max(v_hi, (p - mean).dot(minor));
  }
  const Eigen::Vector2d centre = mean + 0.5 * (u_lo + u_hi) * major + 0.5 * (v_lo + v_hi) * minor;
  const double a0 = 0.5 * (u_hi - u_lo);
  const double b0 = 0.5 * (v_hi - v_lo);
  double scale = 1.0;
  for (const Eigen::Vector2d& p : outline) {
    const double u = (p - centre).dot(major);
    const double v = (p - centre).dot(minor);
    scale = std::max(scale, std::sqrt((u * u) / (a0 * a0) + (v * v) / (b0 * b0)));
  }
  ObstacleEllipse e{centre.x(), centre.y(), scale * a0, scale * b0,
                    std::atan2(major.y(), major.x())};
  if (e.b_m > e.a_m) {
    std::swap(e.a_m, e.b_m);
    e.tilt_rad += 0.5 * kPi;
  }
  return e;
}

}  // namespace

ObstacleEllipse ellipse_of_length(const std::vector<ObstacleEllipse>& circles, double x_m,
                                  double y_m, double tilt_rad, double a_m) {
  constexpr int kSamples = 720;
  const double cn = std::cos(tilt_rad);
  const double sn = std::sin(tilt_rad);
  // A point (u, v) in the ellipse's axes is inside when (u / a)^2 + (v / b)^2 <= 1, so b must be
  // at least |v| / sqrt(1 - (u / a)^2) for every point of every outline; a circumscribed polygon
  // of each circle (vertices at r / cos(pi / N)) holds the circle.
  double b_m = 0.0;
  for (const ObstacleEllipse& c : circles) {
    const double r_m = c.a_m / std::cos(geometry::kPi / kSamples);
    for (int k = 0; k < kSamples; ++k) {
      const double t = 2.0 * geometry::kPi * k / kSamples;
      const double dx = c.x_m + r_m * std::cos(t) - x_m;
      const double dy = c.y_m + r_m * std::sin(t) - y_m;
      const double u = cn * dx + sn * dy;
      const double v = -sn * dx + cn * dy;
      const double room = 1.0 - (u * u) / (a_m * a_m);
      if (!(room > 0.0)) {
        return ObstacleEllipse{x_m, y_m, a_m, HUGE_VAL, tilt_rad};  // past the tips: no b holds it
      }
      b_m = std::max(b_m, std::fabs(v) / std::sqrt(room));
    }
  }
  return ObstacleEllipse{x_m, y_m, a_m, b_m, tilt_rad};
}

std::vector<ObstacleEllipse> merge_crowded(const std::vector<ObstacleEllipse>& circles,
                                           double gap_m, const std::vector<FreePoint>& free) {
  // Groups: connected components of "closer than gap_m edge to edge".
  const std::size_t n = circles.size();
  std::vector<std::size_t> group(n);
  for (std::size_t i = 0; i < n; ++i) {
    group[i] = i;
  }
  bool changed = true;
  while (changed) {  // label propagation; at most n passes
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        const double d =
            std::hypot(circles[i].x_m - circles[j].x_m, circles[i].y_m - circles[j].y_m);
        if (d - circles[i].a_m - circles[j].a_m < gap_m && group[i] != group[j]) {
          const std::size_t g = std::min(group[i], group[j]);
          group[i] = g;
          group[j] = g;
          changed = true;
        }
      }
    }
  }
  std::vector<ObstacleEllipse> out;
  for (std::size_t g = 0; g < n; ++g) {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < n; ++i) {
      if (group[i] == g) {
        members.push_back(i);
      }
    }
    if (members.empty()) {
      continue;
    }
    if (members.size() >= 2U) {
      const ObstacleEllipse e = bounding_ellipse(circles, members);
      bool covers_free = false;
      for (const FreePoint& p : free) {
        covers_free = covers_free || ellipse_contains(e, p.x_m, p.y_m);
      }
      if (!covers_free) {
        out.push_back(e);
        continue;
      }
    }
    for (std::size_t m : members) {
      out.push_back(circles[m]);
    }
  }
  return out;
}

bool plot_trajectories(const std::string& png_path, const std::vector<TrialRecord>& records,
                       const TrajectoryPlot& plot, std::string* error) {
  if (records.empty()) {
    *error = "trajectory plot '" + png_path + "': no records to plot";
    return false;
  }
  ScratchDir dir;
  if (!dir.ok()) {
    *error = "trajectory plot '" + png_path + "': cannot create a scratch folder";
    return false;
  }
  std::ostringstream traj;
  traj.precision(6);
  // The view holds the pit and every estimate (dead reckoning may leave the pit).
  double lo_x = -0.15;
  double lo_y = -0.15;
  double hi_x = plot.pit_x_m + 0.15;
  double hi_y = plot.pit_y_m + 0.15;
  for (const TrialRecord& r : records) {
    for (const geometry::Pose2* p : {&r.truth, &r.filter, &r.dead_reckoned}) {
      lo_x = std::min(lo_x, p->x_m - 0.15);
      lo_y = std::min(lo_y, p->y_m - 0.15);
      hi_x = std::max(hi_x, p->x_m + 0.15);
      hi_y = std::max(hi_y, p->y_m + 0.15);
    }
    traj << r.truth.x_m << ' ' << r.truth.y_m << ' ' << r.filter.x_m << ' ' << r.filter.y_m << ' '
         << r.dead_reckoned.x_m << ' ' << r.dead_reckoned.y_m << '\n';
  }
  std::ostringstream tall;
  std::ostringstream low;
  for (const sim::Rock& k : plot.rocks) {
    (k.height_m > plot.rock_clearance_m ? tall : low)
        << k.x_m << ' ' << k.y_m << ' ' << k.radius_m << '\n';
  }
  std::ostringstream ellipses;
  for (const ObstacleEllipse& e : plot.obstacles) {
    ellipses << e.x_m << ' ' << e.y_m << ' ' << 2.0 * e.a_m << ' ' << 2.0 * e.b_m << ' '
             << e.tilt_rad * 180.0 / geometry::kPi << '\n';
  }
  const TrialRecord& first = records.front();
  std::ostringstream marks;
  marks << first.truth.x_m << ' ' << first.truth.y_m << '\n';
  std::ostringstream goal;
  goal << plot.goal_x_m << ' ' << plot.goal_y_m << '\n';
  const bool ok = write_atomically(dir.file("traj.dat"), traj.str(), error) &&
                  write_atomically(dir.file("tall.dat"), tall.str(), error) &&
                  write_atomically(dir.file("low.dat"), low.str(), error) &&
                  write_atomically(dir.file("ellipses.dat"), ellipses.str(), error) &&
                  write_atomically(dir.file("start.dat"), marks.str(), error) &&
                  write_atomically(dir.file("goal.dat"), goal.str(), error);
  if (!ok) {
    return false;
  }
  const std::string png_tmp = png_path + ".tmp.png";
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1400,760 enhanced font 'DejaVu Sans,12'\n"
     << "set output " << gp_string(png_tmp) << "\n"
     << "set title " << gp_string(plot.title) << " noenhanced\n"
     << "set size ratio -1\n"
     << "set xrange [" << lo_x << ":" << hi_x << "]\n"
     << "set yrange [" << lo_y << ":" << hi_y << "]\n"
     << "set xlabel 'X (m)'\nset ylabel 'Y (m)'\nset grid lc rgb '#dddddd'\n"
     << "set key outside right top box opaque\n"
     << "set object 1 rect from 0,0 to " << plot.pit_x_m << ',' << plot.pit_y_m
     << " fs empty border lc rgb '#000000' lw 2 back\n"
     << "plot ";
  std::vector<std::string> clauses;
  if (!tall.str().empty()) {
    clauses.push_back(gp_string(dir.file("tall.dat")) +
                      " using 1:2:3 with circles lc rgb '#505050' fs solid 0.8 noborder"
                      " title 'rock (obstacle)'");
  }
  if (!low.str().empty()) {
    clauses.push_back(gp_string(dir.file("low.dat")) +
                      " using 1:2:3 with circles lc rgb '#b8b8b8' fs solid 0.7 noborder"
                      " title 'rock (low)'");
  }
  if (!ellipses.str().empty()) {
    clauses.push_back(gp_string(dir.file("ellipses.dat")) +
                      " using 1:2:3:4:5 with ellipses lc rgb '#d08000' lw 2 fs empty"
                      " title 'obstacle ellipse'");
  }
  const std::string t = gp_string(dir.file("traj.dat"));
  clauses.push_back(t + " using 1:2 with lines lw 3 lc rgb '#000000' title 'ground truth'");
  clauses.push_back(t + " using 3:4 with lines lw 2 lc rgb '#1f5fd0' title 'Kalman filtered'");
  clauses.push_back(t + " using 5:6 with lines lw 2 dt 2 lc rgb '#d02020' title 'dead reckoned'");
  clauses.push_back(gp_string(dir.file("start.dat")) +
                    " using 1:2 with points pt 7 ps 2.2 lc rgb '#00a000' title 'start'");
  if (plot.has_goal) {
    clauses.push_back(gp_string(dir.file("goal.dat")) +
                      " using 1:2 with points pt 3 ps 3.5 lw 3 lc rgb '#a000a0' title 'goal'");
  }
  for (std::size_t i = 0; i < clauses.size(); ++i) {
    gp << (i > 0 ? ", \\\n     " : "") << clauses[i];
  }
  gp << "\n";
  return run_gnuplot(dir, gp.str(), png_tmp, png_path, error);
}

bool plot_errors(const std::string& png_path, const std::vector<TrialRecord>& records,
                 const std::string& title, std::string* error) {
  if (records.empty()) {
    *error = "error plot '" + png_path + "': no records to plot";
    return false;
  }
  ScratchDir dir;
  if (!dir.ok()) {
    *error = "error plot '" + png_path + "': cannot create a scratch folder";
    return false;
  }
  std::ostringstream data;
  data.precision(6);
  for (const TrialRecord& r : records) {
    data << r.iteration << ' ' << position_error_m(r.filter, r.truth) << ' '
         << position_error_m(r.dead_reckoned, r.truth) << '\n';
  }
  if (!write_atomically(dir.file("err.dat"), data.str(), error)) {
    return false;
  }
  const std::string png_tmp = png_path + ".tmp.png";
  const std::string d = gp_string(dir.file("err.dat"));
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1000,600 enhanced font 'DejaVu Sans,12'\n"
     << "set output " << gp_string(png_tmp) << "\n"
     << "set title " << gp_string(title) << " noenhanced\n"
     << "set xlabel 'navigation iteration'\nset ylabel 'position error wrt ground truth (m)'\n"
     << "set grid lc rgb '#dddddd'\nset yrange [0:*]\nset key left top box opaque\n"
     << "plot " << d << " using 1:2 with lines lw 2 lc rgb '#1f5fd0' title 'Kalman filtered', \\\n"
     << "     " << d << " using 1:3 with lines lw 2 dt 2 lc rgb '#d02020' title 'dead reckoned'\n";
  return run_gnuplot(dir, gp.str(), png_tmp, png_path, error);
}

bool plot_capture(const std::string& png_path, const std::vector<TrialRecord>& records,
                  const std::string& title, std::string* error) {
  std::ostringstream used;
  std::ostringstream other;
  used.precision(6);
  other.precision(6);
  double extent_rad = 0.02;
  for (const TrialRecord& r : records) {
    if (!r.motion_measured) {
      continue;
    }
    const double miss_rad =
        geometry::wrap_angle_rad(r.wheel_motion.theta_rad - r.true_motion.theta_rad);
    const double error_rad =
        geometry::wrap_angle_rad(r.vision_motion.theta_rad - r.true_motion.theta_rad);
    (r.vision == "used" ? used : other) << miss_rad << ' ' << error_rad << '\n';
    extent_rad = std::max(extent_rad, std::max(std::fabs(miss_rad), std::fabs(error_rad)));
  }
  if (used.str().empty() && other.str().empty()) {
    *error = "capture plot '" + png_path + "': registration measured no motion";
    return false;
  }
  ScratchDir dir;
  if (!dir.ok()) {
    *error = "capture plot '" + png_path + "': cannot create a scratch folder";
    return false;
  }
  if (!write_atomically(dir.file("used.dat"), used.str(), error) ||
      !write_atomically(dir.file("other.dat"), other.str(), error)) {
    return false;
  }
  const std::string png_tmp = png_path + ".tmp.png";
  const double e = std::min(1.1 * extent_rad, geometry::kPi);
  std::ostringstream gp;
  gp << "set terminal pngcairo size 800,760 enhanced font 'DejaVu Sans,12'\n"
     << "set output " << gp_string(png_tmp) << "\n"
     << "set title " << gp_string(title + ": registration's capture range") << " noenhanced\n"
     << "set xlabel 'prediction (wheels less mean slip) minus true heading change (rad)'\n"
     << "set ylabel 'registration minus true heading change (rad)'\n"
     << "set grid lc rgb '#dddddd'\nset size ratio -1\nset key left top box opaque\n"
     << "set xrange [" << -e << ":" << e << "]\nset yrange [" << -e << ":" << e << "]\n"
     << "plot 0 with lines lw 1 lc rgb '#208020' title 'perfect registration', \\\n"
     << "     x with lines lw 1 dt 2 lc rgb '#d02020' title 'follows the prediction'";
  if (!used.str().empty()) {
    gp << ", \\\n     " << gp_string(dir.file("used.dat"))
       << " using 1:2 with points pt 7 ps 0.8 lc rgb '#1f5fd0' title 'used by the filter'";
  }
  if (!other.str().empty()) {
    gp << ", \\\n     " << gp_string(dir.file("other.dat"))
       << " using 1:2 with points pt 6 ps 1.0 lc rgb '#808080' title 'not used (gate, "
          "implausible)'";
  }
  gp << "\n";
  return run_gnuplot(dir, gp.str(), png_tmp, png_path, error);
}

TableRow summarize_trial(const std::string& trial, const std::vector<TrialRecord>& records,
                         const std::string& goal_reached, int collisions) {
  TableRow row{trial, 0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, goal_reached, collisions};
  double filter_sum = 0.0;
  double dr_sum = 0.0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const TrialRecord& r = records[i];
    const double ef = position_error_m(r.filter, r.truth);
    const double ed = position_error_m(r.dead_reckoned, r.truth);
    row.iterations = std::max(row.iterations, r.iteration);
    row.filter_max_m = std::max(row.filter_max_m, ef);
    row.dr_max_m = std::max(row.dr_max_m, ed);
    filter_sum += ef;
    dr_sum += ed;
    row.final_filter_m = ef;
    row.final_dr_m = ed;
    if (i > 0) {
      row.distance_m += std::hypot(r.truth.x_m - records[i - 1].truth.x_m,
                                   r.truth.y_m - records[i - 1].truth.y_m);
    }
  }
  if (!records.empty()) {
    row.filter_mean_m = filter_sum / static_cast<double>(records.size());
    row.dr_mean_m = dr_sum / static_cast<double>(records.size());
  }
  return row;
}

bool write_table_csv(const std::string& path, const std::vector<TableRow>& rows,
                     std::string* error) {
  std::string text = std::string(kTableCsvHeader) + "\n";
  char buffer_line[512];
  for (const TableRow& r : rows) {
    if (!plain_field(r.trial) || !plain_field(r.goal_reached)) {
      *error = "table '" + path + "': trial name or goal_reached contains a comma or quote";
      return false;
    }
    std::snprintf(buffer_line, sizeof(buffer_line), ",%d,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,",
                  r.iterations, r.distance_m, r.filter_max_m, r.filter_mean_m, r.dr_max_m,
                  r.dr_mean_m, r.final_filter_m, r.final_dr_m);
    text += r.trial + buffer_line + r.goal_reached + "," + std::to_string(r.collisions) + "\n";
  }
  return write_atomically(path, text, error);
}

void print_table(std::FILE* out, const std::vector<TableRow>& rows) {
  struct Paper {
    const char* trial;
    double filter_max_m, filter_mean_m, dr_max_m, dr_mean_m;
  };
  // Hoffman et al. 1999, Table 1.
  static const Paper kPaper[] = {{"reactive", 0.68, 0.38, 2.83, 1.34},
                                 {"unobstructed", 0.76, 0.40, 2.99, 1.38},
                                 {"obstructed", 1.09, 0.59, 1.34, 0.70}};
  std::fprintf(out,
               "%-13s %5s %7s | %-13s %-13s %-13s %-5s %4s || %-13s %-13s\n"
               "%-13s %5s %7s | %-13s %-13s %-13s %-5s %4s || %-13s %-13s\n",
               "trial", "iter", "dist", "filter", "dead reck.", "final", "goal", "coll",
               "paper filter", "paper DR", "", "", "m", "max/mean m", "max/mean m", "filter/DR m",
               "", "", "max/mean m", "max/mean m");
  for (const TableRow& r : rows) {
    const Paper* p = nullptr;
    for (const Paper& candidate : kPaper) {
      if (r.trial == candidate.trial) {
        p = &candidate;
      }
    }
    char paper_filter[32] = "-";
    char paper_dr[32] = "-";
    if (p != nullptr) {
      std::snprintf(paper_filter, sizeof(paper_filter), "%.2f/%.2f", p->filter_max_m,
                    p->filter_mean_m);
      std::snprintf(paper_dr, sizeof(paper_dr), "%.2f/%.2f", p->dr_max_m, p->dr_mean_m);
    }
    char filter[32];
    char dr[32];
    char final_pair[32];
    std::snprintf(filter, sizeof(filter), "%.2f/%.2f", r.filter_max_m, r.filter_mean_m);
    std::snprintf(dr, sizeof(dr), "%.2f/%.2f", r.dr_max_m, r.dr_mean_m);
    std::snprintf(final_pair, sizeof(final_pair), "%.2f/%.2f", r.final_filter_m, r.final_dr_m);
    std::fprintf(out, "%-13s %5d %7.2f | %-13s %-13s %-13s %-5s %4d || %-13s %-13s\n",
                 r.trial.c_str(), r.iterations, r.distance_m, filter, dr, final_pair,
                 r.goal_reached.c_str(), r.collisions, paper_filter, paper_dr);
  }
}

}  // namespace rovernav::bench
