#pragma once
// The route: a wavefront (Dijkstra's algorithm, with Dial's bucket queue) over a grid of the
// workspace, run outward from the goal, that knows which way round the obstacles and the
// workspace's walls the goal is nearest. The potential flow does not see the walls, and superposed
// obstacles leave gaps in it that the rover cannot pass: on its own the flow leads into the pocket
// between a rock and a wall and the guard has to bring the rover back out. The planner aims the
// flow at a point of this route instead of at a goal it cannot see (planner.hpp).
//
// A cell is free when its centre is inside the workspace less the clearance and outside every
// obstacle grown by grow_m (the planner passes its margin, its clearance and half the narrowest
// way the route may take). A diagonal move needs both cells beside it free, so the route cannot
// slip between two blocked cells that touch at a corner. Costs are 5 per side and 7 per diagonal
// (sqrt 2 to 1%), and more (up to 4 per move, fading with distance) into a cell nearer than
// config::kRouteBerthM to a blocked cell or the grid's edge: where there is room the route keeps a
// berth, as the flow does, rather than graze obstacles and walls.
#include <array>
#include <cstddef>
#include <cstdint>

#include "fsw/config/planning_config.hpp"
#include "fsw/planning/obstacle_map.hpp"
#include "fsw/planning/workspace.hpp"

namespace rovernav::planning {

class RouteGrid {
 public:
  //! Cost of a cell the wavefront did not reach.
  static constexpr std::uint32_t kUnreached = 0xFFFF'FFFFU;
  //! Buckets of the wavefront's queue, one per cost modulo this: more than the dearest move.
  static constexpr std::uint32_t kQueueBuckets = 16U;
  //! Largest clearance_units() kept (51 cells): the berth only looks config::kRouteBerthM out.
  static constexpr std::uint8_t kBerthCap = 0xFFU;
  static_assert(5.0 * config::kRouteBerthM / config::kRouteCellM < kBerthCap,
                "the berth lies within the clearances kept");

  RouteGrid() = default;

  //! Lays the grid over the workspace less clearance_m (cells of config::kRouteCellM, coarser
  //! when the workspace needs more than config::kRouteMaxCells), blocks every cell whose centre is
  //! inside an obstacle grown by grow_m (and, `with_uncertainty`, by its growth for the pose's
  //! uncertainty: ObstacleMap::grown), and runs the wavefront from the free cell nearest the goal
  //! (within config::kRouteEntryRadiusM). False (no route) when the workspace is empty or there is
  //! no free cell near the goal. With the same inputs as the last build it keeps the grid it has
  //! (the map and the goal did not change) and returns the same answer.
  bool build(const Workspace& workspace, double clearance_m, const ObstacleMap& obstacles,
             double grow_m, double goal_x_m, double goal_y_m, bool with_uncertainty = true);
  //! True after a successful build().
  bool valid() const { return valid_; }

  //! Where the route from (x, y) starts: the free cell nearest (x, y), within
  //! config::kRouteEntryRadiusM; -1 when there is none or the wavefront did not reach it (cut off
  //! from the goal).
  std::int32_t entry(double x_m, double y_m) const;
  //! The next cell down the route from a reached cell (its cheapest neighbour); -1 at the goal.
  std::int32_t next(std::int32_t cell) const;
  //! Route cost from a reached cell to the goal, metres: the route's length, plus up to 0.8 times
  //! as much again along stretches nearer than config::kRouteBerthM to a blocked cell or the
  //! grid's edge.
  double distance_m(std::int32_t cell) const;
  //! Chamfer distance from a cell to the nearest blocked cell or beyond the grid's edge, in
  //! fifths of a cell (5 per side, 7 per diagonal), at most kBerthCap.
  std::uint32_t clearance_units(std::int32_t cell) const;
  //! Centre of a cell, world frame.
  double x_m(std::int32_t cell) const;
  double y_m(std::int32_t cell) const;
  //! True when the cell's centre lies in a grown obstacle.
  bool blocked(std::int32_t cell) const;
  //! The cell whose centre is nearest (x, y); -1 outside the grid.
  std::int32_t cell_at(double x_m, double y_m) const;

  std::size_t cells_x() const { return nx_; }
  std::size_t cells_y() const { return ny_; }
  double cell_size_m() const { return cell_m_; }

 private:
  bool same_inputs(const Workspace& workspace, double clearance_m, const ObstacleMap& obstacles,
                   double grow_m, double goal_x_m, double goal_y_m, bool with_uncertainty) const;
  //! The free cell nearest (x, y) within config::kRouteEntryRadiusM; -1 when none.
  std::int32_t nearest_free(double x_m, double y_m) const;
  void measure_berth();
  std::uint32_t berth_cost(std::int32_t cell) const;
  bool free_cell(std::int32_t ix, std::int32_t iy) const;
  bool blocked_at(std::size_t i) const { return ((blocked_[i >> 5U] >> (i & 31U)) & 1U) != 0U; }
  //! The moves (bit k: the k-th of the eight) from a cell that end in a free cell and, diagonally,
  //! have both cells beside them free.
  std::uint32_t allowed_moves(std::int32_t cell) const;
  //! Gives a cell a cheaper cost and queues it (in its cost's bucket).
  void relax(std::int32_t cell, std::uint32_t cost);
  //! Takes a queued cell out of its bucket.
  void unlink(std::int32_t cell);
  //! Takes out and returns a cheapest queued cell; the queue is not empty.
  std::int32_t pop();

  bool valid_ = false;
  // The last build's inputs.
  bool built_ = false;
  Workspace workspace_{};
  double clearance_m_ = 0.0;
  double grow_m_ = 0.0;
  double goal_x_m_ = 0.0;
  double goal_y_m_ = 0.0;
  std::size_t obstacle_count_ = 0;
  std::array<Obstacle, config::kMaxPlanningObstacles> obstacles_{};  // as the grid saw them
  double x0_m_ = 0.0;                                                // centre of cell 0
  double y0_m_ = 0.0;
  double cell_m_ = 0.0;  // set by build(); zero-initialised keeps the planner in .bss
  std::size_t nx_ = 0;
  std::size_t ny_ = 0;
  std::size_t queued_ = 0;
  std::uint32_t bucket_cost_ = 0;  // the cost of the cheapest queued cells (or below it)
  std::array<std::uint16_t, kQueueBuckets> bucket_head_{};  // first cell of each bucket
  std::array<std::uint32_t, (config::kRouteMaxCells + 31U) / 32U> blocked_{};  // a bit per cell
  std::uint32_t berth_units_ = 0;
  std::array<std::uint8_t, config::kRouteMaxCells> berth_{};  // clearance_units() of each cell
  std::array<std::uint32_t, config::kRouteMaxCells> cost_{};
  std::array<std::uint16_t, config::kRouteMaxCells> queue_next_{};  // the next cell in its bucket
  std::array<std::uint16_t, config::kRouteMaxCells> queue_prev_{};  // the one before it
};

}  // namespace rovernav::planning
