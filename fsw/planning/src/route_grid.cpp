#include "fsw/planning/route_grid.hpp"

#include <cmath>

#include "fsw/planning/potential_flow.hpp"
#include "platform/assert.hpp"

namespace rovernav::planning {

namespace {

constexpr std::uint32_t kSideCost = 5U;
constexpr std::uint32_t kDiagonalCost = 7U;
constexpr std::uint16_t kNotQueued = 0xFFFFU;
//! The dearest move: a diagonal into a cell at the berth's full cost (under a side's).
constexpr std::uint32_t kMaxMoveCost = kDiagonalCost + kSideCost;
constexpr std::uint32_t kBuckets = RouteGrid::kQueueBuckets;
static_assert(kBuckets > kMaxMoveCost, "the queue's buckets must span the dearest move");
//! The cell grows by this factor until the workspace fits the grid (bounded: 32 growths take
//! 5 cm to 63 m).
constexpr double kCellGrowth = 1.25;
constexpr int kMaxCellGrowths = 32;

constexpr std::int32_t kMoves[8][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                       {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};

}  // namespace

bool RouteGrid::build(const Workspace& w, double clearance_m, const ObstacleMap& obstacles,
                      double grow_m, double goal_x_m, double goal_y_m, bool with_uncertainty) {
  if (same_inputs(w, clearance_m, obstacles, grow_m, goal_x_m, goal_y_m, with_uncertainty)) {
    return valid_;
  }
  built_ = true;
  workspace_ = w;
  clearance_m_ = clearance_m;
  grow_m_ = grow_m;
  goal_x_m_ = goal_x_m;
  goal_y_m_ = goal_y_m;
  obstacle_count_ = obstacles.size();
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    obstacles_[k] = with_uncertainty ? obstacles.grown(k) : obstacles.at(k);
  }
  valid_ = false;
  nx_ = 0;
  ny_ = 0;
  const double width_m = (w.x_max_m - clearance_m) - (w.x_min_m + clearance_m);
  const double height_m = (w.y_max_m - clearance_m) - (w.y_min_m + clearance_m);
  if (!(width_m >= 0.0) || !(height_m >= 0.0) || !std::isfinite(goal_x_m) ||
      !std::isfinite(goal_y_m)) {
    return false;
  }
  cell_m_ = config::kRouteCellM;
  std::size_t nx = 0;
  std::size_t ny = 0;
  for (int growth = 0; growth <= kMaxCellGrowths; ++growth) {
    // Counted in doubles first: an absurd (finite) workspace must not overflow the casts.
    const double cols = std::floor(width_m / cell_m_) + 1.0;
    const double rows = std::floor(height_m / cell_m_) + 1.0;
    if (cols * rows <= static_cast<double>(config::kRouteMaxCells)) {
      nx = static_cast<std::size_t>(cols);
      ny = static_cast<std::size_t>(rows);
      break;
    }
    cell_m_ *= kCellGrowth;
  }
  if (nx == 0U || ny == 0U) {
    return false;
  }
  nx_ = nx;
  ny_ = ny;
  x0_m_ = w.x_min_m + clearance_m;
  y0_m_ = w.y_min_m + clearance_m;
  const std::size_t cells = nx_ * ny_;
  for (std::size_t i = 0; i < cells; ++i) {
    cost_[i] = kUnreached;
  }
  blocked_.fill(0U);
  bucket_head_.fill(kNotQueued);
  queued_ = 0;

  // Every obstacle blocks the cells of its bounding box whose centres it contains. The box's
  // first and last cells are clamped to [-1, n] while still doubles: an obstacle far off the grid
  // must not overflow the casts.
  const auto first = [this](double v_m, double v0_m, std::size_t n) {
    return static_cast<std::int32_t>(
        std::fmin(static_cast<double>(n), std::fmax(0.0, std::ceil((v_m - v0_m) / cell_m_))));
  };
  const auto last = [this](double v_m, double v0_m, std::size_t n) {
    return static_cast<std::int32_t>(std::fmax(
        -1.0, std::fmin(static_cast<double>(n) - 1.0, std::floor((v_m - v0_m) / cell_m_))));
  };
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const Obstacle o = inflated(obstacles_[k], grow_m);
    const double half_x_m = half_extent_along(o, 1.0, 0.0);
    const double half_y_m = half_extent_along(o, 0.0, 1.0);
    const std::int32_t ix0 = first(o.x_m - half_x_m, x0_m_, nx_);
    const std::int32_t ix1 = last(o.x_m + half_x_m, x0_m_, nx_);
    const std::int32_t iy0 = first(o.y_m - half_y_m, y0_m_, ny_);
    const std::int32_t iy1 = last(o.y_m + half_y_m, y0_m_, ny_);
    for (std::int32_t iy = iy0; iy <= iy1; ++iy) {
      for (std::int32_t ix = ix0; ix <= ix1; ++ix) {
        const std::size_t i = static_cast<std::size_t>(iy) * nx_ + static_cast<std::size_t>(ix);
        if (!blocked_at(i) && contains(o, x0_m_ + ix * cell_m_, y0_m_ + iy * cell_m_)) {
          blocked_[i >> 5U] |= 1U << (i & 31U);
        }
      }
    }
  }

