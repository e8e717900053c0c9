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

void region_rows(const SearchRegion& region, int* y_first, int* y_last) {
  const double band = region.row_band_px + 0.5;
  const double lo = std::fmin(region.end_a_px.y(), region.end_b_px.y()) - band;
  const double hi = std::fmax(region.end_a_px.y(), region.end_b_px.y()) + band;
  *y_first = static_cast<int>(std::ceil(lo));
  *y_last = static_cast<int>(std::floor(hi));
}

RowSpan region_span(const SearchRegion& region, int y) {
  const double band = region.row_band_px + 0.5;
  const Eigen::Vector2d& a = region.end_a_px;
  const Eigen::Vector2d d = region.end_b_px - region.end_a_px;
  double t_lo = 0.0;
  double t_hi = 1.0;
  if (std::fabs(d.y()) < kFlat) {
    if (std::fabs(a.y() - y) > band) {
      return RowSpan{1, 0};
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
      return RowSpan{1, 0};
    }
  }
  const double xa = a.x() + t_lo * d.x();
  const double xb = a.x() + t_hi * d.x();
  const double cols = region.col_band_px + 0.5;
  return RowSpan{static_cast<int>(std::ceil(std::fmin(xa, xb) - cols)),
                 static_cast<int>(std::floor(std::fmax(xa, xb) + cols))};
}

SearchRegion region_on_line(const Eigen::Vector3d& line, const Eigen::Vector2d& near_px,
                            const Eigen::Vector2d& far_px, std::uint16_t row_band_px,
                            std::uint16_t col_band_px) {
  const Eigen::Vector2d normal(line.x(), line.y());
  const double n2 = normal.squaredNorm();
  RN_ASSERT(n2 > 0.0);
  const auto foot = [&](const Eigen::Vector2d& p) -> Eigen::Vector2d {
    return p - normal * ((normal.dot(p) + line.z()) / n2);
  };
  return SearchRegion{foot(near_px), foot(far_px), row_band_px, col_band_px};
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
  *region = SearchRegion{Eigen::Vector2d(left_px.x() - config_.max_disparity_px, left_px.y()),
                         Eigen::Vector2d(left_px.x() - config_.min_disparity_px, left_px.y()),
                         config_.row_band_px, config_.col_band_px};
  return true;
}

bool RectifiedGeometry::left_region(const Eigen::Vector2d& right_px, SearchRegion* region) const {
  RN_ASSERT(configured_);
  *region = SearchRegion{Eigen::Vector2d(right_px.x() + config_.min_disparity_px, right_px.y()),
                         Eigen::Vector2d(right_px.x() + config_.max_disparity_px, right_px.y()),
                         config_.row_band_px, config_.col_band_px};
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
  *region = SearchRegion{a, b, config_.row_band_px, config_.col_band_px};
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
  *region = SearchRegion{a, b, config_.row_band_px, config_.col_band_px};
  return true;
}

}  // namespace rovernav::stereo
