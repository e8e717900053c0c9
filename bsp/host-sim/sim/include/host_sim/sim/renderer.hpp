#pragma once
// Image synthesis for the simulated stereo cameras: per-pixel rays (from a camera model, in the
// rover frame) are moved to the world with the rover's TRUE pose (including roll and pitch), cast
// against the pit, shaded (Lambert + ambient, texture band-limited to the pixel footprint), then
// given Gaussian sensor noise and quantised to 8 bits. A ground-truth range image comes from the
// same rays.
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Geometry>

#include "host_sim/sim/world.hpp"

namespace rovernav::sim {

//! Unprojects a pixel (x = column, y = row; integers are pixel centres) to a ray in the rover
//! frame: origin and unit direction. False when the pixel has no ray.
using UnprojectFn = std::function<bool(const Eigen::Vector2d& pixel, Eigen::Vector3d* origin,
                                       Eigen::Vector3d* unit_direction)>;

//! The rays of one camera, computed once from its model.
class CameraRays {
 public:
  //! Rays for a width x height image with samples x samples rays per pixel (1 or more).
  CameraRays(std::uint16_t width_px, std::uint16_t height_px, int samples,
             const UnprojectFn& unproject);

  std::uint16_t width_px() const { return width_px_; }
  std::uint16_t height_px() const { return height_px_; }
  //! Rays per pixel side.
  int samples() const { return samples_; }
  //! Origin of sample `s` of pixel `p` (row-major index), rover frame.
  const Eigen::Vector3d& origin(std::size_t p, int s) const { return origin_[p * per_pixel_ + s]; }
  //! Unit direction of sample `s` of pixel `p`, rover frame.
  const Eigen::Vector3d& direction(std::size_t p, int s) const {
    return direction_[p * per_pixel_ + s];
  }
  //! The centre ray of pixel `p` (sample grid centre; exactly the pixel centre for samples = 1).
  const Eigen::Vector3d& centre_origin(std::size_t p) const { return centre_origin_[p]; }
  const Eigen::Vector3d& centre_direction(std::size_t p) const { return centre_direction_[p]; }
  //! False for pixels without a ray (rendered black, range NaN).
  bool valid(std::size_t p) const { return valid_[p] != 0; }
  //! Angle subtended by pixel `p` (to its neighbour), for texture band-limiting.
  double pixel_angle_rad(std::size_t p) const { return pixel_angle_[p]; }

 private:
  std::uint16_t width_px_;
  std::uint16_t height_px_;
  int samples_;
  std::size_t per_pixel_;
  std::vector<Eigen::Vector3d> origin_;
  std::vector<Eigen::Vector3d> direction_;
  std::vector<Eigen::Vector3d> centre_origin_;
  std::vector<Eigen::Vector3d> centre_direction_;
  std::vector<std::uint8_t> valid_;
  std::vector<double> pixel_angle_;
};

//! Sensor and exposure settings.
struct RenderConfig {
  double exposure_dn = 255.0;    //!< DN for radiance 1.0 (before clipping at 255)
  double noise_sd_dn = 1.5;      //!< Gaussian sensor noise, DN
  std::uint64_t noise_seed = 5;  //!< noise stream = f(noise_seed, frame, camera)
};

//! Ground truth of one camera: per pixel the centre ray's hit.
struct RangeImage {
  std::uint16_t width_px = 0;
  std::uint16_t height_px = 0;
  std::vector<float> range_m;                //!< along the ray from its origin; NaN: sky / no ray
  std::vector<Eigen::Vector3d> point_rover;  //!< hit point in the rover frame (NaN if none)
  std::vector<Surface> surface;              //!< what the centre ray hit
};

//! Renders camera images of a world.
class Renderer {
 public:
  //! A renderer of `world` (which must outlive it).
  Renderer(const World& world, const RenderConfig& config);

  //! Renders `rays` seen from `world_from_rover` into `image` (width x height bytes, row-major).
  //! `noise_stream` selects the noise: the same stream gives the same noise.
  void render(const CameraRays& rays, const Eigen::Isometry3d& world_from_rover,
              std::uint64_t noise_stream, std::uint8_t* image) const;
  //! Renders without noise and quantisation: radiance x exposure per pixel (for tests).
  void render_radiance(const CameraRays& rays, const Eigen::Isometry3d& world_from_rover,
                       std::vector<float>* dn) const;
  //! Ground-truth range image of the centre rays.
  void render_range(const CameraRays& rays, const Eigen::Isometry3d& world_from_rover,
                    RangeImage* out) const;
  //! The configuration.
  const RenderConfig& config() const { return config_; }

 private:
  double pixel_radiance(const CameraRays& rays, std::size_t p,
                        const Eigen::Isometry3d& world_from_rover) const;

  const World& world_;
  RenderConfig config_;
};

}  // namespace rovernav::sim
