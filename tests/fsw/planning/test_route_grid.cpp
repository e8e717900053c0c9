// The route grid: a wavefront from the goal over the workspace, around grown obstacles.
#include <cmath>
#include <cstdint>

#include "fsw/planning/obstacle_map.hpp"
#include "fsw/planning/route_grid.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::planning;

namespace {

Obstacle cylinder(double x_m, double y_m, double r_m) {
  return Obstacle{ObstacleKind::kCylinder, x_m, y_m, r_m, r_m, 0.0};
}

// The planner's grow: margin 0.05 + clearance 0.02 + half a 0.10 m corridor.
constexpr double kGrowM = 0.12;
constexpr double kClearanceM = 0.02;
const Workspace kPit{0.0, 0.0, 6.0, 3.0};

// Follows next() from the entry of (x, y) to the end; the number of moves, or -1 when a move does
// not lower the cost or the route never ends.
int follow(const RouteGrid& grid, double x_m, double y_m, std::int32_t* last) {
  std::int32_t cell = grid.entry(x_m, y_m);
  *last = cell;
  const std::size_t cells = grid.cells_x() * grid.cells_y();
  for (std::size_t moves = 0; moves <= cells && cell >= 0; ++moves) {
    const std::int32_t n = grid.next(cell);
    if (n < 0) {
      return static_cast<int>(moves);
    }
    if (!(grid.distance_m(n) < grid.distance_m(cell)) || grid.blocked(n)) {
      return -1;
    }
    *last = cell = n;
  }
  return -1;
}

}  // namespace

TEST_GROUP(RouteGrid) {
  ObstacleMap map;
  RouteGrid grid;
  void add(const Obstacle& o) {
    CHECK(map.add_commanded(o, {-50.0, -50.0, 0.0}) == MapStatus::kAdded);
  }
};

TEST(RouteGrid, OpenGroundGivesTheGridDistance) {
  // GIVEN an empty 6 x 3 m workspace and a goal at (5, 1.5)
  CHECK(grid.build(kPit, kClearanceM, map, kGrowM, 5.0, 1.5));
  CHECK(grid.valid());
  DOUBLES_EQUAL(0.05, grid.cell_size_m(), 1e-12);
  LONGS_EQUAL(120, grid.cells_x());  // (6 - 2 x 0.02) / 0.05 + 1
  LONGS_EQUAL(60, grid.cells_y());
  // THEN along an axis the route is the straight line, to a cell
  const std::int32_t along = grid.entry(1.0, 1.5);
  CHECK(along >= 0);
  DOUBLES_EQUAL(4.0, grid.distance_m(along), 0.05);
  // AND off the axes, more than the berth (0.4 m) from the walls, it is at most 7.8 % longer
  // (8-connected moves, costs 5 and 7: at worst (5 + 2 t) / (5 sqrt(1 + t^2)) = 1.077, t = 0.4)
  for (const double y_m : {0.5, 0.9, 2.1, 2.5}) {
    const double straight_m = std::hypot(4.0, 1.5 - y_m);
    const double route_m = grid.distance_m(grid.entry(1.0, y_m));
    CHECK(route_m > straight_m - 0.05);
    CHECK(route_m < 1.078 * straight_m + 0.05);
  }
  // AND every move down the route lowers its length and it ends at the goal's cell
  std::int32_t last = -1;
  CHECK(follow(grid, 1.0, 0.5, &last) > 0);
  LONGS_EQUAL(grid.cell_at(5.0, 1.5), last);
}