  measure_berth();

  // The wavefront starts from the free cell nearest the goal, at the cost of the way to it.
  const std::int32_t seed = nearest_free(goal_x_m, goal_y_m);
  if (seed < 0) {
    return false;
  }
  const double seed_cells = std::hypot(goal_x_m - x_m(seed), goal_y_m - y_m(seed)) / cell_m_;
  bucket_cost_ = static_cast<std::uint32_t>(std::lround(kSideCost * seed_cells));
  relax(seed, bucket_cost_);
  // Dijkstra: every cell leaves the queue once, at its final cost (costs are positive).
  for (std::size_t popped = 0; popped < cells && queued_ > 0U; ++popped) {
    const std::int32_t cell = pop();
    const std::uint32_t moves = allowed_moves(cell);
    for (std::size_t k = 0; k < 8U; ++k) {
      if ((moves >> k) & 1U) {
        const bool diagonal = kMoves[k][0] != 0 && kMoves[k][1] != 0;
        const std::int32_t n = cell + kMoves[k][1] * static_cast<std::int32_t>(nx_) + kMoves[k][0];
        relax(n, cost_[cell] + (diagonal ? kDiagonalCost : kSideCost) + berth_cost(n));
      }
    }
  }
  valid_ = true;
  return true;
}

void RouteGrid::measure_berth() {
  // Chamfer distance (5 per side, 7 per diagonal) from every cell to the nearest blocked cell or
  // the grid's edge (the cells beyond it count as blocked): a forward and a backward raster pass.
  const std::int32_t nx = static_cast<std::int32_t>(nx_);
  const std::int32_t ny = static_cast<std::int32_t>(ny_);
  const auto at = [this, nx, ny](std::int32_t ix, std::int32_t iy) -> std::uint32_t {
    if (ix < 0 || iy < 0 || ix >= nx || iy >= ny) {
      return 0U;
    }
    return berth_[static_cast<std::size_t>(iy * nx + ix)];
  };
  for (std::size_t i = 0; i < nx_ * ny_; ++i) {
    berth_[i] = blocked_at(i) ? 0U : kBerthCap;
  }
  const auto update = [this, nx](std::int32_t ix, std::int32_t iy, std::uint32_t d) {
    std::uint8_t& cell = berth_[static_cast<std::size_t>(iy * nx + ix)];
    if (d < cell) {
      cell = static_cast<std::uint8_t>(d);
    }
  };
  for (std::int32_t iy = 0; iy < ny; ++iy) {
    for (std::int32_t ix = 0; ix < nx; ++ix) {
      update(ix, iy, at(ix - 1, iy) + kSideCost);
      update(ix, iy, at(ix, iy - 1) + kSideCost);
      update(ix, iy, at(ix - 1, iy - 1) + kDiagonalCost);
      update(ix, iy, at(ix + 1, iy - 1) + kDiagonalCost);
    }
  }
  for (std::int32_t iy = ny - 1; iy >= 0; --iy) {
    for (std::int32_t ix = nx - 1; ix >= 0; --ix) {
      update(ix, iy, at(ix + 1, iy) + kSideCost);
      update(ix, iy, at(ix, iy + 1) + kSideCost);
      update(ix, iy, at(ix + 1, iy + 1) + kDiagonalCost);
      update(ix, iy, at(ix - 1, iy + 1) + kDiagonalCost);
    }
  }
  berth_units_ = static_cast<std::uint32_t>(
      std::lround(static_cast<double>(kSideCost) * config::kRouteBerthM / cell_m_));
}

std::uint32_t RouteGrid::berth_cost(std::int32_t cell) const {
  // Up to 4 (of a side's 5) more per move into a cell nearer than the berth: at most 1.8 times
  // the length along a wall (an edge cell is 5 units from beyond it), nothing in the open.
  const std::uint32_t d = berth_[static_cast<std::size_t>(cell)];
  return d >= berth_units_ ? 0U : (kSideCost * (berth_units_ - d)) / berth_units_;
}

