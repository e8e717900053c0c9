#include <cmath>

#include "host_sim/sim/world.hpp"

// CppUTest last: its leak detector redefines operator new for what follows.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::sim;

namespace {

// A world with no relief and no random rocks: every height is exactly 0 except placed rocks.
WorldConfig flat_config() {
  WorldConfig c;
  c.undulation_amplitude_m = 0.0;
  c.ripple_amplitude_m = 0.0;
  c.random_rock_count = 0;
  return c;
}

}  // namespace

TEST_GROUP(SimWorld){};

TEST(SimWorld, SameSeedGivesTheSameWorldAndAnotherSeedDoesNot) {
  // GIVEN two worlds from one config and a third with another seed
  WorldConfig c;
  c.seed = 42;
  const World a(c);
  const World b(c);
  c.seed = 43;
  const World other(c);
  // THEN rocks, heights and texture agree exactly for the same seed
  CHECK(a.rocks().size() > 10);
  LONGS_EQUAL(a.rocks().size(), b.rocks().size());
  for (std::size_t k = 0; k < a.rocks().size(); ++k) {
    DOUBLES_EQUAL(a.rocks()[k].x_m, b.rocks()[k].x_m, 0.0);
    DOUBLES_EQUAL(a.rocks()[k].y_m, b.rocks()[k].y_m, 0.0);
    DOUBLES_EQUAL(a.rocks()[k].radius_m, b.rocks()[k].radius_m, 0.0);
    DOUBLES_EQUAL(a.rocks()[k].height_m, b.rocks()[k].height_m, 0.0);
  }
  int differ = 0;
  for (double x = 0.05; x < 9.0; x += 0.37) {
    for (double y = 0.05; y < 4.4; y += 0.29) {
      DOUBLES_EQUAL(a.height_m(x, y), b.height_m(x, y), 0.0);
      DOUBLES_EQUAL(a.floor_albedo(x, y, 0.005), b.floor_albedo(x, y, 0.005), 0.0);
      differ += a.height_m(x, y) != other.height_m(x, y);
    }
  }
  // AND another seed gives another pit
  CHECK(differ > 100);
  CHECK(a.rocks()[0].x_m != other.rocks()[0].x_m);
}

TEST(SimWorld, AnotherRockDrawMovesTheRocksAndKeepsTheSand) {
  // GIVEN the same seed with its first and its second draw of random rocks
  WorldConfig c;
  c.seed = 42;
  const World first(c);
  c.rock_draw = 1;
  const World second(c);
  // THEN the rocks differ and the sand relief under them does not
  CHECK(first.rocks()[0].x_m != second.rocks()[0].x_m);
  int moved = 0;
  for (double x = 0.05; x < 9.0; x += 0.37) {
    for (double y = 0.05; y < 4.4; y += 0.29) {
      DOUBLES_EQUAL(first.sand_height_m(x, y), second.sand_height_m(x, y), 0.0);
      moved += (first.rock_index_at(x, y) < 0) != (second.rock_index_at(x, y) < 0);
    }
  }
  CHECK(moved > 5);
}

TEST(SimWorld, RandomRocksRespectTheirRangesAndKeepClearAreas) {
  // GIVEN a config with a keep-clear circle at the start
  WorldConfig c;
  c.keep_clear.push_back(KeepClear{1.0, 2.25, 0.8});
  const World w(c);
  LONGS_EQUAL(c.random_rock_count, w.rocks().size());
  for (const Rock& r : w.rocks()) {
    // THEN every rock has its size in range and stays off the keep-clear circle and the walls
    CHECK(r.radius_m >= c.rock_radius_min_m && r.radius_m <= c.rock_radius_max_m);
    CHECK(r.height_m > 0.0 && r.height_m <= c.rock_height_max_m);
    CHECK(std::hypot(r.x_m - 1.0, r.y_m - 2.25) >= 0.8 + r.radius_m);
    CHECK(r.x_m - r.radius_m >= c.rock_wall_margin_m - 1e-9);
    CHECK(r.y_m + r.radius_m <= c.size_y_m - c.rock_wall_margin_m + 1e-9);
  }
}

TEST(SimWorld, FlatSandHasZeroHeightAndSlope) {
  const World w(flat_config());
  for (double x = 0.0; x <= 9.1; x += 0.61) {
    DOUBLES_EQUAL(0.0, w.height_m(x, 2.0), 0.0);
    DOUBLES_EQUAL(0.0, w.slope_rad(x, 2.0), 0.0);
    LONGS_EQUAL(-1, w.rock_index_at(x, 2.0));
  }
}

TEST(SimWorld, UndulationStaysWithinItsAmplitude) {
  // GIVEN the default relief and no rocks
  WorldConfig c;
  c.random_rock_count = 0;
  const World w(c);
  // THEN the surface lies within undulation + ripple amplitude and has gentle slopes
  CHECK(w.max_height_m() <= c.undulation_amplitude_m + c.ripple_amplitude_m + 1e-6);
  CHECK(w.min_height_m() >= -(c.undulation_amplitude_m + c.ripple_amplitude_m) - 1e-6);
  CHECK(w.max_height_m() - w.min_height_m() > 0.01);
  for (double x = 0.3; x < 9.0; x += 0.5) {
    CHECK(w.slope_rad(x, 1.7) < 0.3);
  }
}

