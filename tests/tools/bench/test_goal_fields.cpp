// The goal trials' designated obstacle fields (the fields the bench gives the planner) driven by
// the planner and step choice with an ideal motion model (tools/plan closed loop): with perfect
// localisation the goal trials must reach their goals, never enter an obstacle and never touch a
// wall. What the bench then measures beyond this is localisation, not planning. Release build: 33 s
// (most of it building the 80 worlds and their redraws).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fsw/config/planning_config.hpp"
#include "fsw/geometry/pose2.hpp"
#include "host_sim/sim/world.hpp"
#include "tools/bench/trials.hpp"
#include "tools/plan/closed_loop.hpp"
#include "tools/plan/obstacle_csv.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::bench;

TEST_GROUP(GoalTrialFields){};

TEST(GoalTrialFields, IdealLocalisationReachesTheGoalsOfSeedsOneToForty) {
  int fields = 0;
  int reached = 0;
  int entered = 0;
  int left_pit = 0;
  long steps = 0;
  for (Scenario scenario : {Scenario::kUnobstructed, Scenario::kObstructed}) {
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      // GIVEN the trial's world and the obstacles the operator designates in it
      TrialOptions options;
      options.seed = seed;
      const TrialSetup setup = make_trial(scenario, options);
      const sim::World world(setup.sim.world);
      std::vector<planning::Obstacle> obstacles;
      for (const ObstacleEllipse& e : designated_obstacles(setup, world)) {
        obstacles.push_back(planner_obstacle(e));
      }
      // WHEN the planner steps an ideal rover from the start (a trial's iteration limit)
      tools::plan::LoopOptions loop;
      loop.max_steps = static_cast<int>(setup.max_iterations);
      loop.bounded = true;
      loop.workspace = setup.workspace;
      const tools::plan::LoopResult r = tools::plan::run_closed_loop(
          obstacles, setup.start, setup.goal_x_m, setup.goal_y_m, loop);
      ++fields;
      bool out = false;
      for (const tools::plan::PathRow& row : r.rows) {  // the simulator's wall rule
        const double c = std::cos(row.pose.theta_rad);
        const double s = std::sin(row.pose.theta_rad);
        for (int corner = 0; corner < 4; ++corner) {
          const double x =
              (corner & 1) ? setup.sim.rover.half_length_m : -setup.sim.rover.half_length_m;
          const double y =
              (corner & 2) ? setup.sim.rover.half_width_m : -setup.sim.rover.half_width_m;
          out = out || !world.inside(row.pose.x_m + c * x - s * y, row.pose.y_m + s * x + c * y);
        }
      }
      left_pit += out ? 1 : 0;
      entered += r.entered_obstacle >= 0 ? 1 : 0;
      if (r.end == tools::plan::LoopEnd::kReached) {
        ++reached;
        steps += static_cast<long>(r.rows.size()) - 1;
      } else {
        std::printf("\n%s seed %llu: %s", setup.name.c_str(), static_cast<unsigned long long>(seed),
                    r.reason.c_str());
      }
    }
  }
  std::printf(
      "\ngoal trial fields: %d of %d reached, mean %.1f steps, %d entered an obstacle, %d "
      "touched a wall\n",
      reached, fields, reached > 0 ? static_cast<double>(steps) / reached : 0.0, entered, left_pit);
  // THEN every goal is reached within the trial's iterations, and no step enters an obstacle or
  // touches a wall. Before the final approach (a near goal in clear line is driven to straight)
  // two were not: unobstructed seed 9 needed 219 steps, and on obstructed seed 5 the rover came to
  // rest 0.42 m from the goal behind an obstacle and shuttled there in a limit cycle of the flow
  // (fsw/planning/README.md).
  LONGS_EQUAL(fields, reached);
  LONGS_EQUAL(0, entered);
  LONGS_EQUAL(0, left_pit);
}