std::uint32_t RouteGrid::clearance_units(std::int32_t cell) const {
  return berth_[static_cast<std::size_t>(cell)];
}

bool RouteGrid::same_inputs(const Workspace& w, double clearance_m, const ObstacleMap& obstacles,
                            double grow_m, double goal_x_m, double goal_y_m,
                            bool with_uncertainty) const {
  if (!built_ || w.x_min_m != workspace_.x_min_m || w.y_min_m != workspace_.y_min_m ||
      w.x_max_m != workspace_.x_max_m || w.y_max_m != workspace_.y_max_m ||
      clearance_m != clearance_m_ || grow_m != grow_m_ || goal_x_m != goal_x_m_ ||
      goal_y_m != goal_y_m_ || obstacles.size() != obstacle_count_) {
    return false;
  }
  for (std::size_t k = 0; k < obstacle_count_; ++k) {
    const Obstacle a = with_uncertainty ? obstacles.grown(k) : obstacles.at(k);
    const Obstacle& b = obstacles_[k];
    if (a.kind != b.kind || a.x_m != b.x_m || a.y_m != b.y_m || a.a_m != b.a_m || a.b_m != b.b_m ||
        a.tilt_rad != b.tilt_rad) {
      return false;
    }
  }
  return true;
}

bool RouteGrid::free_cell(std::int32_t ix, std::int32_t iy) const {
  return ix >= 0 && iy >= 0 && ix < static_cast<std::int32_t>(nx_) &&
         iy < static_cast<std::int32_t>(ny_) &&
         !blocked_at(static_cast<std::size_t>(iy) * nx_ + static_cast<std::size_t>(ix));
}

std::uint32_t RouteGrid::allowed_moves(std::int32_t cell) const {
  const std::int32_t ix = cell % static_cast<std::int32_t>(nx_);
  const std::int32_t iy = cell / static_cast<std::int32_t>(nx_);
  // The 3 x 3 neighbourhood's free cells, read once for the eight moves.
  bool free[3][3];
  for (std::int32_t dy = -1; dy <= 1; ++dy) {
    for (std::int32_t dx = -1; dx <= 1; ++dx) {
      free[dy + 1][dx + 1] = free_cell(ix + dx, iy + dy);
    }
  }
  std::uint32_t moves = 0U;
  for (std::size_t k = 0; k < 8U; ++k) {
    const std::int32_t dx = kMoves[k][0];
    const std::int32_t dy = kMoves[k][1];
    if (free[dy + 1][dx + 1] && (dx == 0 || dy == 0 || (free[1][dx + 1] && free[dy + 1][1]))) {
      moves |= 1U << k;
    }
  }
  return moves;
}

std::int32_t RouteGrid::cell_at(double x_m, double y_m) const {
  if (nx_ == 0U || !std::isfinite(x_m) || !std::isfinite(y_m)) {
    return -1;
  }
  const double fx = std::round((x_m - x0_m_) / cell_m_);
  const double fy = std::round((y_m - y0_m_) / cell_m_);
  if (fx < 0.0 || fy < 0.0 || fx >= static_cast<double>(nx_) || fy >= static_cast<double>(ny_)) {
    return -1;
  }
  return static_cast<std::int32_t>(fy) * static_cast<std::int32_t>(nx_) +
         static_cast<std::int32_t>(fx);
}

std::int32_t RouteGrid::nearest_free(double x_m, double y_m) const {
  if (nx_ == 0U || !std::isfinite(x_m) || !std::isfinite(y_m)) {
    return -1;
  }
  const std::int32_t reach =
      static_cast<std::int32_t>(std::ceil(config::kRouteEntryRadiusM / cell_m_));
  const double px = (x_m - x0_m_) / cell_m_;
  const double py = (y_m - y0_m_) / cell_m_;
  if (px < -reach || py < -reach || px > static_cast<double>(nx_) + reach ||
      py > static_cast<double>(ny_) + reach) {
    return -1;
  }
  const std::int32_t pix = static_cast<std::int32_t>(std::lround(px));
  const std::int32_t piy = static_cast<std::int32_t>(std::lround(py));
  std::int32_t best = -1;
  double best_cells = 0.0;
  for (std::int32_t iy = piy - reach; iy <= piy + reach; ++iy) {
    for (std::int32_t ix = pix - reach; ix <= pix + reach; ++ix) {
      const double d_cells = std::hypot(ix - px, iy - py);
      if (free_cell(ix, iy) && d_cells * cell_m_ <= config::kRouteEntryRadiusM &&
          (best < 0 || d_cells < best_cells)) {
        best = iy * static_cast<std::int32_t>(nx_) + ix;
        best_cells = d_cells;
      }
    }
  }
  return best;
}