TEST(SimWorld, PlacedRockStandsWhereItWasPut) {
  // GIVEN a flat pit with one 15 cm rock of radius 20 cm at (5, 2)
  WorldConfig c = flat_config();
  c.placed_rocks.push_back(Rock{5.0, 2.0, 0.20, 0.15});
  const World w(c);
  LONGS_EQUAL(1, w.rocks().size());
  // THEN its top is the given height (within the 8 % surface lumpiness), it owns its centre,
  // its flank slopes, and the sand beyond its radius is untouched
  DOUBLES_EQUAL(0.15, w.height_m(5.0, 2.0), 0.15 * 0.08 + 1e-6);
  LONGS_EQUAL(0, w.rock_index_at(5.0, 2.0));
  CHECK(w.slope_rad(5.12, 2.0) > 0.3);
  DOUBLES_EQUAL(0.0, w.height_m(5.21, 2.0), 0.0);
  DOUBLES_EQUAL(0.0, w.height_m(5.0, 1.79), 0.0);
  LONGS_EQUAL(-1, w.rock_index_at(5.25, 2.0));
}

TEST(SimWorld, FootprintCollidesOnlyWithRocksTallerThanTheClearance) {
  // GIVEN a tall rock (15 cm) at (5, 2) and a low one (5 cm) at (7, 2), radius 10 cm each
  WorldConfig c = flat_config();
  c.placed_rocks.push_back(Rock{5.0, 2.0, 0.10, 0.15});
  c.placed_rocks.push_back(Rock{7.0, 2.0, 0.10, 0.05});
  const World w(c);
  const double hw = 0.25;
  const double hl = 0.30;
  // THEN a rover facing +X touches the tall rock once its front edge passes x = 4.9
  CHECK_FALSE(w.rover_collides(geometry::Pose2{4.55, 2.0, 0.0}, hw, hl));
  CHECK(w.rover_collides(geometry::Pose2{4.65, 2.0, 0.0}, hw, hl));
  LONGS_EQUAL(0, w.colliding_rock(geometry::Pose2{4.65, 2.0, 0.0}, hw, hl));
  // AND facing +Y the narrower half width counts (edge at x + 0.25)
  CHECK_FALSE(w.rover_collides(geometry::Pose2{4.62, 2.0, 1.5707963267948966}, hw, hl));
  CHECK(w.rover_collides(geometry::Pose2{4.68, 2.0, 1.5707963267948966}, hw, hl));
  // AND passing beside it at 36 cm is clear (half width 25 cm + radius 10 cm)
  CHECK_FALSE(w.rover_collides(geometry::Pose2{5.0, 2.36, 0.0}, hw, hl));
  // AND the low rock is driven over
  CHECK_FALSE(w.rover_collides(geometry::Pose2{7.0, 2.0, 0.0}, hw, hl));
}

TEST(SimWorld, RaysHitTheFloorTheWallsOrTheSky) {
  const World w(flat_config());
  // GIVEN a ray from 0.5 m up toward the floor point (2, 1, 0)
  const Eigen::Vector3d o(1.0, 1.0, 0.5);
  const RayHit floor = w.cast_ray(o, (Eigen::Vector3d(2.0, 1.0, 0.0) - o).normalized());
  // THEN it hits sand there (to a tenth of a millimetre)
  CHECK(floor.surface == Surface::kSand);
  DOUBLES_EQUAL(2.0, floor.point_w.x(), 1e-4);
  DOUBLES_EQUAL(0.0, floor.point_w.z(), 1e-4);
  DOUBLES_EQUAL(std::hypot(1.0, 0.5), floor.range_m, 1e-4);
  // AND a level ray meets the far wall, a steep upward one the sky
  const RayHit wall = w.cast_ray(o, Eigen::Vector3d(1.0, 0.0, 0.0));
  CHECK(wall.surface == Surface::kWall);
  DOUBLES_EQUAL(9.1, wall.point_w.x(), 1e-9);
  const RayHit sky = w.cast_ray(o, Eigen::Vector3d(0.0, 0.6, 0.8));
  CHECK(sky.surface == Surface::kSky);
  CHECK(std::isinf(sky.range_m));
}

TEST(SimWorld, RaysFindRocksAndTheirSurfaceMatchesTheHeightField) {
  // GIVEN the default pit
  const World w(WorldConfig{});
  const Rock& r = w.rocks()[0];
  // WHEN a ray is cast straight down onto a rock's centre
  const RayHit down = w.cast_ray(Eigen::Vector3d(r.x_m, r.y_m, 1.0), Eigen::Vector3d(0, 0, -1));
  // THEN it hits that rock at the height-field height
  CHECK(down.surface == Surface::kRock);
  LONGS_EQUAL(0, down.rock_index);
  DOUBLES_EQUAL(w.height_m(r.x_m, r.y_m), down.point_w.z(), 1e-5);
  // AND slanted rays in many directions end on the surface
  for (int k = 0; k < 200; ++k) {
    const double a = 0.031 * k;
    const Eigen::Vector3d d(std::cos(a) * 0.8, std::sin(a) * 0.8, -0.2 - 0.002 * k);
    const RayHit h = w.cast_ray(Eigen::Vector3d(4.5, 2.2, 0.5), d.normalized());
    if (h.surface == Surface::kSand || h.surface == Surface::kRock) {
      DOUBLES_EQUAL(w.height_m(h.point_w.x(), h.point_w.y()), h.point_w.z(), 1e-4);
    }
  }
}
