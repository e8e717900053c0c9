#pragma once
// The planner and the step choice in closed loop with an ideal motion model: every step does
// exactly what it commands (a turn of config::kTurnStepRad, a drive of config::kForwardStepM).
// Host-only: the tool `rovernav-plan` and the closed-loop tests use it.
#include <cstdint>
#include <string>
#include <vector>

#include "fsw/geometry/pose2.hpp"
#include "fsw/motion/step.hpp"
#include "fsw/planning/planner.hpp"

namespace rovernav::tools::plan {

struct LoopOptions {
  int max_steps = 1000;  //!< steps (turns and drives) before giving up
  planning::PlannerConfig planner = planning::default_planner_config();
  bool bounded = false;             //!< give the planner `workspace`
  planning::Workspace workspace{};  //!< the rectangle the rover centre must stay in
};

//! How a run ended.
enum class LoopEnd { kReached, kStepLimit, kEnteredObstacle, kRejected };

//! One row of path.csv: the pose after `step` steps and the step that led there.
struct PathRow {
  int step;
  geometry::Pose2 pose;
  motion::StepKind action;  //!< kNone for row 0, the start
};

struct LoopResult {
  LoopEnd end = LoopEnd::kStepLimit;
  std::vector<PathRow> rows;
  int forwards = 0;
  int left_turns = 0;
  int right_turns = 0;
  double path_length_m = 0.0;       //!< distance driven
  double straight_line_m = 0.0;     //!< start to goal
  double final_distance_m = 0.0;    //!< rover to goal at the end
  double closest_distance_m = 0.0;  //!< nearest the rover came to the goal
  int entered_obstacle = -1;        //!< index of the obstacle entered, -1 when none
  std::string reason;               //!< why it ended, one line
  planning::PlannerStats stats{};
};

//! True when the straight move p0 -> p1 passes through the interior of o (an exact test written
//! independently of the planner's guard, so that the loop checks the planner).
bool move_enters(const planning::Obstacle& o, double x0_m, double y0_m, double x1_m, double y1_m);

//! The ideal motion model: the pose after `step`.
geometry::Pose2 apply_step(const geometry::Pose2& pose, motion::StepKind step);

//! Runs plan -> choose_step -> ideal step until the goal is reached, the step limit, or (a
//! defect) a move into an obstacle. Obstacles beyond the planner's capacity are rejected.
LoopResult run_closed_loop(const std::vector<planning::Obstacle>& obstacles,
                           const geometry::Pose2& start, double goal_x_m, double goal_y_m,
                           const LoopOptions& options);

}  // namespace rovernav::tools::plan