std::int32_t RouteGrid::entry(double x_m, double y_m) const {
  if (!valid_) {
    return -1;
  }
  const std::int32_t cell = nearest_free(x_m, y_m);
  return (cell >= 0 && cost_[static_cast<std::size_t>(cell)] != kUnreached) ? cell : -1;
}

std::int32_t RouteGrid::next(std::int32_t cell) const {
  RN_ASSERT(valid_ && cell >= 0 && static_cast<std::size_t>(cell) < nx_ * ny_);
  std::int32_t best = -1;
  std::uint32_t best_cost = cost_[static_cast<std::size_t>(cell)];
  const std::uint32_t moves = allowed_moves(cell);
  for (std::size_t k = 0; k < 8U; ++k) {
    if ((moves >> k) & 1U) {
      const std::int32_t n = cell + kMoves[k][1] * static_cast<std::int32_t>(nx_) + kMoves[k][0];
      if (cost_[static_cast<std::size_t>(n)] < best_cost) {
        best = n;
        best_cost = cost_[static_cast<std::size_t>(n)];
      }
    }
  }
  return best;
}

double RouteGrid::distance_m(std::int32_t cell) const {
  RN_ASSERT(valid_ && cell >= 0 && static_cast<std::size_t>(cell) < nx_ * ny_);
  return static_cast<double>(cost_[static_cast<std::size_t>(cell)]) * cell_m_ /
         static_cast<double>(kSideCost);
}

double RouteGrid::x_m(std::int32_t cell) const {
  return x0_m_ + static_cast<double>(cell % static_cast<std::int32_t>(nx_)) * cell_m_;
}

double RouteGrid::y_m(std::int32_t cell) const {
  return y0_m_ + static_cast<double>(cell / static_cast<std::int32_t>(nx_)) * cell_m_;
}

bool RouteGrid::blocked(std::int32_t cell) const {
  RN_ASSERT(cell >= 0 && static_cast<std::size_t>(cell) < nx_ * ny_);
  return blocked_at(static_cast<std::size_t>(cell));
}

// --- The queue (Dial's buckets): a move costs at most kMaxMoveCost, so every queued cell costs
// between the cheapest queued cost and that plus kMaxMoveCost, and kBuckets circular buckets of
// doubly linked cells, indexed by cost, order them exactly; a cheaper cost moves a cell between
// buckets in constant time.

void RouteGrid::relax(std::int32_t cell, std::uint32_t cost) {
  const std::size_t i = static_cast<std::size_t>(cell);
  if (cost >= cost_[i]) {
    return;
  }
  // A cell with a cost is still queued: the cell being settled is the cheapest queued, and a
  // settled cell's cost is never beaten.
  if (cost_[i] != kUnreached) {
    unlink(cell);
  }
  RN_ASSERT(cost >= bucket_cost_ && cost - bucket_cost_ <= kMaxMoveCost);
  cost_[i] = cost;
  std::uint16_t& head = bucket_head_[cost % kBuckets];
  queue_prev_[i] = kNotQueued;
  queue_next_[i] = head;
  if (head != kNotQueued) {
    queue_prev_[head] = static_cast<std::uint16_t>(cell);
  }
  head = static_cast<std::uint16_t>(cell);
  ++queued_;
}

void RouteGrid::unlink(std::int32_t cell) {
  const std::size_t i = static_cast<std::size_t>(cell);
  const std::uint16_t before = queue_prev_[i];
  const std::uint16_t after = queue_next_[i];
  if (before == kNotQueued) {
    bucket_head_[cost_[i] % kBuckets] = after;
  } else {
    queue_next_[before] = after;
  }
  if (after != kNotQueued) {
    queue_prev_[after] = before;
  }
  --queued_;
}

std::int32_t RouteGrid::pop() {
  // Bounded: a queued cell lies within kMaxMoveCost of bucket_cost_.
  for (std::uint32_t k = 0; k < kBuckets && bucket_head_[bucket_cost_ % kBuckets] == kNotQueued;
       ++k) {
    ++bucket_cost_;
  }
  const std::int32_t cell = bucket_head_[bucket_cost_ % kBuckets];
  RN_ASSERT(cell != kNotQueued && cost_[static_cast<std::size_t>(cell)] == bucket_cost_);
  unlink(cell);
  return cell;
}

}  // namespace rovernav::planning
