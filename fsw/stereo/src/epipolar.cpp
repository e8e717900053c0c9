#include "fsw/stereo/epipolar.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "platform/assert.hpp"

namespace rovernav::stereo {

namespace {

constexpr double kFlat = 1e-9;

// Point of the line (a, b, c) at column x; false for a (near) vertical line.
bool point_at_column(const Eigen::Vector3d& line, double x, Eigen::Vector2d* p) {
  if (std::fabs(line.y()) < kFlat * (std::fabs(line.x()) + std::fabs(line.z()) + 1.0) ||
      std::fabs(line.y()) < std::fabs(line.x())) {
    return false;
  }
  *p = Eigen::Vector2d(x, -(line.x() * x + line.z()) / line.y());
  return true;
}

}  // namespace

SearchRegion segment_region(const Eigen::Vector2d& a_px, const Eigen::Vector2d& b_px,
                            std::uint16_t row_band_px, std::uint16_t col_band_px) {
  SearchRegion region{};
  region.vertex_px[0] = a_px;
  region.vertex_px[1] = b_px;
  region.vertex_count = 2;
  region.row_band_px = row_band_px;
  region.col_band_px = col_band_px;
  return region;
}

void region_rows(const SearchRegion& region, int* y_first, int* y_last) {
  RN_ASSERT(region.vertex_count >= 2 && region.vertex_count <= config::kEpipolarCurveVertices);
  double lo = region.vertex_px[0].y();
  double hi = lo;
  for (std::size_t k = 1; k < region.vertex_count; ++k) {
    lo = std::fmin(lo, region.vertex_px[k].y());
    hi = std::fmax(hi, region.vertex_px[k].y());
  }
  const double band = region.row_band_px + 0.5;
  *y_first = static_cast<int>(std::ceil(lo - band));
  *y_last = static_cast<int>(std::floor(hi + band));
}

RowSpan region_span(const SearchRegion& region, int y) {
  RN_ASSERT(region.vertex_count >= 2 && region.vertex_count <= config::kEpipolarCurveVertices);
  const double band = region.row_band_px + 0.5;
  bool found = false;
  double x_lo = 0.0;
  double x_hi = 0.0;
  for (std::size_t k = 0; k + 1 < region.vertex_count; ++k) {
    const Eigen::Vector2d& a = region.vertex_px[k];
    const Eigen::Vector2d d = region.vertex_px[k + 1] - a;
    double t_lo = 0.0;
    double t_hi = 1.0;
    if (std::fabs(d.y()) < kFlat) {
      if (std::fabs(a.y() - y) > band) {
        continue;
      }
    } else {
      double t0 = (y - band - a.y()) / d.y();
      double t1 = (y + band - a.y()) / d.y();
      if (t0 > t1) {
        const double t = t0;
        t0 = t1;
        t1 = t;
      }
      t_lo = std::fmax(t0, 0.0);
      t_hi = std::fmin(t1, 1.0);
      if (t_lo > t_hi) {
        continue;
      }
    }
    const double xa = a.x() + t_lo * d.x();
    const double xb = a.x() + t_hi * d.x();
    const double lo = std::fmin(xa, xb);
    const double hi = std::fmax(xa, xb);
    x_lo = found ? std::fmin(x_lo, lo) : lo;
    x_hi = found ? std::fmax(x_hi, hi) : hi;
    found = true;
  }
  if (!found) {
    return RowSpan{1, 0};
  }
  const double cols = region.col_band_px + 0.5;
  return RowSpan{static_cast<int>(std::ceil(x_lo - cols)),
                 static_cast<int>(std::floor(x_hi + cols))};
}

bool RectifiedGeometry::configure(const RectifiedConfig& config) {
  configured_ = std::isfinite(config.min_disparity_px) && std::isfinite(config.max_disparity_px) &&
                config.min_disparity_px <= config.max_disparity_px;
  if (configured_) {
    config_ = config;
  }
  return configured_;
}

bool RectifiedGeometry::right_region(const Eigen::Vector2d& left_px, SearchRegion* region) const {
  RN_ASSERT(configured_);
  *region = segment_region(Eigen::Vector2d(left_px.x() - config_.max_disparity_px, left_px.y()),
                           Eigen::Vector2d(left_px.x() - config_.min_disparity_px, left_px.y()),
                           config_.row_band_px, config_.col_band_px);
  return true;
}

bool RectifiedGeometry::left_region(const Eigen::Vector2d& right_px, SearchRegion* region) const {
  RN_ASSERT(configured_);
  *region = segment_region(Eigen::Vector2d(right_px.x() + config_.min_disparity_px, right_px.y()),
                           Eigen::Vector2d(right_px.x() + config_.max_disparity_px, right_px.y()),
                           config_.row_band_px, config_.col_band_px);
  return true;
}

bool FundamentalGeometry::configure(const FundamentalConfig& config) {
  configured_ = config.fundamental.allFinite() && config.fundamental.norm() > 0.0 &&
                std::isfinite(config.min_disparity_px) && std::isfinite(config.max_disparity_px) &&
                config.min_disparity_px <= config.max_disparity_px;
  if (configured_) {
    config_ = config;
  }
  return configured_;
}

bool FundamentalGeometry::right_region(const Eigen::Vector2d& left_px, SearchRegion* region) const {
  RN_ASSERT(configured_);
  const Eigen::Vector3d line = config_.fundamental * left_px.homogeneous();
  Eigen::Vector2d a;
  Eigen::Vector2d b;
  if (!point_at_column(line, left_px.x() - config_.max_disparity_px, &a) ||
      !point_at_column(line, left_px.x() - config_.min_disparity_px, &b)) {
    return false;
  }
  *region = segment_region(a, b, config_.row_band_px, config_.col_band_px);
  return true;
}

bool FundamentalGeometry::left_region(const Eigen::Vector2d& right_px, SearchRegion* region) const {
  RN_ASSERT(configured_);
  const Eigen::Vector3d line = config_.fundamental.transpose() * right_px.homogeneous();
  Eigen::Vector2d a;
  Eigen::Vector2d b;
  if (!point_at_column(line, right_px.x() + config_.min_disparity_px, &a) ||
      !point_at_column(line, right_px.x() + config_.max_disparity_px, &b)) {
    return false;
  }
  *region = segment_region(a, b, config_.row_band_px, config_.col_band_px);
  return true;
}

}  // namespace rovernav::stereo
