#include "host_sim/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "host_sim/sim/random.hpp"

namespace rovernav::sim {

namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::size_t kBlockCells = 8;        // coarse block = 8 x 8 cells for space skipping
constexpr double kValueNoiseSd = 0.43;        // measured sd of value_noise over many samples
constexpr double kRockMarginM = 0.002;        // a vertex belongs to a rock above sand + this
constexpr double kRockProfileExponent = 0.6;  // dome shape: (1 - s^2)^p, steep flanks
constexpr double kRockLumpiness = 0.08;       // share of the height in surface lumps

// Seeds of the independent procedural fields, mixed with the world seed.
constexpr std::uint64_t kSeedUndulation = 0x11;
constexpr std::uint64_t kSeedRipplePhase = 0x22;
constexpr std::uint64_t kSeedRippleGain = 0x33;
constexpr std::uint64_t kSeedSandTexture = 0x44;
constexpr std::uint64_t kSeedWallTexture = 0x55;
constexpr std::uint64_t kSeedRocks = 0x66;

double clamp01(double v) {
  return std::min(1.0, std::max(0.0, v));
}

// Band-limited fractal value noise with unit standard deviation at full resolution: octaves of
// wavelength lambda0 * 2^k fade out when they get finer than twice the pixel footprint.
double fractal(std::uint64_t seed, double x_m, double y_m, double lambda0_m, int octaves,
               double footprint_m) {
  double sum = 0.0;
  double lambda_m = lambda0_m;
  for (int k = 0; k < octaves; ++k) {
    const double weight = clamp01(lambda_m / std::max(footprint_m, 1e-6) - 1.0);
    if (weight > 0.0) {
      sum += weight * value_noise(mix64(seed + static_cast<std::uint64_t>(k)), x_m / lambda_m,
                                  y_m / lambda_m);
    }
    lambda_m *= 2.0;
  }
  return sum / (kValueNoiseSd * std::sqrt(static_cast<double>(octaves)));
}

Eigen::Vector3d sun_vector(const WorldConfig& c) {
  return Eigen::Vector3d(std::cos(c.sun_elevation_rad) * std::cos(c.sun_azimuth_rad),
                         std::cos(c.sun_elevation_rad) * std::sin(c.sun_azimuth_rad),
                         std::sin(c.sun_elevation_rad));
}

}  // namespace