TEST(RouteGrid, TheRouteTakesAGapWideEnoughAndGoesRoundOneThatIsNot) {
  // GIVEN two cylinders on the lower and upper edges at X = 3 whose grown circles leave a gap
  // of 0.3 m between them, the only way across
  const double r_m = 0.5 * (3.0 - 0.3) - kGrowM;
  add(cylinder(3.0, 0.0, r_m));
  add(cylinder(3.0, 3.0, r_m));
  CHECK(grid.build(kPit, kClearanceM, map, kGrowM, 5.0, 1.5));
  // THEN the route from (1, 1.5) runs through the gap, the only way
  std::int32_t cell = grid.entry(1.0, 1.5);
  CHECK(cell >= 0);
  bool through = false;
  for (std::size_t i = 0; i < grid.cells_x() * grid.cells_y() && cell >= 0; ++i) {
    through = through ||
              (std::fabs(grid.x_m(cell) - 3.0) < 0.035 && std::fabs(grid.y_m(cell) - 1.5) < 0.15);
    cell = grid.next(cell);
  }
  CHECK(through);
  // WHEN the gap is closed (grown circles 2 cm into each other)
  map.clear();
  const double closed_m = 0.5 * (3.0 + 0.02) - kGrowM;
  add(cylinder(3.0, 0.0, closed_m));
  add(cylinder(3.0, 3.0, closed_m));
  CHECK(grid.build(kPit, kClearanceM, map, kGrowM, 5.0, 1.5));
  // THEN the rover's side is cut off from the goal, and the goal's side is not
  LONGS_EQUAL(-1, grid.entry(1.0, 1.5));
  CHECK(grid.entry(4.0, 1.5) >= 0);
}

TEST(RouteGrid, ThePocketBetweenARockAndTheWallIsNotAWay) {
  // GIVEN a long ellipse across the middle whose ends leave 0.4 m to the walls, and beyond its
  // lower end a cylinder that closes the way along the lower wall (the bench's obstructed seed 26)
  add(Obstacle{ObstacleKind::kEllipse, 3.0, 1.5, 1.0, 0.3, 0.5 * 3.141592653589793});
  add(cylinder(3.4, 0.2, 0.5));
  CHECK(grid.build(kPit, kClearanceM, map, kGrowM, 5.0, 1.5));
  // THEN from just below the ellipse's middle (where the flow goes round the lower end) the route
  // goes round the upper end: every cell of it beside X = 3 (the columns at 2.97 and 3.02 m) is
  // above the ellipse
  std::int32_t cell = grid.entry(1.0, 1.3);
  CHECK(cell >= 0);
  bool passed_above = false;
  const std::size_t cells = grid.cells_x() * grid.cells_y();
  for (std::size_t i = 0; i < cells && cell >= 0; ++i) {
    if (std::fabs(grid.x_m(cell) - 3.0) < 0.035) {
      CHECK(grid.y_m(cell) > 2.5);
      passed_above = true;
    }
    cell = grid.next(cell);
  }
  CHECK(passed_above);
}

TEST(RouteGrid, WhereThereIsRoomTheRouteKeepsABerth) {
  // GIVEN an empty workspace, and a rover and a goal both 5 cm from its lower edge (3 cm from the
  // grid's, the workspace less the clearance)
  CHECK(grid.build(kPit, kClearanceM, map, kGrowM, 5.0, 0.05));
  // THEN the edge's cells are nearer than the berth and cost more: one cell from beyond the edge
  LONGS_EQUAL(5, grid.clearance_units(grid.cell_at(3.0, 0.02)));
  CHECK(grid.clearance_units(grid.cell_at(3.0, 1.5)) > 5U * 8U);
  // AND the route between them leaves the edge for the open (above y = 0.3 m) and comes back,
  // rather than follow it; its cost stays below the edge's 1.8 times the line (5 + 4 per move)
  std::int32_t cell = grid.entry(1.0, 0.05);
  double highest_m = 0.0;
  for (std::size_t i = 0; i < grid.cells_x() * grid.cells_y() && cell >= 0; ++i) {
    highest_m = std::fmax(highest_m, grid.y_m(cell));
    cell = grid.next(cell);
  }
  CHECK(highest_m > 0.3);
  const double cost_m = grid.distance_m(grid.entry(1.0, 0.05));
  CHECK(cost_m > 4.0);
  CHECK(cost_m < 1.8 * 4.0);
}

