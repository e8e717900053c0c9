#include "tools/plan/plot.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "fsw/planning/planner.hpp"
#include "tools/common/file_io.hpp"

namespace rovernav::tools::plan {

namespace {

constexpr int kStreamlines = 44;
constexpr int kStreamSteps = 4000;
constexpr double kStreamStepM = 0.01;
constexpr int kOutlinePoints = 120;

struct Box {
  double x0, x1, y0, y1;
};

// Removes a directory of plain files (the plot's scratch files), best effort.
void remove_dir(const std::string& dir, const std::vector<std::string>& files) {
  for (const std::string& f : files) {
    std::remove((dir + "/" + f).c_str());
  }
  rmdir(dir.c_str());
}

// Streamlines of the flow as the planner builds it at the start (free stream toward the point it
// aims at there, without the obstacles wholly behind the start):
// traced forward with a midpoint rule from seeds on a line across the box, upstream of it.
std::string trace_streamlines(const planning::Planner& planner, const geometry::Pose2& start,
                              double alpha_rad, const Box& box,
                              const std::vector<planning::Obstacle>& obstacles, double margin_m) {
  std::ostringstream out;
  const double cx = 0.5 * (box.x0 + box.x1);
  const double cy = 0.5 * (box.y0 + box.y1);
  const double half_diag = 0.5 * std::hypot(box.x1 - box.x0, box.y1 - box.y0);
  const double ux = std::cos(alpha_rad);
  const double uy = std::sin(alpha_rad);
  auto outside_box = [&](double x, double y) {
    return x < box.x0 || x > box.x1 || y < box.y0 || y > box.y1;
  };
  auto blocked = [&](double x, double y) {
    for (const planning::Obstacle& o : obstacles) {
      if (planning::contains(planning::inflated(o, margin_m), x, y)) {
        return true;
      }
    }
    return false;
  };
  for (int k = 0; k < kStreamlines; ++k) {
    const double offset = half_diag * (-1.0 + 2.0 * (k + 0.5) / kStreamlines);
    double x = cx - half_diag * ux - offset * uy;
    double y = cy - half_diag * uy + offset * ux;
    bool inside_once = false;
    bool drawing = false;
    for (int i = 0; i < kStreamSteps; ++i) {
      const bool out_now = outside_box(x, y);
      if (!out_now) {
        inside_once = true;
        out << x << ' ' << y << '\n';
        drawing = true;
      } else if (inside_once) {
        break;  // left the box downstream
      }
      const planning::Velocity v1 = planner.velocity_at(x, y, alpha_rad, &start);
      const double n1 = std::hypot(v1.u, v1.v);
      if (!(n1 > 1e-9)) {
        break;
      }
      const double xm = x + 0.5 * kStreamStepM * v1.u / n1;
      const double ym = y + 0.5 * kStreamStepM * v1.v / n1;
      const planning::Velocity v2 = planner.velocity_at(xm, ym, alpha_rad, &start);
      const double n2 = std::hypot(v2.u, v2.v);
      if (!(n2 > 1e-9)) {
        break;
      }
      x += kStreamStepM * v2.u / n2;
      y += kStreamStepM * v2.v / n2;
      if (blocked(x, y)) {
        break;
      }
    }
    if (drawing) {
      out << '\n';
    }
  }
  return out.str();
}

std::string outline(const planning::Obstacle& o) {
  std::ostringstream out;
  const double c = std::cos(o.tilt_rad);
  const double s = std::sin(o.tilt_rad);
  for (int k = 0; k <= kOutlinePoints; ++k) {
    const double t = 2.0 * geometry::kPi * k / kOutlinePoints;
    const double u = o.a_m * std::cos(t);
    const double v = o.b_m * std::sin(t);
    out << o.x_m + c * u - s * v << ' ' << o.y_m + s * u + c * v << '\n';
  }
  out << '\n';
  return out.str();
}

bool write_file(const std::string& path, const std::string& text, std::string* error) {
  std::ofstream f(path);
  f << text;
  f.close();
  if (!f) {
    *error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

// Single quotes for a gnuplot string literal.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char ch : s) {
    q += (ch == '\'') ? std::string("''") : std::string(1, ch);
  }
  return q + "'";
}

}  // namespace

bool write_plot(const PlotInput& input, const std::string& png_path, std::string* error) {
  const LoopResult& result = *input.result;
  Box box{input.goal_x_m, input.goal_x_m, input.goal_y_m, input.goal_y_m};
  auto grow = [&box](double x, double y) {
    box.x0 = std::min(box.x0, x);
    box.x1 = std::max(box.x1, x);
    box.y0 = std::min(box.y0, y);
    box.y1 = std::max(box.y1, y);
  };
  for (const PathRow& row : result.rows) {
    grow(row.pose.x_m, row.pose.y_m);
  }
  for (const planning::Obstacle& o : input.obstacles) {
    grow(o.x_m - o.a_m, o.y_m - o.a_m);
    grow(o.x_m + o.a_m, o.y_m + o.a_m);
  }
  if (input.bounded) {
    grow(input.workspace.x_min_m, input.workspace.y_min_m);
    grow(input.workspace.x_max_m, input.workspace.y_max_m);
  }
  box.x0 -= 0.5;
  box.x1 += 0.5;
  box.y0 -= 0.5;
  box.y1 += 0.5;

  static planning::Planner planner;
  planning::PlannerConfig config = planning::default_planner_config();
  config.flow_margin_m = input.flow_margin_m;
  if (!planner.configure(config)) {
    *error = "plot: the planner rejected its configuration";
    return false;
  }
  planner.obstacles().clear();
  const geometry::Pose2 start = result.rows.front().pose;
  for (const planning::Obstacle& o : input.obstacles) {
    if (planner.obstacles().add_commanded(o, start) != planning::MapStatus::kAdded) {
      *error = "plot: the planner rejected an obstacle";
      return false;
    }
  }
  // The flow at the start as the planner builds it: with a workspace and the goal out of clear
  // line it aims at a point of the route, which the plot draws from the start to the goal.
  std::ostringstream route;
  planner.clear_workspace();
  if (input.bounded && !planner.set_workspace(input.workspace)) {
    *error = "plot: the planner rejected the workspace";
    return false;
  }
  if (!planner.set_goal(input.goal_x_m, input.goal_y_m)) {
    *error = "plot: the planner rejected the goal";
    return false;
  }
  const planning::PlanResult first = planner.plan(start);
  if (first.routed) {
    const planning::RouteGrid& grid = planner.route();
    std::int32_t cell = grid.entry(start.x_m, start.y_m);
    const std::size_t cells = grid.cells_x() * grid.cells_y();
    for (std::size_t i = 0; i < cells && cell >= 0; ++i) {
      route << grid.x_m(cell) << ' ' << grid.y_m(cell) << '\n';
      cell = grid.next(cell);
    }
  }
  const double alpha_rad = std::atan2(first.aim_y_m - start.y_m, first.aim_x_m - start.x_m);

  char dir_template[] = "/tmp/rovernav-plot-XXXXXX";
  if (mkdtemp(dir_template) == nullptr) {
    *error = std::string("cannot create a temporary directory: ") + std::strerror(errno);
    return false;
  }
  const std::string dir = dir_template;
  const std::vector<std::string> files = {
      "streamlines.dat", "obstacles.dat", "path.dat", "start.dat", "goal.dat",
      "route.dat",       "aim.dat",       "plot.gp",  "plot.png",  "gnuplot.log"};
  std::ostringstream obstacles;
  for (const planning::Obstacle& o : input.obstacles) {
    obstacles << outline(o);
  }
  std::ostringstream path;
  for (const PathRow& row : result.rows) {
    path << row.pose.x_m << ' ' << row.pose.y_m << '\n';
  }
  std::ostringstream start_data;
  start_data << start.x_m << ' ' << start.y_m << ' ' << 0.3 * std::cos(start.theta_rad) << ' '
             << 0.3 * std::sin(start.theta_rad) << '\n';
  std::ostringstream goal;
  goal << input.goal_x_m << ' ' << input.goal_y_m << ' ' << input.goal_radius_m << '\n';
  std::ostringstream aim;
  aim << first.aim_x_m << ' ' << first.aim_y_m << '\n';
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1400,800 enhanced font 'Sans,11'\n"
     << "set output " << quoted(dir + "/plot.png") << "\n"
     << "set size ratio -1\n"
     << "set xrange [" << box.x0 << ":" << box.x1 << "]\n"
     << "set yrange [" << box.y0 << ":" << box.y1 << "]\n"
     << "set xlabel 'X (m)'\nset ylabel 'Y (m)'\nset grid lc rgb '#e0e0e0'\n"
     << "set title " << quoted(input.title) << "\n"
     << "set key outside right top box opaque\n"
     << "set style fill transparent solid 0.55 border lc rgb '#6b4f2a'\n";
  if (input.bounded) {  // a dashed frame; the dummy key entry names it
    gp << "set object 1 rectangle from " << input.workspace.x_min_m << ','
       << input.workspace.y_min_m << " to " << input.workspace.x_max_m << ','
       << input.workspace.y_max_m << " fs empty border lc rgb '#333333' dt 2 lw 2 front\n";
  }
  gp << "plot " << quoted(dir + "/streamlines.dat")
     << " with lines lc rgb '#8fb3d9' lw 1 title 'streamlines (flow at the start)', \\\n"
     << "  " << quoted(dir + "/obstacles.dat")
     << " with filledcurves closed fc rgb '#c8a882' title 'obstacles', \\\n"
     << "  " << quoted(dir + "/goal.dat")
     << " with circles lc rgb '#8e44ad' fs transparent solid 0.15 title 'goal radius', \\\n"
     << "  " << quoted(dir + "/path.dat")
     << " with linespoints lc rgb '#c0392b' lw 2 pt 7 ps 0.35 title 'rover path', \\\n";
  if (first.routed) {
    gp << "  " << quoted(dir + "/route.dat")
       << " with lines dt 3 lw 2 lc rgb '#2471a3' title 'route (wavefront, at the start)', \\\n"
       << "  " << quoted(dir + "/aim.dat")
       << " with points pt 6 ps 2 lw 2 lc rgb '#2471a3' title 'flow aimed here at the start', "
          "\\\n";
  }
  gp << "  " << quoted(dir + "/start.dat")
     << " with vectors head filled lc rgb '#1e8449' lw 3 title 'start pose', \\\n"
     << "  " << quoted(dir + "/goal.dat")
     << " using 1:2 with points pt 3 ps 2.5 lw 2 lc rgb '#8e44ad' title 'goal'"
     << (input.bounded ? ", \\\n  NaN with lines dt 2 lw 2 lc rgb '#333333' title 'workspace'\n"
                       : "\n");
  const bool wrote = write_file(dir + "/streamlines.dat",
                                trace_streamlines(planner, start, alpha_rad, box, input.obstacles,
                                                  input.flow_margin_m),
                                error) &&
                     write_file(dir + "/obstacles.dat", obstacles.str(), error) &&
                     write_file(dir + "/path.dat", path.str(), error) &&
                     write_file(dir + "/start.dat", start_data.str(), error) &&
                     write_file(dir + "/goal.dat", goal.str(), error) &&
                     write_file(dir + "/route.dat", route.str(), error) &&
                     write_file(dir + "/aim.dat", aim.str(), error) &&
                     write_file(dir + "/plot.gp", gp.str(), error);
  if (!wrote) {
    remove_dir(dir, files);
    return false;
  }
  const std::string command = "gnuplot " + dir + "/plot.gp > " + dir + "/gnuplot.log 2>&1";
  const int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream log(dir + "/gnuplot.log");
    std::stringstream text;
    text << log.rdbuf();
    *error =
        "gnuplot failed (is gnuplot with the pngcairo terminal installed? Debian: "
        "gnuplot-nox): " +
        text.str();
    remove_dir(dir, files);
    return false;
  }
  struct stat st {};
  if (stat((dir + "/plot.png").c_str(), &st) != 0 || st.st_size == 0) {
    *error = "gnuplot wrote no PNG";
    remove_dir(dir, files);
    return false;
  }
  // The target appears whole or not at all.
  std::string png;
  const bool read = tools::read_file(dir + "/plot.png", &png, error);
  remove_dir(dir, files);
  return read && tools::write_file_atomically(png_path, png, error);
}

}  // namespace rovernav::tools::plan
