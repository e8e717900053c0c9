#pragma once
// The local ground under and ahead of the rover: a least-squares plane z = z0 + dzdx x + dzdy y
// through range-map points in the rover frame. The first plane is the rover's own ground, z = 0
// under its wheels; each fit takes the points within a band of the last plane, above or below.
// A fit over every point would be lifted and tilted by the rocks, and a rock face that holds
// most of a map's points (a big rock a few metres ahead) tilts it so far that its band sheds the
// near ground instead, which then stands "above" the plane as obstacles in front of the rover.
//
// Range maps are read through an adaptor, as nanoflann reads its points: any type with
//   std::size_t size() const;  Eigen::Vector3f point(std::size_t i) const;
// giving points in the ROVER frame (x forward, y left, z up, origin on the ground under the rover
// centre). Nothing is copied.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace rovernav::planning {

struct GroundFitConfig {
  double max_range_m;      //!< only points with hypot(x, y) below this are fitted
  double inlier_band_m;    //!< fits keep points at most this far from the last plane
  std::size_t iterations;  //!< fits in all (>= 1; the first from the rover's own plane z = 0)
  std::size_t max_points;  //!< points read from the adaptor (the range map's capacity)
};

//! A ground plane in the rover frame.
struct GroundPlane {
  double z0_m;
  double dzdx;
  double dzdy;
  std::uint32_t points;  //!< points in the last successful fit
  bool fitted;           //!< false: too few or degenerate points; the plane is z = 0
};

//! Height of a rover-frame point above the plane.
inline double height_above_m(const GroundPlane& plane, const Eigen::Vector3f& p) {
  return static_cast<double>(p.z()) - (plane.z0_m + plane.dzdx * static_cast<double>(p.x()) +
                                       plane.dzdy * static_cast<double>(p.y()));
}

//! True when the configuration is usable.
inline bool ground_fit_config_valid(const GroundFitConfig& c) {
  return std::isfinite(c.max_range_m) && c.max_range_m > 0.0 && std::isfinite(c.inlier_band_m) &&
         c.inlier_band_m > 0.0 && c.iterations >= 1U && c.iterations <= 16U && c.max_points > 0U;
}

//! Fits the local ground plane to the first min(size, max_points) points of `map`.
template <class RangeMap>
GroundPlane fit_ground_plane(const RangeMap& map, const GroundFitConfig& config) {
  GroundPlane plane{0.0, 0.0, 0.0, 0U, false};  // the rover's own ground until a fit succeeds
  const std::size_t n = (map.size() < config.max_points) ? map.size() : config.max_points;
  const double range_sq = config.max_range_m * config.max_range_m;
  for (std::size_t iteration = 0; iteration < config.iterations; ++iteration) {
    // Sums about the first point keep the normal equations well conditioned.
    double sx = 0.0, sy = 0.0, sz = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0, sxz = 0.0, syz = 0.0;
    std::uint32_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3f p = map.point(i);
      const double x = static_cast<double>(p.x());
      const double y = static_cast<double>(p.y());
      const double z = static_cast<double>(p.z());
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) ||
          !(x * x + y * y <= range_sq)) {
        continue;
      }
      if (!(std::fabs(height_above_m(plane, p)) <= config.inlier_band_m)) {
        continue;
      }
      sx += x;
      sy += y;
      sz += z;
      sxx += x * x;
      sxy += x * y;
      syy += y * y;
      sxz += x * z;
      syz += y * z;
      ++count;
    }
    if (count < 3U) {
      break;
    }
    // Centred normal equations: [cxx cxy; cxy cyy] [dzdx; dzdy] = [cxz; cyz].
    const double w = static_cast<double>(count);
    const double mx = sx / w;
    const double my = sy / w;
    const double mz = sz / w;
    const double cxx = sxx / w - mx * mx;
    const double cxy = sxy / w - mx * my;
    const double cyy = syy / w - my * my;
    const double cxz = sxz / w - mx * mz;
    const double cyz = syz / w - my * mz;
    const double det = cxx * cyy - cxy * cxy;
    if (!(det > 1e-9 * (cxx + cyy) * (cxx + cyy)) || !(det > 0.0)) {
      break;  // collinear points: the plane is not determined
    }
    plane.dzdx = (cxz * cyy - cyz * cxy) / det;
    plane.dzdy = (cyz * cxx - cxz * cxy) / det;
    plane.z0_m = mz - plane.dzdx * mx - plane.dzdy * my;
    plane.points = count;
    plane.fitted = true;
  }
  return plane;
}

}  // namespace rovernav::planning
