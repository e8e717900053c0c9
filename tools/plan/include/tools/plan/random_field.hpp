#pragma once
// Seeded random obstacle fields in the paper's 9.1 x 4.5 m rover pit for closed-loop trials:
// 3 to 12 cylinders and tilted ellipses, every gap between two obstacles (and between an
// obstacle and the pit wall) at least 0.5 m, so the free space is connected and every goal is
// reachable; start and goal at opposite ends of the pit, clear of every obstacle.
#include <cstdint>
#include <vector>

#include "fsw/geometry/pose2.hpp"
#include "fsw/planning/potential_flow.hpp"

namespace rovernav::tools::plan {

struct FieldSpec {
  double width_m = 9.1;
  double height_m = 4.5;
  int min_obstacles = 3;
  int max_obstacles = 12;
  double min_gap_m = 0.5;             //!< between obstacles, and obstacle to wall
  double endpoint_clearance_m = 0.3;  //!< start and goal to any obstacle
  double endpoint_band_m = 1.5;       //!< start and goal within this of the two short walls
  double min_radius_m = 0.2;          //!< cylinder radius range
  double max_radius_m = 0.7;
  double min_major_m = 0.3;  //!< ellipse semi-major axis range
  double max_major_m = 1.0;
  double min_minor_m = 0.15;  //!< ellipse semi-minor axis lower bound
};

struct Field {
  std::vector<planning::Obstacle> obstacles;
  geometry::Pose2 start;
  double goal_x_m;
  double goal_y_m;
};

//! The field of this seed (the same seed always gives the same field).
Field generate_field(std::uint64_t seed, const FieldSpec& spec = FieldSpec{});

//! Distance from a point outside the obstacle to its boundary; 0 when inside.
double distance_to_obstacle(const planning::Obstacle& o, double x_m, double y_m);

//! Smallest gap between two obstacles (boundary to boundary); negative when they overlap.
double gap_between(const planning::Obstacle& a, const planning::Obstacle& b);

}  // namespace rovernav::tools::plan
