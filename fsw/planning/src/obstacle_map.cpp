#include "fsw/planning/obstacle_map.hpp"

#include <cmath>

#include "platform/assert.hpp"

namespace rovernav::planning {

namespace {

constexpr std::size_t kSamples = config::kEllipseMergeSamples;
static_assert(kSamples >= 8, "merging needs at least 8 boundary samples per ellipse");

// Boundary sample k of o, pushed out by 1/cos(pi/N) so that the sample polygon contains o.
Complex outer_sample(const Obstacle& o, std::size_t k) {
  const double t = 2.0 * geometry::kPi * static_cast<double>(k) / static_cast<double>(kSamples);
  const double grow = 1.0 / std::cos(geometry::kPi / static_cast<double>(kSamples));
  const Complex local(grow * o.a_m * std::cos(t), grow * o.b_m * std::sin(t));
  return Complex(o.x_m, o.y_m) + local * std::polar(1.0, o.tilt_rad);
}

struct Moments {
  double xx;
  double xy;
  double yy;
};

// Second moments of a filled ellipse about its centre: R diag(a^2/4, b^2/4) R^T.
Moments filled_moments(const Obstacle& o) {
  const double c = std::cos(o.tilt_rad);
  const double s = std::sin(o.tilt_rad);
  const double l1 = 0.25 * o.a_m * o.a_m;
  const double l2 = 0.25 * o.b_m * o.b_m;
  return Moments{l1 * c * c + l2 * s * s, (l1 - l2) * c * s, l1 * s * s + l2 * c * c};
}

double distance_m(const Obstacle& o, const geometry::Pose2& rover) {
  return std::hypot(o.x_m - rover.x_m, o.y_m - rover.y_m);
}

}  // namespace

bool obstacles_overlap(const Obstacle& a, const Obstacle& b) {
  if (normalized_radius_sq(b, a.x_m, a.y_m) <= 1.0 ||
      normalized_radius_sq(a, b.x_m, b.y_m) <= 1.0) {
    return true;
  }
  for (std::size_t k = 0; k < kSamples; ++k) {
    const double t = 2.0 * geometry::kPi * static_cast<double>(k) / static_cast<double>(kSamples);
    const Complex ua(a.a_m * std::cos(t), a.b_m * std::sin(t));
    const Complex pa = Complex(a.x_m, a.y_m) + ua * std::polar(1.0, a.tilt_rad);
    const Complex ub(b.a_m * std::cos(t), b.b_m * std::sin(t));
    const Complex pb = Complex(b.x_m, b.y_m) + ub * std::polar(1.0, b.tilt_rad);
    if (normalized_radius_sq(b, pa.real(), pa.imag()) <= 1.0 ||
        normalized_radius_sq(a, pb.real(), pb.imag()) <= 1.0) {
      return true;
    }
  }
  return false;
}

Obstacle merge_obstacles(const Obstacle& a, std::uint32_t weight_a, const Obstacle& b,
                         std::uint32_t weight_b) {
  const double wa = (weight_a > 0U) ? static_cast<double>(weight_a) : 1.0;
  const double wb = (weight_b > 0U) ? static_cast<double>(weight_b) : 1.0;
  const double w = wa + wb;
  const double mx = (wa * a.x_m + wb * b.x_m) / w;
  const double my = (wa * a.y_m + wb * b.y_m) / w;
  const Moments ma = filled_moments(a);
  const Moments mb = filled_moments(b);
  const double dax = a.x_m - mx;
  const double day = a.y_m - my;
  const double dbx = b.x_m - mx;
  const double dby = b.y_m - my;
  const double sxx = (wa * (ma.xx + dax * dax) + wb * (mb.xx + dbx * dbx)) / w;
  const double sxy = (wa * (ma.xy + dax * day) + wb * (mb.xy + dbx * dby)) / w;
  const double syy = (wa * (ma.yy + day * day) + wb * (mb.yy + dby * dby)) / w;
  // Principal axes of the combined moments give the merged shape; its size is then scaled until
  // both ellipses (through their outer sample polygons) are inside.
  const double tilt_rad = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  const double half_trace = 0.5 * (sxx + syy);
  const double spread = std::hypot(0.5 * (sxx - syy), sxy);
  const double floor = 1e-12 + 1e-9 * half_trace;
  const double s1 = std::sqrt(std::fmax(half_trace + spread, floor));
  const double s2 = std::sqrt(std::fmax(half_trace - spread, floor));
  const Obstacle shape = make_ellipse(mx, my, s1, s2, tilt_rad);
  double scale_sq = 0.0;
  for (std::size_t k = 0; k < kSamples; ++k) {
    const Complex pa = outer_sample(a, k);
    const Complex pb = outer_sample(b, k);
    scale_sq = std::fmax(scale_sq, normalized_radius_sq(shape, pa.real(), pa.imag()));
    scale_sq = std::fmax(scale_sq, normalized_radius_sq(shape, pb.real(), pb.imag()));
  }
  const double scale = std::sqrt(scale_sq);
  return make_ellipse(mx, my, scale * s1, scale * s2, geometry::wrap_angle_rad(tilt_rad));
}

MapStatus ObstacleMap::add_commanded(const Obstacle& obstacle, const geometry::Pose2& rover) {
  if (!obstacle_valid(obstacle)) {
    events::raise(kEventObstacleRejected, platform::Severity::kWarning,
                  static_cast<std::int32_t>(obstacle.kind),
                  static_cast<std::int32_t>(ObstacleSource::kCommanded));
    return MapStatus::kInvalid;
  }
  if (size_ == capacity() && !evict_farthest_mapped(rover, -1.0)) {
    events::raise(kEventObstacleListFull, platform::Severity::kWarning,
                  static_cast<std::int32_t>(ObstacleSource::kCommanded),
                  static_cast<std::int32_t>(size_));
    return MapStatus::kFull;
  }
  append(obstacle, ObstacleSource::kCommanded, 0U, PoseUncertainty{});
  return MapStatus::kAdded;
}

MapStatus ObstacleMap::add_mapped(const Obstacle& obstacle, std::uint32_t weight,
                                  const geometry::Pose2& rover, const PoseUncertainty& seen) {
  if (!obstacle_valid(obstacle)) {
    events::raise(kEventObstacleRejected, platform::Severity::kWarning,
                  static_cast<std::int32_t>(obstacle.kind),
                  static_cast<std::int32_t>(ObstacleSource::kMapped));
    return MapStatus::kInvalid;
  }
  Obstacle merged = obstacle;
  std::uint32_t merged_weight = weight;
  bool any_merge = false;
  // Each pass removes one entry, so at most capacity() passes find an overlap.
  for (std::size_t pass = 0; pass < capacity(); ++pass) {
    bool found = false;
    for (std::size_t i = 0; i < size_; ++i) {
      if (sources_[i] == ObstacleSource::kMapped && obstacles_overlap(merged, obstacles_[i])) {
        merged = merge_obstacles(merged, merged_weight, obstacles_[i], weights_[i]);
        const std::uint32_t sum = merged_weight + weights_[i];
        merged_weight = (sum < merged_weight) ? UINT32_MAX : sum;
        remove(i);
        found = true;
        any_merge = true;
        ++merges_;
        break;
      }
    }
    if (!found) {
      break;
    }
  }
  if (size_ == capacity() && !evict_farthest_mapped(rover, distance_m(merged, rover))) {
    events::raise(kEventObstacleListFull, platform::Severity::kWarning,
                  static_cast<std::int32_t>(ObstacleSource::kMapped),
                  static_cast<std::int32_t>(size_));
    return MapStatus::kFull;
  }
  append(merged, ObstacleSource::kMapped, merged_weight, seen);
  return any_merge ? MapStatus::kMerged : MapStatus::kAdded;
}

const Obstacle& ObstacleMap::at(std::size_t i) const {
  RN_ASSERT(i < size_);
  return obstacles_[i];
}

void ObstacleMap::grow_for_uncertainty(const PoseUncertainty& now, const geometry::Pose2& rover,
                                       double sigmas) {
  for (std::size_t i = 0; i < size_; ++i) {
    growth_m_[i] =
        uncertainty_growth_m(relative_sd_m(now, seen_[i], sources_[i] == ObstacleSource::kMapped,
                                           distance_m(obstacles_[i], rover)),
                             sigmas);
  }
}

Obstacle ObstacleMap::grown(std::size_t i) const {
  RN_ASSERT(i < size_);
  return inflated(obstacles_[i], growth_m_[i]);
}

double ObstacleMap::growth_m(std::size_t i) const {
  RN_ASSERT(i < size_);
  return growth_m_[i];
}

double ObstacleMap::max_growth_m() const {
  double most_m = 0.0;
  for (std::size_t i = 0; i < size_; ++i) {
    most_m = growth_m_[i] > most_m ? growth_m_[i] : most_m;
  }
  return most_m;
}

const Tilt& ObstacleMap::tilt(std::size_t i) const {
  RN_ASSERT(i < size_);
  return tilts_[i];
}

ObstacleSource ObstacleMap::source(std::size_t i) const {
  RN_ASSERT(i < size_);
  return sources_[i];
}

std::size_t ObstacleMap::count(ObstacleSource source) const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < size_; ++i) {
    n += (sources_[i] == source) ? 1U : 0U;
  }
  return n;
}

