// rovernav-plan: the potential-flow planner (paper section 5.2) and the step choice (5.2.3) in
// closed loop with an ideal motion model, on an obstacle field from a CSV file.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "fsw/config/planning_config.hpp"
#include "tools/common/file_io.hpp"
#include "tools/plan/closed_loop.hpp"
#include "tools/plan/obstacle_csv.hpp"
#include "tools/plan/plot.hpp"

namespace {

using namespace rovernav;
using namespace rovernav::tools::plan;

constexpr int kExitReached = 0;
constexpr int kExitFailure = 1;  // an output could not be written
constexpr int kExitBadInput = 2;
constexpr int kExitNotReached = 3;

const char* const kUsage =
    "usage: rovernav-plan --obstacles obs.csv --start X,Y,THETA --goal X,Y\n"
    "                     [--workspace XMIN,YMIN,XMAX,YMAX] [--max-steps N]\n"
    "                     [--out path.csv] [--plot path.png]\n"
    "\n"
    "Drives the potential-flow planner of Hoffman et al. 1999, section 5.2, and its step choice\n"
    "(turn 10 deg when the heading is more than 5 deg off the streamline, else drive 20 cm) in\n"
    "closed loop with an ideal motion model: every step does exactly what it commands.\n"
    "\n"
    "  --obstacles FILE  CSV with the header kind,x_m,y_m,a_m,b_m,tilt_deg; kind is cylinder\n"
    "                    (radius a_m; b_m and tilt_deg ignored, may be empty) or ellipse\n"
    "                    (semi-axes a_m >= b_m > 0, major axis tilt_deg counter-clockwise from\n"
    "                    +X). World frame, metres. Blank lines and lines starting with # are\n"
    "                    skipped. At most 32 obstacles (the planner's capacity). The rover is a\n"
    "                    point: give obstacles grown by the rover's half width.\n"
    "  --start X,Y,THETA start pose: metres, heading THETA in radians counter-clockwise from +X\n"
    "  --goal X,Y        goal position, metres; reached within 0.20 m\n"
    "  --workspace XMIN,YMIN,XMAX,YMAX\n"
    "                    keep the rover centre inside this rectangle (metres; e.g. a pit's walls\n"
    "                    less the radius the footprint sweeps turning in place); the start and\n"
    "                    the goal must be inside it. With a workspace the planner also keeps a\n"
    "                    route (a wavefront over a 5 cm grid of it): when the goal is out of\n"
    "                    clear line the flow aims at the route's farthest point in clear line\n"
    "  --max-steps N     steps (turns and drives) before giving up (default 1000)\n"
    "  --out FILE        write the path there (default: standard output) as CSV with the header\n"
    "                    step,x_m,y_m,theta_rad,action: row 0 is the start (action start), row k\n"
    "                    the pose after step k and its action (turn_left, turn_right, forward);\n"
    "                    the last row is where the rover stopped\n"
    "  --plot FILE       also draw streamlines, obstacles and path as a PNG (needs gnuplot with\n"
    "                    the pngcairo terminal; Debian package gnuplot-nox); with a workspace,\n"
    "                    also the route from the start and the point the flow aims at there\n"
    "  --help            this text\n"
    "\n"
    "The summary goes to standard output, or to standard error when the path does.\n"
    "Exit status: 0 goal reached; 3 not reached (the summary says why); 2 bad input (unknown\n"
    "kind, b_m > a_m, a size <= 0, start or goal inside an obstacle, a malformed option);\n"
    "1 an output file could not be written.\n";

int bad_input(const std::string& message) {
  std::fprintf(stderr, "rovernav-plan: %s\n(rovernav-plan --help for usage)\n", message.c_str());
  return kExitBadInput;
}

bool parse_numbers(const std::string& text, std::size_t count, double* out) {
  std::size_t start = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i + 1 < count) != (comma != std::string::npos)) {
      return false;  // too few or too many fields
    }
    const std::string field = text.substr(start, comma - start);
    char* end = nullptr;
    errno = 0;
    out[i] = std::strtod(field.c_str(), &end);
    if (field.empty() || errno != 0 || *end != '\0' || !std::isfinite(out[i])) {
      return false;
    }
    start = comma + 1;
  }
  return true;
}