World::World(const WorldConfig& config) : config_(config) {
  const double cell = config_.cell_m;
  nvx_ = static_cast<std::size_t>(std::lround(config_.size_x_m / cell)) + 1;
  nvy_ = static_cast<std::size_t>(std::lround(config_.size_y_m / cell)) + 1;
  heights_.assign(nvx_ * nvy_, 0.0f);
  sand_.assign(nvx_ * nvy_, 0.0f);
  rock_id_.assign(nvx_ * nvy_, -1);

  for (std::size_t iy = 0; iy < nvy_; ++iy) {
    for (std::size_t ix = 0; ix < nvx_; ++ix) {
      const float h = static_cast<float>(sand_relief_m(ix * cell, iy * cell));
      sand_[iy * nvx_ + ix] = h;
      heights_[iy * nvx_ + ix] = h;
    }
  }

  // Random rocks: log-uniform radius, no overlap, clear of the walls and keep-clear circles.
  Rng rng(mix64(config_.seed ^ kSeedRocks) + 0x9E3779B97F4A7C15ULL * config_.rock_draw);
  const auto make_shape = [&](const Rock& rock) {
    RockShape s{};
    s.base_z_m = sand_height_m(rock.x_m, rock.y_m);
    s.phase1_rad = rng.uniform(0.0, kTwoPi);
    s.phase2_rad = rng.uniform(0.0, kTwoPi);
    s.albedo = rng.uniform(0.25, 0.7);
    s.texture_seed = rng.next();
    return s;
  };
  for (std::size_t i = 0; i < config_.random_rock_count; ++i) {
    for (int attempt = 0; attempt < 200; ++attempt) {
      const double r =
          config_.rock_radius_min_m *
          std::pow(config_.rock_radius_max_m / config_.rock_radius_min_m, rng.uniform01());
      const double margin = config_.rock_wall_margin_m + r;
      const double x = rng.uniform(margin, config_.size_x_m - margin);
      const double y = rng.uniform(margin, config_.size_y_m - margin);
      const double h = std::min(config_.rock_height_max_m, r * rng.uniform(0.4, 1.0));
      bool free = true;
      for (const KeepClear& k : config_.keep_clear) {
        free = free && std::hypot(x - k.x_m, y - k.y_m) >= k.radius_m + r;
      }
      for (const Rock& other : rocks_) {
        free = free && std::hypot(x - other.x_m, y - other.y_m) >= other.radius_m + r;
      }
      for (const Rock& other : config_.placed_rocks) {
        free = free && std::hypot(x - other.x_m, y - other.y_m) >= other.radius_m + r;
      }
      if (free) {
        rocks_.push_back(Rock{x, y, r, h});
        shapes_.push_back(make_shape(rocks_.back()));
        break;
      }
    }
  }
  for (const Rock& rock : config_.placed_rocks) {
    rocks_.push_back(rock);
    shapes_.push_back(make_shape(rock));
  }

  // Stamp the rocks into the height field: the surface is the highest of sand and rock tops.
  for (std::size_t k = 0; k < rocks_.size(); ++k) {
    const Rock& rock = rocks_[k];
    const auto lo_x = static_cast<long>(std::floor((rock.x_m - rock.radius_m) / cell));
    const auto hi_x = static_cast<long>(std::ceil((rock.x_m + rock.radius_m) / cell));
    const auto lo_y = static_cast<long>(std::floor((rock.y_m - rock.radius_m) / cell));
    const auto hi_y = static_cast<long>(std::ceil((rock.y_m + rock.radius_m) / cell));
    for (long iy = std::max(0L, lo_y); iy <= std::min<long>(nvy_ - 1, hi_y); ++iy) {
      for (long ix = std::max(0L, lo_x); ix <= std::min<long>(nvx_ - 1, hi_x); ++ix) {
        const double top = rock_top_m(k, ix * cell, iy * cell);
        const std::size_t v = static_cast<std::size_t>(iy) * nvx_ + static_cast<std::size_t>(ix);
        if (top > sand_[v] + kRockMarginM && top > heights_[v]) {
          heights_[v] = static_cast<float>(top);
          rock_id_[v] = static_cast<std::int16_t>(k);
        }
      }
    }
  }

  const auto [lo, hi] = std::minmax_element(heights_.begin(), heights_.end());
  min_height_m_ = *lo;
  max_height_m_ = *hi;

  // Coarse max-height blocks: a bilinear surface never exceeds its highest vertex.
  nbx_ = (nvx_ - 1 + kBlockCells - 1) / kBlockCells;
  nby_ = (nvy_ - 1 + kBlockCells - 1) / kBlockCells;
  block_max_.assign(nbx_ * nby_, -std::numeric_limits<float>::infinity());
  for (std::size_t by = 0; by < nby_; ++by) {
    for (std::size_t bx = 0; bx < nbx_; ++bx) {
      float m = -std::numeric_limits<float>::infinity();
      for (std::size_t iy = by * kBlockCells; iy <= std::min(nvy_ - 1, (by + 1) * kBlockCells);
           ++iy) {
        for (std::size_t ix = bx * kBlockCells; ix <= std::min(nvx_ - 1, (bx + 1) * kBlockCells);
             ++ix) {
          m = std::max(m, heights_[iy * nvx_ + ix]);
        }
      }
      block_max_[by * nbx_ + bx] = m;
    }
  }
  build_light_map();
}

