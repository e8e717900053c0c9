// Instructions per planning step (paper section 5.2) with the obstacle list full (32 obstacles),
// and per range-map obstacle extraction and reactive decision on a full 16,384-point map.
#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <vector>

#include "fsw/config/config.hpp"
#include "fsw/config/planning_config.hpp"
#include "fsw/motion/step.hpp"
#include "fsw/planning/obstacle_extractor.hpp"
#include "fsw/planning/planner.hpp"
#include "fsw/reactive/reactive.hpp"
#include "instr_section.hpp"

namespace {

using namespace rovernav;

struct Cloud {
  std::vector<Eigen::Vector3f> points;
  std::size_t size() const { return points.size(); }
  Eigen::Vector3f point(std::size_t i) const { return points[i]; }
};

// 128 x 128 points ahead of the rover (a Level-1-sized map) with three rocks on gentle ground.
Cloud full_range_map() {
  Cloud c;
  for (int i = 0; i < 128; ++i) {
    for (int j = 0; j < 128; ++j) {
      const float x = 0.4f + 0.035f * static_cast<float>(i);
      const float y = -2.0f + 0.031f * static_cast<float>(j);
      float z = 0.01f + 0.02f * x;
      const bool rock = (x > 1.0f && x < 1.3f && y > -0.2f && y < 0.1f) ||
                        (x > 2.0f && x < 2.4f && y > 0.6f && y < 1.1f) ||
                        (x > 3.1f && x < 3.3f && y > -1.4f && y < -1.0f);
      z += rock ? 0.2f : 0.0f;
      c.points.emplace_back(x, y, z);
    }
  }
  return c;
}

}  // namespace

int main() {
  static planning::Planner planner;
  if (!planner.configure(planning::default_planner_config()) || !planner.set_goal(20.0, 0.5)) {
    return 1;
  }
  // 32 obstacles, cylinders and tilted ellipses on an 8 x 4 grid 1.2 m apart.
  const geometry::Pose2 start{-1.0, 0.0, 0.0};
  for (int k = 0; k < 32; ++k) {
    const double x = 0.6 + 1.2 * (k % 8);
    const double y = -1.8 + 1.2 * (k / 8);
    const planning::Obstacle o = (k % 2 == 0) ? planning::make_cylinder(x, y, 0.3)
                                              : planning::make_ellipse(x, y, 0.4, 0.2, 0.3 * k);
    if (planner.obstacles().add_commanded(o, start) != planning::MapStatus::kAdded) {
      return 1;
    }
  }
  std::printf("obstacles: %zu (capacity %zu)\n", planner.obstacles().size(),
              config::kMaxPlanningObstacles);

  planning::PlanResult r = planner.plan(start);  // warm-up outside any section
  {
    bench::InstrSection section("plan: 32 obstacles, streamline clear");
    r = planner.plan(start);
  }
  std::printf("free plan: guarded %d nudged %d\n", r.guarded ? 1 : 0, r.nudged ? 1 : 0);

  // A pose in front of an obstacle, facing it: the guard searches for a safe heading.
  const geometry::Pose2 blocked{0.6 - 0.3 - config::kFlowMarginM - config::kStepClearanceM - 0.03,
                                0.6, 0.0};
  {
    bench::InstrSection section("plan: 32 obstacles, guard engaged");
    r = planner.plan(blocked);
  }
  std::printf("blocked plan: guarded %d\n", r.guarded ? 1 : 0);

  // A closed loop through the field: the mean cost of one planning step on a real path.
  constexpr int kSteps = 200;
  geometry::Pose2 pose = start;
  planner.clear_goal();
  planner.set_goal(10.0, 0.5);
  int planned = 0;
  {
    bench::InstrSection section("plan + step choice: closed loop to the goal");
    for (int i = 0; i < kSteps; ++i) {
      r = planner.plan(pose);
      ++planned;
      if (r.status == planning::PlanStatus::kGoalReached) {
        break;
      }
      const motion::StepKind k =
          motion::choose_step(pose.theta_rad, r.heading_rad, r.forward_clear);
      if (k == motion::StepKind::kForward) {
        pose.x_m += config::kForwardStepM * std::cos(pose.theta_rad);
        pose.y_m += config::kForwardStepM * std::sin(pose.theta_rad);
      } else {
        pose.theta_rad += (k == motion::StepKind::kTurnLeft ? 1.0 : -1.0) * config::kTurnStepRad;
      }
    }
  }
  std::printf("closed loop: %d planning steps (divide the section by this), %s\n", planned,
              r.status == planning::PlanStatus::kGoalReached ? "goal reached" : "goal not reached");

  // The route: the same 32 obstacles in a workspace the size of the bench's (the 9.1 x 4.5 m pit
  // less the radius the rover sweeps turning, 8.32 x 3.72 m: 167 x 75 cells of 5 cm), the goal
  // out of clear line. The first plan builds the route's grid, berth and wavefront; the next,
  // with the same map and goal, keeps them and only walks the route.
  planner.set_workspace({-0.669, -1.86, 7.65, 1.859});
  planner.clear_goal();
  planner.set_goal(7.2, 0.6);
  const geometry::Pose2 west{-0.5, 0.6, 0.0};
  {
    bench::InstrSection section("plan: route built (32 obstacles, pit workspace)");
    r = planner.plan(west);
  }
  std::printf("route: routed %d, aim (%.2f, %.2f), %zu x %zu cells\n", r.routed ? 1 : 0, r.aim_x_m,
              r.aim_y_m, planner.route().cells_x(), planner.route().cells_y());
  {
    bench::InstrSection section("plan: route kept (same map and goal)");
    r = planner.plan(west);
  }
  std::printf("route kept: routed %d\n", r.routed ? 1 : 0);

  const Cloud map = full_range_map();
  static planning::ObstacleExtractor extractor;
  static reactive::ReactiveAvoider avoider;
  if (!extractor.configure(planning::default_extractor_config()) ||
      !avoider.configure(reactive::default_reactive_config())) {
    return 1;
  }
  static planning::ObstacleMap obstacles;
  planning::ExtractResult e{};
  {
    bench::InstrSection section("range-map obstacles: 16,384 points");
    e = extractor.extract(map, start, &obstacles);
  }
  std::printf("extraction: %u points, %u obstacle points, %u clusters\n", e.points_read,
              e.obstacle_points, e.clusters);
  reactive::ReactiveDecision d{};
  {
    bench::InstrSection section("reactive decision: 16,384 points");
    d = avoider.decide(map);
  }
  std::printf("reactive: step %s, %u corridor points\n", motion::step_name(d.step),
              d.corridor_points);
  return 0;
}
