#include "fsw/planning/obstacle_extractor.hpp"

namespace rovernav::planning {

namespace {

constexpr std::int16_t kUnlabelled = -1;
constexpr std::int16_t kOverflow = INT16_MAX;
constexpr std::size_t kNx = config::kObstacleGridCellsX;
constexpr std::size_t kNy = config::kObstacleGridCellsY;
static_assert(config::kMaxClustersPerMap < static_cast<std::size_t>(kOverflow),
              "cluster labels must stay below the overflow mark");
static_assert(config::kObstacleGridCells <= UINT16_MAX + 1U, "the queue holds uint16 cells");

// Points spread uniformly over one cell have this standard deviation: the smallest spread a
// cluster is given, so that one-cell clusters still have a shape.
const double kMinSigmaM = config::kObstacleGridCellM / std::sqrt(12.0);

}  // namespace

ExtractorConfig default_extractor_config() {
  return ExtractorConfig{
      GroundFitConfig{config::kGroundFitRangeM, config::kGroundInlierBandM,
                      config::kGroundFitIterations, config::kRangeMapCapacityPoints},
      config::kObstacleHeightM, config::kRoverHalfWidthM, config::kMinClusterPoints,
      config::kMinObstacleSemiAxisM};
}

bool ObstacleExtractor::configure(const ExtractorConfig& config) {
  configured_ = ground_fit_config_valid(config.ground) && std::isfinite(config.obstacle_height_m) &&
                config.obstacle_height_m > 0.0 && std::isfinite(config.inflate_m) &&
                config.inflate_m >= 0.0 && config.min_cluster_points >= 1U &&
                std::isfinite(config.min_semi_axis_m) && config.min_semi_axis_m > 0.0;
  if (configured_) {
    config_ = config;
  }
  return configured_;
}

const Obstacle& ObstacleExtractor::found_at(std::size_t i) const {
  RN_ASSERT(i < found_count_);
  return found_[i];
}

bool ObstacleExtractor::cell_of(const Eigen::Vector3f& p, std::size_t* cell) const {
  const double fx =
      (static_cast<double>(p.x()) - config::kObstacleGridMinXM) / config::kObstacleGridCellM;
  const double fy =
      static_cast<double>(p.y()) / config::kObstacleGridCellM + 0.5 * static_cast<double>(kNy);
  if (!(fx >= 0.0) || !(fy >= 0.0) || !(fx < static_cast<double>(kNx)) ||
      !(fy < static_cast<double>(kNy))) {
    return false;
  }
  *cell = static_cast<std::size_t>(fx) * kNy + static_cast<std::size_t>(fy);
  return true;
}

std::size_t ObstacleExtractor::label_clusters(std::uint32_t* dropped) {
  // Breadth-first flood fill with an explicit queue: every cell enters the queue at most once,
  // so the work is bounded by the grid size.
  std::size_t count = 0;
  for (std::size_t seed = 0; seed < config::kObstacleGridCells; ++seed) {
    if (grid_[seed] != kUnlabelled) {
      continue;
    }
    const bool room = count < config::kMaxClustersPerMap;
    const std::int16_t label = room ? static_cast<std::int16_t>(count + 1U) : kOverflow;
    if (room) {
      ++count;
    } else {
      ++*dropped;
    }
    std::size_t head = 0;
    std::size_t tail = 0;
    grid_[seed] = label;
    queue_[tail++] = static_cast<std::uint16_t>(seed);
    while (head < tail) {
      const std::size_t cell = queue_[head++];
      const std::size_t cx = cell / kNy;
      const std::size_t cy = cell % kNy;
      for (std::size_t nx = (cx > 0U ? cx - 1U : 0U); nx <= cx + 1U && nx < kNx; ++nx) {
        for (std::size_t ny = (cy > 0U ? cy - 1U : 0U); ny <= cy + 1U && ny < kNy; ++ny) {
          const std::size_t next = nx * kNy + ny;
          if (grid_[next] == kUnlabelled) {
            grid_[next] = label;
            RN_ASSERT(tail < queue_.size());
            queue_[tail++] = static_cast<std::uint16_t>(next);
          }
        }
      }
    }
  }
  return count;
}

void ObstacleExtractor::shape_clusters(std::size_t count) {
  for (std::size_t c = 0; c < count; ++c) {
    Cluster& k = clusters_[c];
    if (k.points == 0U) {
      continue;
    }
    const double w = static_cast<double>(k.points);
    k.mx = k.sx / w;
    k.my = k.sy / w;
    const double cxx = k.sxx / w - k.mx * k.mx;
    const double cxy = k.sxy / w - k.mx * k.my;
    const double cyy = k.syy / w - k.my * k.my;
    // Principal axes of the 2x2 covariance, in closed form.
    k.tilt_rad = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);
    const double half_trace = 0.5 * (cxx + cyy);
    const double spread = std::hypot(0.5 * (cxx - cyy), cxy);
    k.s1 = std::sqrt(std::fmax(half_trace + spread, kMinSigmaM * kMinSigmaM));
    k.s2 = std::sqrt(std::fmax(half_trace - spread, kMinSigmaM * kMinSigmaM));
    k.scale_sq = 0.0;
  }
}

void ObstacleExtractor::emit(std::size_t count, const geometry::Pose2& rover,
                             ObstacleMap* obstacles, const PoseUncertainty& seen,
                             ExtractResult* result) {
  for (std::size_t c = 0; c < count; ++c) {
    const Cluster& k = clusters_[c];
    if (k.points < config_.min_cluster_points) {
      ++result->clusters_dropped;
      continue;
    }
    ++result->clusters;
    const double scale = std::sqrt(k.scale_sq);
    double a_m = std::fmax(scale * k.s1, config_.min_semi_axis_m);
    double b_m = std::fmax(scale * k.s2, config_.min_semi_axis_m);
    if (b_m > a_m) {
      b_m = a_m;  // s1 >= s2, so only the clamp can swap them
    }
    const geometry::Pose2 centre =
        geometry::compose_pose(rover, geometry::Pose2{k.mx, k.my, k.tilt_rad});
    const Obstacle ellipse = make_ellipse(centre.x_m, centre.y_m, a_m + config_.inflate_m,
                                          b_m + config_.inflate_m, centre.theta_rad);
    shapes_[found_count_] = ClusterShape{k.mx, k.my, a_m, b_m, k.points, k.tilt_rad};
    found_[found_count_++] = ellipse;
    if (obstacles == nullptr) {
      continue;
    }
    switch (obstacles->add_mapped(ellipse, k.points, rover, seen)) {
      case MapStatus::kAdded:
        ++result->added;
        break;
      case MapStatus::kMerged:
        ++result->merged;
        break;
      case MapStatus::kInvalid:
      case MapStatus::kFull:
        ++result->rejected;
        break;
    }
  }
}

}  // namespace rovernav::planning