double World::sand_relief_m(double x_m, double y_m) const {
  const std::uint64_t s = config_.seed;
  // Undulation: three octaves, wavelengths 2, 1, 0.5 m.
  const double u = (value_noise(mix64(s ^ kSeedUndulation), x_m / 2.0, y_m / 2.0) +
                    0.5 * value_noise(mix64(s ^ (kSeedUndulation + 1)), x_m / 1.0, y_m / 1.0) +
                    0.25 * value_noise(mix64(s ^ (kSeedUndulation + 2)), x_m / 0.5, y_m / 0.5)) /
                   1.75;
  // Ripples: crests across a fixed wind direction, meandering, amplitude varying over ~1 m.
  const double wind_rad = 0.4;
  const double along = x_m * std::cos(wind_rad) + y_m * std::sin(wind_rad);
  const double phase = kTwoPi * along / config_.ripple_wavelength_m +
                       2.5 * value_noise(mix64(s ^ kSeedRipplePhase), x_m / 0.6, y_m / 0.6);
  const double gain = 0.5 + 0.5 * value_noise(mix64(s ^ kSeedRippleGain), x_m, y_m);
  return config_.undulation_amplitude_m * u + config_.ripple_amplitude_m * gain * std::sin(phase);
}

double World::rock_top_m(std::size_t k, double x_m, double y_m) const {
  const Rock& rock = rocks_[k];
  const RockShape& shape = shapes_[k];
  const double dx = x_m - rock.x_m;
  const double dy = y_m - rock.y_m;
  const double d = std::hypot(dx, dy);
  const double phi = std::atan2(dy, dx);
  // Outline between 0.76 and 1.0 of the bounding radius.
  const double r_eff =
      rock.radius_m * (1.0 - 0.08 * (1.0 + std::cos(2.0 * phi - shape.phase1_rad)) -
                       0.04 * (1.0 + std::cos(3.0 * phi - shape.phase2_rad)));
  const double s2 = (d / r_eff) * (d / r_eff);
  if (s2 >= 1.0) {
    return -kInf;
  }
  const double profile = std::pow(1.0 - s2, kRockProfileExponent);
  const double lump =
      kRockLumpiness * (1.0 - s2) * value_noise(shape.texture_seed, x_m / 0.05, y_m / 0.05);
  return shape.base_z_m + rock.height_m * (profile + lump);
}

void World::build_light_map() {
  const double cell = config_.cell_m;
  const Eigen::Vector3d sun = sun_vector(config_);
  const double tan_elevation = std::tan(config_.sun_elevation_rad);
  const double horizontal = std::hypot(sun.x(), sun.y());
  const double step_x = sun.x() / horizontal * cell;
  const double step_y = sun.y() / horizontal * cell;
  shading_.assign(nvx_ * nvy_, 0.0f);
  for (std::size_t iy = 0; iy < nvy_; ++iy) {
    for (std::size_t ix = 0; ix < nvx_; ++ix) {
      const std::size_t x0 = ix > 0 ? ix - 1 : ix;
      const std::size_t x1 = ix + 1 < nvx_ ? ix + 1 : ix;
      const std::size_t y0 = iy > 0 ? iy - 1 : iy;
      const std::size_t y1 = iy + 1 < nvy_ ? iy + 1 : iy;
      const double gx = (vertex_height(x1, iy) - vertex_height(x0, iy)) / ((x1 - x0) * cell);
      const double gy = (vertex_height(ix, y1) - vertex_height(ix, y0)) / ((y1 - y0) * cell);
      const Eigen::Vector3d n = Eigen::Vector3d(-gx, -gy, 1.0).normalized();
      const double direct = std::max(0.0, n.dot(sun));
      // Cast shadow: walk toward the sun until the ray is above the highest point of the pit.
      const double z0 = vertex_height(ix, iy);
      bool lit = true;
      const double reach_m = (max_height_m_ - z0) / tan_elevation;
      const auto steps = static_cast<int>(reach_m / cell) + 1;
      for (int k = 1; k <= steps && lit; ++k) {
        const double x = ix * cell + k * step_x;
        const double y = iy * cell + k * step_y;
        if (!inside(x, y)) {
          break;
        }
        lit = height_m(x, y) <= z0 + k * cell * tan_elevation + 0.001;
      }
      shading_[iy * nvx_ + ix] =
          static_cast<float>(config_.ambient + (1.0 - config_.ambient) * (lit ? direct : 0.0));
    }
  }
}

