#pragma once
// The simulated sand pit: a 9.1 x 4.5 m height field of soft sand with rocks, textured walls and
// a fixed sun. World frame: X along the 9.1 m side, Y along the 4.5 m side, Z up, origin at a pit
// corner; the sand's mean level is Z = 0. Everything is a pure function of WorldConfig (and its
// seed): two worlds built from the same config are identical.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "fsw/geometry/pose2.hpp"

namespace rovernav::sim {

//! A rock: a smooth, slightly irregular dome on the sand. Its footprint lies inside radius_m.
struct Rock {
  double x_m;       //!< centre, world X
  double y_m;       //!< centre, world Y
  double radius_m;  //!< bounding radius of the footprint
  double height_m;  //!< top above the sand at the centre
};

//! A circle that random rocks keep out of (start and goal areas of a trial).
struct KeepClear {
  double x_m;
  double y_m;
  double radius_m;
};

//! What a ray hit.
enum class Surface : std::uint8_t { kSand = 0, kRock = 1, kWall = 2, kSky = 3 };

//! Everything that defines a world; the defaults are the bench's pit.
struct WorldConfig {
  std::uint64_t seed = 1;  //!< drives relief, rocks and textures
  double size_x_m = 9.1;   //!< pit length along X
  double size_y_m = 4.5;   //!< pit width along Y
  double cell_m = 0.01;    //!< height-field grid spacing

  // Sand relief: long-wave undulation (wavelengths 0.5-2 m) plus wind ripples.
  double undulation_amplitude_m = 0.03;  //!< peak height of the undulation
  double ripple_amplitude_m = 0.003;     //!< ripple half height
  double ripple_wavelength_m = 0.09;     //!< ripple crest spacing
  // Sand appearance: fine, low-contrast texture (wavelengths 1-8 cm).
  double sand_albedo = 0.55;            //!< mean sand reflectance, 0..1
  double sand_texture_contrast = 0.08;  //!< relative albedo amplitude of the sand texture

  // Rocks: random ones, then the explicit list (both end up in rocks()).
  std::size_t random_rock_count = 20;  //!< rocks placed at random
  std::uint32_t rock_draw = 0;         //!< which draw of the random rocks (0: the seed's first)
  double rock_radius_min_m = 0.05;     //!< random rock radius range (log-uniform)
  double rock_radius_max_m = 0.35;
  double rock_height_max_m = 0.20;      //!< random heights are 0.4..1.0 x radius, capped here
  double rock_wall_margin_m = 0.3;      //!< random rocks stay this far from the walls
  std::vector<KeepClear> keep_clear;    //!< random rocks stay out of these circles
  std::vector<Rock> placed_rocks;       //!< rocks at given places (e.g. an obstruction)
  double rock_texture_contrast = 0.45;  //!< relative albedo amplitude of rock texture (high)

  // Walls and light.
  double wall_height_m = 1.0;           //!< wall top above Z = 0; above it is sky
  double wall_texture_contrast = 0.35;  //!< relative albedo amplitude of the wall texture
  double sun_azimuth_rad = 2.3;         //!< direction to the sun, CCW from +X
  double sun_elevation_rad = 0.8;       //!< sun height above the horizon
  double ambient = 0.35;                //!< share of light that is ambient (no shadow)
  double sky_radiance = 0.85;           //!< radiance of the sky (uniform), 0..1
  double rock_clearance_m = 0.08;       //!< rocks taller than this are obstacles (rover_collides)
};

//! Result of casting one ray.
struct RayHit {
  Surface surface;          //!< what was hit (kSky: nothing within the pit)
  double range_m;           //!< distance from the ray origin (infinity for the sky)
  Eigen::Vector3d point_w;  //!< hit point, world frame (undefined for the sky)
  double incidence_cos;     //!< |cos| of the angle between ray and surface normal
  int rock_index;           //!< index in rocks() for kRock, else -1
};

//! The pit: height field, rocks, walls, texture and lighting.
class World {
 public:
  //! Builds the height field, rocks and light map (takes ~0.1 s optimised).
  explicit World(const WorldConfig& config);

