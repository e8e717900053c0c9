#pragma once
// Where a match may lie: a segment of the epipolar line (section 2.1.2) widened by a row and a
// column tolerance, and the geometries that produce it. The line comes from the fundamental
// matrix (l = F m1 with m1 = [x y 1]^T, so that m2^T F m1 = 0); its ends from the disparity or
// range bounds.
#include <cstdint>

#include <Eigen/Core>

namespace rovernav::stereo {

//! Pixels (x, y) within row_band_px rows and col_band_px columns of a point of the segment
//! end_a..end_b (each tolerance widened by half a pixel to reach the nearest integer pixel).
struct SearchRegion {
  Eigen::Vector2d end_a_px;
  Eigen::Vector2d end_b_px;
  std::uint16_t row_band_px;
  std::uint16_t col_band_px;
};

//! The columns [x_first, x_last] of one row inside a region (empty when x_first > x_last).
struct RowSpan {
  int x_first;
  int x_last;
};

//! The rows the region touches, [*y_first, *y_last].
void region_rows(const SearchRegion& region, int* y_first, int* y_last);

//! The span of row y inside the region.
RowSpan region_span(const SearchRegion& region, int y);

//! The region on line (a, b, c) (a x + b y + c = 0) between the feet of `near_px` and `far_px`.
SearchRegion region_on_line(const Eigen::Vector3d& line, const Eigen::Vector2d& near_px,
                            const Eigen::Vector2d& far_px, std::uint16_t row_band_px,
                            std::uint16_t col_band_px);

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