bool World::inside(double x_m, double y_m) const {
  return x_m >= 0.0 && y_m >= 0.0 && x_m <= config_.size_x_m && y_m <= config_.size_y_m;
}

double World::bilinear(const std::vector<float>& grid, double x_m, double y_m) const {
  const double gx = std::min(std::max(x_m / config_.cell_m, 0.0), static_cast<double>(nvx_ - 1));
  const double gy = std::min(std::max(y_m / config_.cell_m, 0.0), static_cast<double>(nvy_ - 1));
  const std::size_t ix = std::min(static_cast<std::size_t>(gx), nvx_ - 2);
  const std::size_t iy = std::min(static_cast<std::size_t>(gy), nvy_ - 2);
  const double tx = gx - static_cast<double>(ix);
  const double ty = gy - static_cast<double>(iy);
  const float* row0 = &grid[iy * nvx_ + ix];
  const float* row1 = row0 + nvx_;
  const double a = row0[0] + (row0[1] - row0[0]) * tx;
  const double b = row1[0] + (row1[1] - row1[0]) * tx;
  return a + (b - a) * ty;
}

double World::height_m(double x_m, double y_m) const {
  return bilinear(heights_, x_m, y_m);
}

double World::sand_height_m(double x_m, double y_m) const {
  return bilinear(sand_, x_m, y_m);
}

Eigen::Vector2d World::gradient(double x_m, double y_m) const {
  const double h = config_.cell_m;
  return Eigen::Vector2d((height_m(x_m + h, y_m) - height_m(x_m - h, y_m)) / (2.0 * h),
                         (height_m(x_m, y_m + h) - height_m(x_m, y_m - h)) / (2.0 * h));
}

double World::slope_rad(double x_m, double y_m) const {
  return std::atan(gradient(x_m, y_m).norm());
}

int World::rock_index_at(double x_m, double y_m) const {
  if (!inside(x_m, y_m)) {
    return -1;
  }
  const auto ix = static_cast<std::size_t>(std::lround(x_m / config_.cell_m));
  const auto iy = static_cast<std::size_t>(std::lround(y_m / config_.cell_m));
  return rock_id_[std::min(iy, nvy_ - 1) * nvx_ + std::min(ix, nvx_ - 1)];
}

double World::floor_albedo(double x_m, double y_m, double footprint_m) const {
  const int rock = rock_index_at(x_m, y_m);
  if (rock >= 0) {
    const RockShape& s = shapes_[static_cast<std::size_t>(rock)];
    const double t = fractal(s.texture_seed, x_m, y_m, 0.015, 4, footprint_m);
    return std::min(1.0, std::max(0.02, s.albedo * (1.0 + config_.rock_texture_contrast * t)));
  }
  const double t = fractal(mix64(config_.seed ^ kSeedSandTexture), x_m, y_m, 0.01, 4, footprint_m);
  return std::min(1.0,
                  std::max(0.02, config_.sand_albedo * (1.0 + config_.sand_texture_contrast * t)));
}

double World::floor_shading(double x_m, double y_m) const {
  return bilinear(shading_, x_m, y_m);
}

