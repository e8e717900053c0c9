#pragma once
// Where a match may lie: a piece of the epipolar curve (section 2.1.2) widened by a row and a
// column tolerance, and the geometries that produce it. For an ideal pair the curve is the line
// l = F m1 (m1 = [x y 1]^T, so that m2^T F m1 = 0) between the disparity or range bounds; through
// distorting lenses it bends, and a calibrated rig gives it as a polyline of projected points.
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "fsw/config/rangemap_config.hpp"

namespace rovernav::stereo {

//! Pixels (x, y) within row_band_px rows and col_band_px columns of a point of the polyline
//! vertex_px[0] .. vertex_px[vertex_count - 1] (each tolerance widened by half a pixel to reach
//! the nearest integer pixel).
struct SearchRegion {
  Eigen::Vector2d vertex_px[config::kEpipolarCurveVertices];
  std::size_t vertex_count;  //!< 2 .. kEpipolarCurveVertices
  std::uint16_t row_band_px;
  std::uint16_t col_band_px;
};

//! The region around the straight segment a..b.
SearchRegion segment_region(const Eigen::Vector2d& a_px, const Eigen::Vector2d& b_px,
                            std::uint16_t row_band_px, std::uint16_t col_band_px);

//! The columns [x_first, x_last] of one row inside a region (empty when x_first > x_last).
struct RowSpan {
  int x_first;
  int x_last;
};

//! The rows the region touches, [*y_first, *y_last].
void region_rows(const SearchRegion& region, int* y_first, int* y_last);

//! The span of row y inside the region: the hull of each segment's span (a curve bends little
//! within the rows of one band, so the hull adds few pixels).
RowSpan region_span(const SearchRegion& region, int y);

//! The stereo pair's search geometry, both ways (left to right for matching, right to left for
//! the consistency check).
class EpipolarGeometry {
 public:
  //! The right-image region for left pixel `left_px`; false when there is none.
  virtual bool right_region(const Eigen::Vector2d& left_px, SearchRegion* region) const = 0;
  //! The left-image region for right pixel `right_px`; false when there is none.
  virtual bool left_region(const Eigen::Vector2d& right_px, SearchRegion* region) const = 0;

 protected:
  ~EpipolarGeometry() = default;
};

//! Rectified pair: epipolar lines are rows, disparity d = xl - xr in [min, max].
struct RectifiedConfig {
  double min_disparity_px;
  double max_disparity_px;
  std::uint16_t row_band_px;  //!< rows searched either side (0 for a well rectified pair)
  std::uint16_t col_band_px;  //!< columns beyond the disparity bounds
};

//! Search geometry of a rectified pair.
class RectifiedGeometry final : public EpipolarGeometry {
 public:
  RectifiedGeometry() = default;
  //! False unless min <= max (disparities may be negative).
  bool configure(const RectifiedConfig& config);
  bool right_region(const Eigen::Vector2d& left_px, SearchRegion* region) const override;
  bool left_region(const Eigen::Vector2d& right_px, SearchRegion* region) const override;

 private:
  RectifiedConfig config_{};
  bool configured_ = false;
};

//! A given fundamental matrix (right^T F left = 0) with column bounds xl - xr in [min, max].
struct FundamentalConfig {
  Eigen::Matrix3d fundamental;
  double min_disparity_px;
  double max_disparity_px;
  std::uint16_t row_band_px;
  std::uint16_t col_band_px;
};

//! Search geometry from a fundamental matrix, for pairs whose epipolar lines are not vertical.
class FundamentalGeometry final : public EpipolarGeometry {
 public:
  FundamentalGeometry() = default;
  //! False unless min <= max and F is finite and non-zero.
  bool configure(const FundamentalConfig& config);
  bool right_region(const Eigen::Vector2d& left_px, SearchRegion* region) const override;
  bool left_region(const Eigen::Vector2d& right_px, SearchRegion* region) const override;

 private:
  FundamentalConfig config_{};
  bool configured_ = false;
};

}  // namespace rovernav::stereo