  //! The configuration it was built from.
  const WorldConfig& config() const { return config_; }
  //! Pit extent along X.
  double size_x_m() const { return config_.size_x_m; }
  //! Pit extent along Y.
  double size_y_m() const { return config_.size_y_m; }
  //! True when (x, y) lies on the pit floor.
  bool inside(double x_m, double y_m) const;

  //! Surface height (sand or rock top), bilinear in the grid; clamped at the walls.
  double height_m(double x_m, double y_m) const;
  //! Height of the sand alone (without rocks).
  double sand_height_m(double x_m, double y_m) const;
  //! Surface gradient (dZ/dX, dZ/dY) by central differences over one cell.
  Eigen::Vector2d gradient(double x_m, double y_m) const;
  //! Surface slope angle from horizontal.
  double slope_rad(double x_m, double y_m) const;
  //! Lowest and highest vertex of the height field.
  double min_height_m() const { return min_height_m_; }
  double max_height_m() const { return max_height_m_; }

  //! Index in rocks() of the rock whose surface is on top at (x, y), or -1 (sand).
  int rock_index_at(double x_m, double y_m) const;
  //! Every rock: random ones first, then config.placed_rocks.
  const std::vector<Rock>& rocks() const { return rocks_; }

  //! Reflectance 0..1 of the floor at (x, y), texture band-limited to `footprint_m` (the size
  //! of a pixel on the ground: texture finer than it averages out).
  double floor_albedo(double x_m, double y_m, double footprint_m) const;
  //! Light on the floor at (x, y): ambient + direct sun (Lambert, cast shadows), 0..1.
  double floor_shading(double x_m, double y_m) const;
  //! Radiance (albedo x shading) seen along a ray that produced `hit`, 0..1.
  double radiance(const RayHit& hit, double footprint_m) const;

  //! Casts a ray (unit `direction_w`) from `origin_w` against floor, walls and sky.
  RayHit cast_ray(const Eigen::Vector3d& origin_w, const Eigen::Vector3d& direction_w) const;

  //! True when a rover at `pose` with a rectangular footprint (half_width_m across, half_length_m
  //! along its heading) overlaps the bounding circle of a rock taller than
  //! config.rock_clearance_m. Lower rocks are driven over (they only cause slip).
  bool rover_collides(const geometry::Pose2& pose, double half_width_m, double half_length_m) const;
  //! Like rover_collides, returning the index of the first such rock, or -1.
  int colliding_rock(const geometry::Pose2& pose, double half_width_m, double half_length_m) const;

 private:
  struct RockShape {
    double base_z_m;    // sand height at the centre
    double phase1_rad;  // outline irregularity
    double phase2_rad;
    double albedo;  // base reflectance
    std::uint64_t texture_seed;
  };

  double vertex_height(std::size_t ix, std::size_t iy) const { return heights_[iy * nvx_ + ix]; }
  double bilinear(const std::vector<float>& grid, double x_m, double y_m) const;
  double sand_relief_m(double x_m, double y_m) const;
  double rock_top_m(std::size_t rock, double x_m, double y_m) const;
  bool march_floor(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_begin, double t_end,
                   double* t_hit) const;
  bool march_block(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_begin, double t_end,
                   double* t_hit) const;
  void build_light_map();

  WorldConfig config_;
  std::size_t nvx_ = 0;                // vertices along X
  std::size_t nvy_ = 0;                // vertices along Y
  std::vector<float> heights_;         // surface, per vertex
  std::vector<float> sand_;            // sand alone, per vertex
  std::vector<float> shading_;         // light map, per vertex
  std::vector<std::int16_t> rock_id_;  // top rock per vertex, -1 = sand
  std::size_t nbx_ = 0;                // coarse blocks for empty-space skipping
  std::size_t nby_ = 0;
  std::vector<float> block_max_;  // highest vertex per block
  double min_height_m_ = 0.0;
  double max_height_m_ = 0.0;
  std::vector<Rock> rocks_;
  std::vector<RockShape> shapes_;
};

}  // namespace rovernav::sim