double World::radiance(const RayHit& hit, double footprint_m) const {
  switch (hit.surface) {
    case Surface::kSand:
    case Surface::kRock:
      return floor_albedo(hit.point_w.x(), hit.point_w.y(), footprint_m) *
             floor_shading(hit.point_w.x(), hit.point_w.y());
    case Surface::kWall: {
      // Which wall: the nearest boundary; u runs along it.
      const Eigen::Vector3d& p = hit.point_w;
      const double dist[4] = {p.x(), config_.size_x_m - p.x(), p.y(), config_.size_y_m - p.y()};
      const int wall = static_cast<int>(std::min_element(dist, dist + 4) - dist);
      static const double kNormals[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      const double u = wall < 2 ? p.y() : p.x();
      const Eigen::Vector3d n(kNormals[wall][0], kNormals[wall][1], 0.0);
      const double light =
          config_.ambient + (1.0 - config_.ambient) * std::max(0.0, n.dot(sun_vector(config_)));
      const double t =
          fractal(mix64(config_.seed ^ (kSeedWallTexture + wall)), u, p.z(), 0.03, 4, footprint_m);
      return std::min(1.0, std::max(0.02, 0.45 * (1.0 + config_.wall_texture_contrast * t))) *
             light;
    }
    case Surface::kSky:
    default:
      return config_.sky_radiance;
  }
}

bool World::march_block(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_begin,
                        double t_end, double* t_hit) const {
  const auto above = [&](double t) {
    return o.z() + t * d.z() - height_m(o.x() + t * d.x(), o.y() + t * d.y());
  };
  // Half a cell horizontally and at most 5 mm vertically per sample.
  const double dxy = std::hypot(d.x(), d.y());
  const double dt = std::min(0.5 * config_.cell_m / std::max(dxy, 1e-9),
                             0.005 / std::max(std::fabs(d.z()), 1e-9));
  double t_prev = t_begin;
  if (above(t_prev) <= 0.0) {
    *t_hit = t_prev;
    return true;
  }
  const auto n = static_cast<long>(std::min(4096.0, std::ceil((t_end - t_begin) / dt)));
  for (long k = 1; k <= n; ++k) {
    const double t = k == n ? t_end : t_begin + k * dt;
    if (above(t) <= 0.0) {
      double lo = t_prev;
      double hi = t;
      for (int i = 0; i < 14; ++i) {
        const double mid = 0.5 * (lo + hi);
        (above(mid) > 0.0 ? lo : hi) = mid;
      }
      *t_hit = 0.5 * (lo + hi);
      return true;
    }
    t_prev = t;
  }
  return false;
}

bool World::march_floor(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_begin,
                        double t_end, double* t_hit) const {
  const double block_m = config_.cell_m * kBlockCells;
  const Eigen::Vector3d p = o + t_begin * d;
  auto bx = static_cast<long>(std::floor(p.x() / block_m));
  auto by = static_cast<long>(std::floor(p.y() / block_m));
  bx = std::min(std::max(bx, 0L), static_cast<long>(nbx_) - 1);
  by = std::min(std::max(by, 0L), static_cast<long>(nby_) - 1);
  const long step_x = d.x() > 0.0 ? 1 : -1;
  const long step_y = d.y() > 0.0 ? 1 : -1;
  const double delta_x = std::fabs(d.x()) > 1e-12 ? block_m / std::fabs(d.x()) : kInf;
  const double delta_y = std::fabs(d.y()) > 1e-12 ? block_m / std::fabs(d.y()) : kInf;
  double next_x =
      std::fabs(d.x()) > 1e-12
          ? ((static_cast<double>(bx) + (d.x() > 0.0 ? 1.0 : 0.0)) * block_m - o.x()) / d.x()
          : kInf;
  double next_y =
      std::fabs(d.y()) > 1e-12
          ? ((static_cast<double>(by) + (d.y() > 0.0 ? 1.0 : 0.0)) * block_m - o.y()) / d.y()
          : kInf;
  double t = t_begin;
  const std::size_t max_blocks = nbx_ + nby_ + 2;
  for (std::size_t i = 0; i < max_blocks; ++i) {
    const double t_next = std::min(std::min(next_x, next_y), t_end);
    if (t_next > t) {
      const double z_low = o.z() + d.z() * (d.z() < 0.0 ? t_next : t);
      if (z_low <= block_max_[static_cast<std::size_t>(by) * nbx_ + static_cast<std::size_t>(bx)] &&
          march_block(o, d, t, t_next, t_hit)) {
        return true;
      }
      t = t_next;
    }
    if (t >= t_end) {
      return false;
    }
    if (next_x < next_y) {
      bx += step_x;
      next_x += delta_x;
      if (bx < 0 || bx >= static_cast<long>(nbx_)) {
        return false;
      }
    } else {
      by += step_y;
      next_y += delta_y;
      if (by < 0 || by >= static_cast<long>(nby_)) {
        return false;
      }
    }
  }
  return false;
}

RayHit World::cast_ray(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  RayHit hit{Surface::kSky, kInf, Eigen::Vector3d::Zero(), 0.0, -1};
  // The pit's box in XY: [t_in, t_out] is where the ray is over the floor.
  double t_in = 0.0;
  double t_out = kInf;
  const double size[2] = {config_.size_x_m, config_.size_y_m};
  for (int axis = 0; axis < 2; ++axis) {
    if (std::fabs(d[axis]) < 1e-12) {
      if (o[axis] < 0.0 || o[axis] > size[axis]) {
        return hit;
      }
      continue;
    }
    double ta = (0.0 - o[axis]) / d[axis];
    double tb = (size[axis] - o[axis]) / d[axis];
    if (ta > tb) {
      std::swap(ta, tb);
    }
    t_in = std::max(t_in, ta);
    t_out = std::min(t_out, tb);
  }
  if (t_in > t_out) {
    return hit;
  }
  // Only the part of the ray between the lowest and highest floor point can touch the floor.
  double tf0 = t_in;
  double tf1 = t_out;
  const double z_top = max_height_m_ + 1e-6;
  if (d.z() < 0.0) {
    tf0 = std::max(tf0, (z_top - o.z()) / d.z());
    tf1 = std::min(tf1, (min_height_m_ - 1e-6 - o.z()) / d.z());
  } else if (o.z() > z_top) {
    tf1 = -1.0;
  } else if (d.z() > 0.0) {
    tf1 = std::min(tf1, (z_top - o.z()) / d.z());
  }
  double t_hit = 0.0;
  if (tf0 <= tf1 && march_floor(o, d, tf0, tf1, &t_hit)) {
    hit.range_m = t_hit;
    hit.point_w = o + t_hit * d;
    hit.rock_index = rock_index_at(hit.point_w.x(), hit.point_w.y());
    hit.surface = hit.rock_index >= 0 ? Surface::kRock : Surface::kSand;
    const Eigen::Vector2d g = gradient(hit.point_w.x(), hit.point_w.y());
    hit.incidence_cos = std::fabs(Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized().dot(d));
    return hit;
  }
  // No floor: the wall where the ray leaves the pit (or enters it, from outside), else sky.
  const double t_wall = t_in > 0.0 ? t_in : t_out;
  const double z_wall = o.z() + t_wall * d.z();
  if (std::isfinite(t_wall) && z_wall <= config_.wall_height_m) {
    hit.surface = Surface::kWall;
    hit.range_m = t_wall;
    hit.point_w = o + t_wall * d;
    hit.incidence_cos = std::max(std::fabs(d.x()), std::fabs(d.y()));
  }
  return hit;
}

int World::colliding_rock(const geometry::Pose2& pose, double half_width_m,
                          double half_length_m) const {
  const double c = std::cos(pose.theta_rad);
  const double s = std::sin(pose.theta_rad);
  for (std::size_t k = 0; k < rocks_.size(); ++k) {
    const Rock& rock = rocks_[k];
    if (rock.height_m <= config_.rock_clearance_m) {
      continue;
    }
    // Rock centre in the rover frame, then the closest point of the footprint rectangle.
    const double dx = rock.x_m - pose.x_m;
    const double dy = rock.y_m - pose.y_m;
    const double fx = c * dx + s * dy;
    const double fy = -s * dx + c * dy;
    const double qx = std::min(std::max(fx, -half_length_m), half_length_m);
    const double qy = std::min(std::max(fy, -half_width_m), half_width_m);
    if (std::hypot(fx - qx, fy - qy) < rock.radius_m) {
      return static_cast<int>(k);
    }
  }
  return -1;
}

bool World::rover_collides(const geometry::Pose2& pose, double half_width_m,
                           double half_length_m) const {
  return colliding_rock(pose, half_width_m, half_length_m) >= 0;
}

}  // namespace rovernav::sim
