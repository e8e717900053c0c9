#pragma once
// Obstacles from a range map (beyond the paper, which had them designated by the user): points
// higher than the local ground fit by more than a threshold are binned on a grid in the rover
// frame, 8-connected cells form clusters, and each cluster is bounded by an ellipse (principal
// axes of its points, scaled until every point is inside), put in the world frame with the
// rover's pose, grown by the rover half width and merged into the planner's obstacle list.
//
// The range map is read through an adaptor (see ground_fit.hpp): points in the ROVER frame.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fsw/config/config.hpp"
#include "fsw/config/planning_config.hpp"
#include "fsw/geometry/pose2.hpp"
#include "fsw/planning/ground_fit.hpp"
#include "fsw/planning/obstacle_map.hpp"
#include "platform/assert.hpp"

namespace rovernav::planning {

struct ExtractorConfig {
  GroundFitConfig ground;
  double obstacle_height_m;          //!< above the ground fit by more than this: obstacle point
  double inflate_m;                  //!< ellipses grow by this (the rover half width)
  std::uint32_t min_cluster_points;  //!< smaller clusters are dropped as noise
  double min_semi_axis_m;            //!< semi-axes before inflation are at least this
};

//! The defaults from fsw/config.
ExtractorConfig default_extractor_config();

//! One kept cluster as the range map showed it, before inflation: rover frame.
struct ClusterShape {
  double x_m;  //!< centroid of its points
  double y_m;
  double a_m;  //!< semi-axes of the bounding ellipse, a_m >= b_m
  double b_m;
  std::uint32_t points;
  double tilt_rad;  //!< direction of the a_m axis off the rover's heading, (-pi/2, pi/2]
};

//! What one extraction did.
struct ExtractResult {
  std::uint32_t points_read;       //!< range-map points looked at
  std::uint32_t obstacle_points;   //!< of those, above the height threshold and on the grid
  std::uint32_t off_grid_points;   //!< above the threshold but outside the clustering grid
  std::uint32_t clusters;          //!< connected clusters found (kept ones)
  std::uint32_t clusters_dropped;  //!< too small, or beyond config::kMaxClustersPerMap
  std::uint32_t added;             //!< ellipses stored as new obstacles
  std::uint32_t merged;            //!< ellipses merged into earlier mapped obstacles
  std::uint32_t rejected;          //!< ellipses the obstacle list could not take
  GroundPlane ground;
};

class ObstacleExtractor {
 public:
  ObstacleExtractor() = default;

  //! Validates and stores; false (and unconfigured) on a bad value.
  bool configure(const ExtractorConfig& config);

  //! Finds the obstacles of one range map seen from `rover` (world pose, with the pose's
  //! uncertainty `seen`) and merges them into `obstacles` (nullptr: only finds them, for
  //! found_at() and found_shapes()). Reads at most config::kRangeMapCapacityPoints points (event
  //! when truncated).
  template <class RangeMap>
  ExtractResult extract(const RangeMap& map, const geometry::Pose2& rover, ObstacleMap* obstacles,
                        const PoseUncertainty& seen = {});

  //! Ellipses (world frame, inflated) found by the last extract().
  std::size_t found() const { return found_count_; }
  //! Ellipse i of the last extract() (i < found()).
  const Obstacle& found_at(std::size_t i) const;
  //! The clusters of the last extract() in the rover frame, before inflation (found() of them).
  const ClusterShape* found_shapes() const { return shapes_.data(); }

 private:
  struct Cluster {
    std::uint32_t points;
    double sx, sy, sxx, sxy, syy;  // rover frame
    double mx, my, tilt_rad, s1, s2, scale_sq;
  };

  bool cell_of(const Eigen::Vector3f& p, std::size_t* cell) const;
  std::size_t label_clusters(std::uint32_t* dropped);
  void shape_clusters(std::size_t count);
  void emit(std::size_t count, const geometry::Pose2& rover, ObstacleMap* obstacles,
            const PoseUncertainty& seen, ExtractResult* result);

  ExtractorConfig config_{};
  bool configured_ = false;
  // Cell states: 0 empty, -1 obstacle cell not yet labelled, k > 0 cluster k, kOverflow: a
  // cluster beyond the per-map capacity.
  std::array<std::int16_t, config::kObstacleGridCells> grid_{};
  std::array<std::uint16_t, config::kObstacleGridCells> queue_{};
  std::array<Cluster, config::kMaxClustersPerMap> clusters_{};
  std::array<Obstacle, config::kMaxClustersPerMap> found_{};
  std::array<ClusterShape, config::kMaxClustersPerMap> shapes_{};
  std::size_t found_count_ = 0;
};

template <class RangeMap>
ExtractResult ObstacleExtractor::extract(const RangeMap& map, const geometry::Pose2& rover,
                                         ObstacleMap* obstacles, const PoseUncertainty& seen) {
  RN_ASSERT(configured_);
  ExtractResult result{};
  found_count_ = 0;
  const std::size_t offered = map.size();
  const std::size_t n =
      (offered < config::kRangeMapCapacityPoints) ? offered : config::kRangeMapCapacityPoints;
  if (offered > n) {
    events::raise(kEventRangeMapTruncated, platform::Severity::kWarning,
                  static_cast<std::int32_t>(n), static_cast<std::int32_t>(offered));
  }
  result.points_read = static_cast<std::uint32_t>(n);
  GroundFitConfig ground = config_.ground;
  ground.max_points = n;
  result.ground = fit_ground_plane(map, ground);

  grid_.fill(0);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f p = map.point(i);
    if (!(height_above_m(result.ground, p) > config_.obstacle_height_m)) {
      continue;  // also drops non-finite points
    }
    std::size_t cell = 0;
    if (cell_of(p, &cell)) {
      grid_[cell] = -1;
      ++result.obstacle_points;
    } else {
      ++result.off_grid_points;
    }
  }
  const std::size_t count = label_clusters(&result.clusters_dropped);

  // Two passes over the obstacle points: moments, then the scale that puts every point inside.
  for (std::size_t c = 0; c < count; ++c) {
    clusters_[c] = Cluster{0U, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  }
  for (std::size_t pass = 0; pass < 2U; ++pass) {
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3f p = map.point(i);
      std::size_t cell = 0;
      if (!(height_above_m(result.ground, p) > config_.obstacle_height_m) || !cell_of(p, &cell)) {
        continue;
      }
      const std::int16_t label = grid_[cell];
      if (label <= 0 || static_cast<std::size_t>(label) > count) {
        continue;
      }
      Cluster& k = clusters_[static_cast<std::size_t>(label) - 1U];
      const double x = static_cast<double>(p.x());
      const double y = static_cast<double>(p.y());
      if (pass == 0U) {
        ++k.points;
        k.sx += x;
        k.sy += y;
        k.sxx += x * x;
        k.sxy += x * y;
        k.syy += y * y;
      } else {
        const Complex local = Complex(x - k.mx, y - k.my) * std::polar(1.0, -k.tilt_rad);
        const double q = (local.real() / k.s1) * (local.real() / k.s1) +
                         (local.imag() / k.s2) * (local.imag() / k.s2);
        k.scale_sq = (q > k.scale_sq) ? q : k.scale_sq;
      }
    }
    if (pass == 0U) {
      shape_clusters(count);
    }
  }
  emit(count, rover, obstacles, seen, &result);
  return result;
}

}  // namespace rovernav::planning
