#include "host_sim/sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "host_sim/sim/random.hpp"

namespace rovernav::sim {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMinIncidenceCos = 0.2;  // footprint elongation is capped at 5x
}  // namespace

CameraRays::CameraRays(std::uint16_t width_px, std::uint16_t height_px, int samples,
                       const UnprojectFn& unproject)
    : width_px_(width_px),
      height_px_(height_px),
      samples_(std::max(1, samples)),
      per_pixel_(static_cast<std::size_t>(samples_) * static_cast<std::size_t>(samples_)) {
  const std::size_t n = std::size_t{width_px_} * height_px_;
  origin_.assign(n * per_pixel_, Eigen::Vector3d::Zero());
  direction_.assign(n * per_pixel_, Eigen::Vector3d::UnitX());
  centre_origin_.assign(n, Eigen::Vector3d::Zero());
  centre_direction_.assign(n, Eigen::Vector3d::UnitX());
  valid_.assign(n, 0);
  pixel_angle_.assign(n, 0.01);
  for (std::size_t row = 0; row < height_px_; ++row) {
    for (std::size_t col = 0; col < width_px_; ++col) {
      const std::size_t p = row * width_px_ + col;
      const Eigen::Vector2d centre(static_cast<double>(col), static_cast<double>(row));
      bool ok = unproject(centre, &centre_origin_[p], &centre_direction_[p]);
      if (samples_ == 1) {
        origin_[p] = centre_origin_[p];
        direction_[p] = centre_direction_[p];
        valid_[p] = ok ? 1 : 0;
        continue;
      }
      for (int sy = 0; sy < samples_ && ok; ++sy) {
        for (int sx = 0; sx < samples_ && ok; ++sx) {
          const Eigen::Vector2d sub =
              centre + Eigen::Vector2d((sx + 0.5) / samples_ - 0.5, (sy + 0.5) / samples_ - 0.5);
          const std::size_t k = p * per_pixel_ + static_cast<std::size_t>(sy * samples_ + sx);
          ok = unproject(sub, &origin_[k], &direction_[k]);
        }
      }
      valid_[p] = ok ? 1 : 0;
    }
  }
  // Pixel angle: to the horizontal neighbour (the left one on the last column).
  for (std::size_t row = 0; row < height_px_; ++row) {
    for (std::size_t col = 0; col < width_px_; ++col) {
      const std::size_t p = row * width_px_ + col;
      const std::size_t q = col + 1 < width_px_ ? p + 1 : p - 1;
      if (valid_[p] != 0 && valid_[q] != 0) {
        const double c = centre_direction_[p].dot(centre_direction_[q]);
        pixel_angle_[p] = std::acos(std::min(1.0, std::max(-1.0, c)));
      }
    }
  }
}

Renderer::Renderer(const World& world, const RenderConfig& config)
    : world_(world), config_(config) {}

double Renderer::pixel_radiance(const CameraRays& rays, std::size_t p,
                                const Eigen::Isometry3d& world_from_rover) const {
  const int n = rays.samples() * rays.samples();
  double sum = 0.0;
  for (int s = 0; s < n; ++s) {
    const Eigen::Vector3d o = world_from_rover * rays.origin(p, s);
    const Eigen::Vector3d d = world_from_rover.linear() * rays.direction(p, s);
    const RayHit hit = world_.cast_ray(o, d);
    // A pixel's footprint on the surface: range x pixel angle, stretched at grazing incidence
    // (by the square root of the stretch: between the footprint's short and long axes).
    const double footprint_m = std::isfinite(hit.range_m)
                                   ? hit.range_m * rays.pixel_angle_rad(p) /
                                         std::sqrt(std::max(kMinIncidenceCos, hit.incidence_cos))
                                   : 1.0;
    sum += world_.radiance(hit, footprint_m);
  }
  return sum / n;
}

void Renderer::render_radiance(const CameraRays& rays, const Eigen::Isometry3d& world_from_rover,
                               std::vector<float>* dn) const {
  const std::size_t n = std::size_t{rays.width_px()} * rays.height_px();
  dn->assign(n, 0.0f);
  for (std::size_t p = 0; p < n; ++p) {
    if (rays.valid(p)) {
      (*dn)[p] =
          static_cast<float>(config_.exposure_dn * pixel_radiance(rays, p, world_from_rover));
    }
  }
}

void Renderer::render(const CameraRays& rays, const Eigen::Isometry3d& world_from_rover,
                      std::uint64_t noise_stream, std::uint8_t* image) const {
  Rng noise(mix64(config_.noise_seed ^ mix64(noise_stream)));
  const std::size_t n = std::size_t{rays.width_px()} * rays.height_px();
  for (std::size_t p = 0; p < n; ++p) {
    double v = 0.0;
    if (rays.valid(p)) {
      v = config_.exposure_dn * pixel_radiance(rays, p, world_from_rover);
    }
    // Noise is drawn for every pixel so the stream does not depend on the scene.
    v += noise.normal(0.0, config_.noise_sd_dn);
    image[p] = static_cast<std::uint8_t>(std::lround(std::min(255.0, std::max(0.0, v))));
  }
}

void Renderer::render_range(const CameraRays& rays, const Eigen::Isometry3d& world_from_rover,
                            RangeImage* out) const {
  const std::size_t n = std::size_t{rays.width_px()} * rays.height_px();
  out->width_px = rays.width_px();
  out->height_px = rays.height_px();
  out->range_m.assign(n, static_cast<float>(kNaN));
  out->point_rover.assign(n, Eigen::Vector3d::Constant(kNaN));
  out->surface.assign(n, Surface::kSky);
  const Eigen::Isometry3d rover_from_world = world_from_rover.inverse();
  for (std::size_t p = 0; p < n; ++p) {
    if (!rays.valid(p)) {
      continue;
    }
    const Eigen::Vector3d o = world_from_rover * rays.centre_origin(p);
    const Eigen::Vector3d d = world_from_rover.linear() * rays.centre_direction(p);
    const RayHit hit = world_.cast_ray(o, d);
    out->surface[p] = hit.surface;
    if (hit.surface != Surface::kSky) {
      out->range_m[p] = static_cast<float>(hit.range_m);
      out->point_rover[p] = rover_from_world * hit.point_w;
    }
  }
}

}  // namespace rovernav::sim
