#pragma once
// The plot of a planned path like the paper's Figs. 18 and 19: streamlines of the flow (as
// planned from the start pose), the obstacles, the rover path, start and goal. Data files and a
// gnuplot script go to a temporary directory; gnuplot (pngcairo) writes the PNG.
#include <string>
#include <vector>

#include "fsw/planning/planner.hpp"
#include "fsw/planning/potential_flow.hpp"
#include "tools/plan/closed_loop.hpp"

namespace rovernav::tools::plan {

struct PlotInput {
  std::vector<planning::Obstacle> obstacles;
  double goal_x_m;
  double goal_y_m;
  double goal_radius_m;
  double flow_margin_m;
  const LoopResult* result;
  std::string title;
  bool bounded = false;             //!< draw `workspace`
  planning::Workspace workspace{};  //!< where the rover centre may go
};

//! Writes the PNG at png_path (atomically: a temporary file renamed); false with a message.
bool write_plot(const PlotInput& input, const std::string& png_path, std::string* error);

}  // namespace rovernav::tools::plan