TEST(RouteGrid, CellsThatTouchAtACornerAreAWall) {
  // GIVEN a 1 x 1 m workspace whose diagonal is a chain of single blocked cells (tiny cylinders
  // on the cell centres, no grow, no clearance)
  const Workspace square{0.0, 0.0, 1.0, 1.0};
  for (int i = 0; i <= 20; ++i) {
    add(cylinder(0.05 * i, 0.05 * i, 0.01));
  }
  CHECK(grid.build(square, 0.0, map, 0.0, 0.8, 0.2));
  LONGS_EQUAL(21, grid.cells_x());
  CHECK(grid.blocked(grid.cell_at(0.5, 0.5)));
  CHECK_FALSE(grid.blocked(grid.cell_at(0.55, 0.5)));
  // THEN the goal's side of the diagonal is reached and the other side is not: no diagonal move
  // slips between two blocked cells
  CHECK(grid.entry(0.9, 0.4) >= 0);
  LONGS_EQUAL(-1, grid.entry(0.2, 0.8));
  LONGS_EQUAL(-1, grid.entry(0.45, 0.5));
}

TEST(RouteGrid, AWorkspaceTooBigForTheGridGetsCoarserCells) {
  // GIVEN a 20 x 20 m workspace (401 x 401 cells of 5 cm would not fit)
  const Workspace big{0.0, 0.0, 20.0, 20.0};
  CHECK(grid.build(big, 0.0, map, kGrowM, 18.0, 10.0));
  // THEN the cells grow until the grid fits, and the route along an axis is still the line
  CHECK(grid.cells_x() * grid.cells_y() <= config::kRouteMaxCells);
  CHECK(grid.cell_size_m() > 0.05);
  DOUBLES_EQUAL(16.0, grid.distance_m(grid.entry(2.0, 10.0)), grid.cell_size_m());
}

TEST(RouteGrid, AChangeToAnyObstacleFieldRebuildsTheGrid) {
  // GIVEN a long thin ellipse across the line from (1, 1.5) to the goal, and its grid
  const Obstacle across{ObstacleKind::kEllipse, 3.0, 1.5, 0.8, 0.1, 0.5 * 3.141592653589793};
  add(across);
  CHECK(grid.build(kPit, kClearanceM, map, kGrowM, 5.0, 1.5));
  CHECK(grid.blocked(grid.cell_at(3.0, 2.2)));
  const double around_m = grid.distance_m(grid.entry(1.0, 1.5));
  CHECK(around_m > 4.1);
  // WHEN only its tilt changes (along the line now), and then its kind (a cylinder of radius a)
  Obstacle along = across;
  along.tilt_rad = 0.0;
  map.clear();
  add(along);
  CHECK(grid.build(kPit, kClearanceM, map, kGrowM, 5.0, 1.5));
  // THEN the grid is rebuilt each time: the cells it blocks are the new obstacle's
  CHECK_FALSE(grid.blocked(grid.cell_at(3.0, 2.2)));
  CHECK(grid.blocked(grid.cell_at(3.7, 1.5)));
  Obstacle round = across;
  round.kind = ObstacleKind::kCylinder;
  round.b_m = round.a_m;
  map.clear();
  add(round);
  CHECK(grid.build(kPit, kClearanceM, map, kGrowM, 5.0, 1.5));
  CHECK(grid.blocked(grid.cell_at(3.6, 1.5)));
  // AND the first field built again gives its route again
  map.clear();
  add(across);
  CHECK(grid.build(kPit, kClearanceM, map, kGrowM, 5.0, 1.5));
  DOUBLES_EQUAL(around_m, grid.distance_m(grid.entry(1.0, 1.5)), 1e-12);
}

TEST(RouteGrid, NoRouteWithoutAWorkspaceOrAFreeCellNearTheGoal) {
  CHECK_FALSE(grid.build(Workspace{0.0, 0.0, -1.0, 3.0}, kClearanceM, map, kGrowM, 5.0, 1.5));
  CHECK_FALSE(grid.valid());
  LONGS_EQUAL(-1, grid.entry(1.0, 1.5));
  CHECK_FALSE(grid.build(kPit, kClearanceM, map, kGrowM, NAN, 1.5));
  CHECK_FALSE(grid.build(kPit, kClearanceM, map, kGrowM, 9.0, 1.5));  // 3 m outside
  add(cylinder(5.0, 1.5, 0.5));  // grown to 0.62 m: no free cell within 0.3 m of its centre
  CHECK_FALSE(grid.build(kPit, kClearanceM, map, kGrowM, 5.0, 1.5));
  // AND a goal just inside the grow band starts the wavefront from the free cell beside it
  CHECK(grid.build(kPit, kClearanceM, map, kGrowM, 5.0, 2.05));
  CHECK(grid.entry(1.0, 1.5) >= 0);
}