void ObstacleMap::remove(std::size_t i) {
  RN_ASSERT(i < size_);
  for (std::size_t j = i + 1; j < size_; ++j) {
    obstacles_[j - 1] = obstacles_[j];
    tilts_[j - 1] = tilts_[j];
    sources_[j - 1] = sources_[j];
    weights_[j - 1] = weights_[j];
    seen_[j - 1] = seen_[j];
    growth_m_[j - 1] = growth_m_[j];
  }
  --size_;
}

void ObstacleMap::remove_source(ObstacleSource source) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < size_; ++i) {
    if (sources_[i] != source) {
      obstacles_[kept] = obstacles_[i];
      tilts_[kept] = tilts_[i];
      sources_[kept] = sources_[i];
      weights_[kept] = weights_[i];
      seen_[kept] = seen_[i];
      growth_m_[kept] = growth_m_[i];
      ++kept;
    }
  }
  size_ = kept;
}

bool ObstacleMap::evict_farthest_mapped(const geometry::Pose2& rover, double nearer_than_m) {
  std::size_t farthest = size_;
  double farthest_m = -1.0;
  for (std::size_t i = 0; i < size_; ++i) {
    const double d = distance_m(obstacles_[i], rover);
    if (sources_[i] == ObstacleSource::kMapped && d > farthest_m) {
      farthest = i;
      farthest_m = d;
    }
  }
  if (farthest == size_ || !(farthest_m > nearer_than_m)) {
    return false;
  }
  remove(farthest);
  return true;
}

void ObstacleMap::append(const Obstacle& obstacle, ObstacleSource source, std::uint32_t weight,
                         const PoseUncertainty& seen) {
  RN_ASSERT(size_ < capacity());
  obstacles_[size_] = obstacle;
  tilts_[size_] = tilt_of(obstacle);
  sources_[size_] = source;
  weights_[size_] = weight;
  seen_[size_] = seen;
  growth_m_[size_] = 0.0;
  ++size_;
}

}  // namespace rovernav::planning