std::string describe(const ObstacleRow& row, const std::string& file) {
  char text[200];
  const planning::Obstacle& o = row.obstacle;
  if (o.kind == planning::ObstacleKind::kCylinder) {
    std::snprintf(text, sizeof text, "%s line %d: cylinder at (%.3f, %.3f), radius %.3f m",
                  file.c_str(), row.line, o.x_m, o.y_m, o.a_m);
  } else {
    std::snprintf(text, sizeof text,
                  "%s line %d: ellipse at (%.3f, %.3f), semi-axes %.3f x %.3f m, tilt %.1f deg",
                  file.c_str(), row.line, o.x_m, o.y_m, o.a_m, o.b_m,
                  o.tilt_rad * 180.0 / geometry::kPi);
  }
  return text;
}

std::string path_csv(const LoopResult& result) {
  std::ostringstream out;
  out << "step,x_m,y_m,theta_rad,action\n";
  char line[160];
  for (const PathRow& row : result.rows) {
    std::snprintf(line, sizeof line, "%d,%.6f,%.6f,%.6f,%s\n", row.step, row.pose.x_m, row.pose.y_m,
                  row.pose.theta_rad, row.step == 0 ? "start" : motion::step_name(row.action));
    out << line;
  }
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string obstacles_path, out_path, plot_path;
  double start[3] = {0, 0, 0};
  double goal[2] = {0, 0};
  bool have_start = false, have_goal = false;
  LoopOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (i + 1 >= argc) {
      return bad_input("unknown option or missing value: '" + arg + "'");
    }
    const std::string value = argv[++i];
    if (arg == "--obstacles") {
      obstacles_path = value;
    } else if (arg == "--start") {
      if (!parse_numbers(value, 3, start)) {
        return bad_input("--start needs X,Y,THETA (three numbers; metres, radians), got '" + value +
                         "'");
      }
      have_start = true;
    } else if (arg == "--goal") {
      if (!parse_numbers(value, 2, goal)) {
        return bad_input("--goal needs X,Y (two numbers, metres), got '" + value + "'");
      }
      have_goal = true;
    } else if (arg == "--workspace") {
      double w[4];
      if (!parse_numbers(value, 4, w) || !(w[0] < w[2]) || !(w[1] < w[3])) {
        return bad_input(
            "--workspace needs XMIN,YMIN,XMAX,YMAX (four numbers, metres, min < max), "
            "got '" +
            value + "'");
      }
      options.bounded = true;
      options.workspace = planning::Workspace{w[0], w[1], w[2], w[3]};
    } else if (arg == "--max-steps") {
      char* end = nullptr;
      const long n = std::strtol(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || n < 1 || n > 1'000'000) {
        return bad_input("--max-steps needs a whole number from 1 to 1000000, got '" + value + "'");
      }
      options.max_steps = static_cast<int>(n);
    } else if (arg == "--out") {
      out_path = value;
    } else if (arg == "--plot") {
      plot_path = value;
    } else {
      return bad_input("unknown option '" + arg + "'");
    }
  }
  if (obstacles_path.empty() || !have_start || !have_goal) {
    return bad_input("--obstacles, --start and --goal are required");
  }

  std::vector<ObstacleRow> rows;
  std::string error;
  if (!read_obstacles_csv(obstacles_path, &rows, &error)) {
    return bad_input(error);
  }
  if (rows.size() > config::kMaxPlanningObstacles) {
    return bad_input(obstacles_path + " has " + std::to_string(rows.size()) +
                     " obstacles; the planner holds at most " +
                     std::to_string(config::kMaxPlanningObstacles));
  }
  const planning::Workspace& w = options.workspace;
  if (options.bounded) {
    for (int i = 0; i < 2; ++i) {
      const double x = i == 0 ? start[0] : goal[0];
      const double y = i == 0 ? start[1] : goal[1];
      if (x < w.x_min_m || x > w.x_max_m || y < w.y_min_m || y > w.y_max_m) {
        char text[160];
        std::snprintf(text, sizeof text, "the %s (%.3f, %.3f) is outside the --workspace",
                      i == 0 ? "start" : "goal", x, y);
        return bad_input(text);
      }
    }
  }
  std::vector<planning::Obstacle> obstacles;
  for (const ObstacleRow& row : rows) {
    char where[120];
    if (planning::contains(row.obstacle, start[0], start[1])) {
      std::snprintf(where, sizeof where, "the start (%.3f, %.3f) is inside the obstacle of ",
                    start[0], start[1]);
      return bad_input(where + describe(row, obstacles_path));
    }
    if (planning::contains(row.obstacle, goal[0], goal[1])) {
      std::snprintf(where, sizeof where, "the goal (%.3f, %.3f) is inside the obstacle of ",
                    goal[0], goal[1]);
      return bad_input(where + describe(row, obstacles_path) + " (unreachable)");
    }
    obstacles.push_back(row.obstacle);
  }

  const geometry::Pose2 start_pose{start[0], start[1], geometry::wrap_angle_rad(start[2])};
  const LoopResult result = run_closed_loop(obstacles, start_pose, goal[0], goal[1], options);
  if (result.end == LoopEnd::kRejected) {
    return bad_input(result.reason);
  }

  const std::string csv = path_csv(result);
  if (out_path.empty()) {
    std::fputs(csv.c_str(), stdout);
  } else if (!tools::write_file_atomically(out_path, csv, &error)) {
    std::fprintf(stderr, "rovernav-plan: %s\n", error.c_str());
    return kExitFailure;
  }
  FILE* summary = out_path.empty() ? stderr : stdout;
  const bool reached = result.end == LoopEnd::kReached;
  std::fprintf(summary, "%s%s: %d forward, %d left turns, %d right turns\n",
               reached ? "" : "not reached: ", result.reason.c_str(), result.forwards,
               result.left_turns, result.right_turns);
  std::fprintf(summary,
               "path %.2f m, straight line %.2f m, ratio %.3f; final distance to goal %.2f m\n",
               result.path_length_m, result.straight_line_m,
               result.straight_line_m > 0.0 ? result.path_length_m / result.straight_line_m : 0.0,
               result.final_distance_m);
  std::fprintf(summary,
               "planner: %u plans; guarded %u, nudged %u, final approach %u, aimed along the route "
               "%u, no route %u\n",
               static_cast<unsigned>(result.stats.plans),
               static_cast<unsigned>(result.stats.guarded),
               static_cast<unsigned>(result.stats.nudges),
               static_cast<unsigned>(result.stats.final_approaches),
               static_cast<unsigned>(result.stats.routed),
               static_cast<unsigned>(result.stats.route_failures));

  if (!plot_path.empty()) {
    const planning::PlannerConfig planner = planning::default_planner_config();
    PlotInput input{
        obstacles,
        goal[0],
        goal[1],
        planner.goal_radius_m,
        planner.flow_margin_m,
        &result,
        std::string("rovernav-plan: ") + (reached ? "" : "not reached: ") + result.reason,
        options.bounded,
        options.workspace};
    if (!write_plot(input, plot_path, &error)) {
      std::fprintf(stderr, "rovernav-plan: %s\n", error.c_str());
      return kExitFailure;
    }
    std::fprintf(summary, "plot written to %s\n", plot_path.c_str());
  }
  return reached ? kExitReached : kExitNotReached;
}