TEST(RouteGrid, EveryReachedCellCostsItsCheapestWayIn) {
  // GIVEN a pit with rocks of several sizes, some close enough to leave narrow ways and berths
  // that overlap, and a goal behind them
  add(cylinder(2.0, 1.5, 0.30));
  add(cylinder(2.7, 0.9, 0.20));
  add(cylinder(2.6, 2.2, 0.25));
  add(Obstacle{ObstacleKind::kEllipse, 3.8, 1.4, 0.6, 0.2, 0.7});
  add(cylinder(4.6, 2.5, 0.15));
  CHECK(grid.build(kPit, kClearanceM, map, kGrowM, 5.2, 1.5));
  // WHEN every reached cell's cost is set against its neighbours' (the berth's cost of moving
  // into a cell: up to 4 units within kRouteBerthM of a blocked cell or the edge, fading
  // linearly, in whole units)
  const std::int32_t nx = static_cast<std::int32_t>(grid.cells_x());
  const std::int32_t ny = static_cast<std::int32_t>(grid.cells_y());
  const std::uint32_t berth_units =
      static_cast<std::uint32_t>(std::lround(5.0 * config::kRouteBerthM / grid.cell_size_m()));
  const RouteGrid& g = grid;
  const auto units = [&g](std::int32_t cell) {
    return static_cast<std::uint32_t>(std::lround(g.distance_m(cell) * 5.0 / g.cell_size_m()));
  };
  const auto free = [&g, nx, ny](std::int32_t ix, std::int32_t iy) {
    return ix >= 0 && iy >= 0 && ix < nx && iy < ny && !g.blocked(iy * nx + ix);
  };
  const std::int32_t seed = grid.cell_at(5.2, 1.5);
  int free_cells = 0;
  int reached = 0;
  int checked_moves = 0;
  for (std::int32_t iy = 0; iy < ny; ++iy) {
    for (std::int32_t ix = 0; ix < nx; ++ix) {
      const std::int32_t cell = iy * nx + ix;
      if (grid.blocked(cell)) {
        continue;
      }
      ++free_cells;
      if (grid.entry(grid.x_m(cell), grid.y_m(cell)) != cell) {
        continue;
      }
      ++reached;
      const std::uint32_t d = grid.clearance_units(cell);
      const std::uint32_t berth = d >= berth_units ? 0U : 5U * (berth_units - d) / berth_units;
      std::uint32_t cheapest = RouteGrid::kUnreached;
      for (std::int32_t dy = -1; dy <= 1; ++dy) {
        for (std::int32_t dx = -1; dx <= 1; ++dx) {
          const bool diagonal = dx != 0 && dy != 0;
          if ((dx == 0 && dy == 0) || !free(ix + dx, iy + dy) ||
              (diagonal && !(free(ix + dx, iy) && free(ix, iy + dy)))) {
            continue;
          }
          const std::int32_t from = cell + dy * nx + dx;
          if (grid.entry(grid.x_m(from), grid.y_m(from)) != from) {
            continue;
          }
          const std::uint32_t way = units(from) + (diagonal ? 7U : 5U) + berth;
          cheapest = way < cheapest ? way : cheapest;
          ++checked_moves;
        }
      }
      // THEN none is dearer than a way in from a neighbour, and each but the first is as cheap as
      // one (Dijkstra's optimality: a queue that gave cells out of order would break it)
      CHECK(units(cell) <= cheapest);
      if (cell != seed) {
        LONGS_EQUAL(cheapest, units(cell));
      }
    }
  }
  // AND the wavefront reached every free cell (the field leaves none cut off)
  CHECK(free_cells > 5000);
  LONGS_EQUAL(free_cells, reached);
  CHECK(checked_moves > 8 * 4000);
}