TEST(GoalTrialFields, TheCorridorSearchFindsBlockedAndOpenFields) {
  // GIVEN the obstructed trial of seed 1 with its designated obstacles
  TrialOptions options;
  const TrialSetup setup = make_trial(Scenario::kObstructed, options);
  const std::vector<ObstacleEllipse> field =
      designated_obstacles(setup, sim::World(setup.sim.world));
  // THEN the goal is reachable past the ends of the row
  CHECK(goal_reachable(setup, field, kGoalCorridorM));
  // WHEN a wall of an ellipse spans the pit between start and goal  THEN it is not
  std::vector<ObstacleEllipse> blocked = field;
  blocked.push_back(ObstacleEllipse{4.5, 2.25, 3.0, 0.3, 1.5707963267948966});
  CHECK_FALSE(goal_reachable(setup, blocked, kGoalCorridorM));
  // AND two circles on the walls at X = 4.5 leave a way between them only when it is at least the
  // corridor wide after the planner's margins (0.0 m: blocked; 0.3 m: open)
  const double keep_m = config::kFlowMarginM + config::kStepClearanceM;
  const double span_m = setup.workspace.y_max_m - setup.workspace.y_min_m;
  for (const double free_m : {0.0, 0.3}) {
    const double r_m = 0.5 * (span_m - free_m) - keep_m;
    const std::vector<ObstacleEllipse> gap{
        ObstacleEllipse{4.5, setup.workspace.y_min_m, r_m, r_m, 0.0},
        ObstacleEllipse{4.5, setup.workspace.y_max_m, r_m, r_m, 0.0}};
    CHECK_EQUAL(free_m > kGoalCorridorM, goal_reachable(setup, gap, kGoalCorridorM));
  }
}

TEST(GoalTrialFields, RocksAreDrawnAgainOnlyWhereTheyBlockTheGoal) {
  // GIVEN seed 4 of the unobstructed trial, whose first draw of rocks leaves no way to the goal
  TrialOptions options;
  options.seed = 4;
  TrialSetup setup = make_trial(Scenario::kUnobstructed, options);
  // THEN the trial uses a later draw, which leaves one, and the first draw does not
  CHECK(setup.sim.world.rock_draw > 0U);
  CHECK(goal_reachable(setup, designated_obstacles(setup, sim::World(setup.sim.world)),
                       kGoalCorridorM));
  const std::uint32_t used = setup.sim.world.rock_draw;
  setup.sim.world.rock_draw = 0;
  CHECK_FALSE(goal_reachable(setup, designated_obstacles(setup, sim::World(setup.sim.world)),
                             kGoalCorridorM));
  // AND the choice is deterministic; a seed whose first draw is open keeps it
  LONGS_EQUAL(used, make_trial(Scenario::kUnobstructed, options).sim.world.rock_draw);
  options.seed = 1;
  LONGS_EQUAL(0, make_trial(Scenario::kUnobstructed, options).sim.world.rock_draw);
}

TEST(GoalTrialFields, TheObstacleCsvIsWhatRovernavPlanReads) {
  // GIVEN the designated obstacles of the obstructed trial, seed 1 (the row is an ellipse, the
  // rocks cylinders)
  TrialOptions options;
  const TrialSetup setup = make_trial(Scenario::kObstructed, options);
  const std::vector<ObstacleEllipse> field =
      designated_obstacles(setup, sim::World(setup.sim.world));
  // WHEN the bench writes them and the planner tool reads them back
  const std::string path = "goal_fields_obstacles.csv";
  std::string error;
  CHECK_TRUE_TEXT(write_obstacle_csv(path, field, &error), error.c_str());
  std::vector<tools::plan::ObstacleRow> rows;
  CHECK_TRUE_TEXT(tools::plan::read_obstacles_csv(path, &rows, &error), error.c_str());
  // THEN every obstacle comes back as the planner was given it
  LONGS_EQUAL(field.size(), rows.size());
  for (std::size_t i = 0; i < field.size(); ++i) {
    const planning::Obstacle want = planner_obstacle(field[i]);
    const planning::Obstacle& got = rows[i].obstacle;
    CHECK(want.kind == got.kind);
    DOUBLES_EQUAL(want.x_m, got.x_m, 1e-6);
    DOUBLES_EQUAL(want.y_m, got.y_m, 1e-6);
    DOUBLES_EQUAL(want.a_m, got.a_m, 1e-6);
    DOUBLES_EQUAL(want.b_m, got.b_m, 1e-6);
    DOUBLES_EQUAL(std::remainder(want.tilt_rad - got.tilt_rad, geometry::kPi), 0.0, 1e-6);
  }
  std::remove(path.c_str());
}
