// The obstacle list (commanded and mapped, merged) and obstacles found in range maps.
#include <cmath>
#include <vector>

#include "../support/synthetic_range_map.hpp"
#include "fsw/events/events.hpp"
#include "fsw/planning/ground_fit.hpp"
#include "fsw/planning/obstacle_extractor.hpp"
#include "fsw/planning/obstacle_map.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::planning;
using rovernav::test::add_ground;
using rovernav::test::add_rock;
using rovernav::test::Plane;
using rovernav::test::SyntheticRangeMap;

namespace {

const geometry::Pose2 kOrigin{0.0, 0.0, 0.0};

// True when every one of 72 boundary points of `inner` lies inside or on `outer`.
bool contains_ellipse(const Obstacle& outer, const Obstacle& inner) {
  for (int k = 0; k < 72; ++k) {
    const double t = 2.0 * geometry::kPi * k / 72.0;
    const Complex p =
        Complex(inner.x_m, inner.y_m) +
        Complex(inner.a_m * std::cos(t), inner.b_m * std::sin(t)) * std::polar(1.0, inner.tilt_rad);
    if (normalized_radius_sq(outer, p.real(), p.imag()) > 1.0 + 1e-9) {
      return false;
    }
  }
  return true;
}

}  // namespace

TEST_GROUP(ObstacleMap) {
  ObstacleMap map;
  void setup() override {
    events::log().clear();
  }
};

TEST(ObstacleMap, StoresValidAndRejectsInvalidCommandedObstacles) {
  CHECK(map.add_commanded(make_cylinder(1.0, 1.0, 0.3), kOrigin) == MapStatus::kAdded);
  CHECK(map.add_commanded(make_ellipse(1.0, 1.0, 0.3, 0.5, 0.0), kOrigin) == MapStatus::kInvalid);
  LONGS_EQUAL(1, static_cast<long>(map.size()));
  LONGS_EQUAL(1, static_cast<long>(events::log().count_of(kEventObstacleRejected)));
}

TEST(ObstacleMap, HoldsAtLeast32AndRefusesMoreCommanded) {
  for (int i = 0; i < 32; ++i) {
    CHECK(map.add_commanded(make_cylinder(i, 0.0, 0.1), kOrigin) == MapStatus::kAdded);
  }
  LONGS_EQUAL(32, static_cast<long>(map.size()));
  CHECK(map.add_commanded(make_cylinder(40.0, 0.0, 0.1), kOrigin) == MapStatus::kFull);
  LONGS_EQUAL(1, static_cast<long>(events::log().count_of(kEventObstacleListFull)));
  LONGS_EQUAL(32, static_cast<long>(map.size()));
}

TEST(ObstacleMap, CommandedObstaclesEvictTheFarthestMapped) {
  for (int i = 0; i < 31; ++i) {
    CHECK(map.add_commanded(make_cylinder(i, 0.0, 0.1), kOrigin) == MapStatus::kAdded);
  }
  CHECK(map.add_mapped(make_ellipse(0.0, 9.0, 0.3, 0.3, 0.0), 10, kOrigin) == MapStatus::kAdded);
  CHECK(map.add_commanded(make_cylinder(-5.0, 0.0, 0.1), kOrigin) == MapStatus::kAdded);
  LONGS_EQUAL(32, static_cast<long>(map.count(ObstacleSource::kCommanded)));
  LONGS_EQUAL(0, static_cast<long>(map.count(ObstacleSource::kMapped)));
}

TEST(ObstacleMap, OverlappingMappedObstaclesMergeIntoOneThatContainsBoth) {
  const Obstacle a = make_ellipse(2.0, 0.0, 0.5, 0.3, 0.2);
  const Obstacle b = make_ellipse(2.6, 0.3, 0.4, 0.3, -0.7);
  CHECK(map.add_mapped(a, 40, kOrigin) == MapStatus::kAdded);
  CHECK(map.add_mapped(b, 20, kOrigin) == MapStatus::kMerged);
  LONGS_EQUAL(1, static_cast<long>(map.size()));
  CHECK(contains_ellipse(map.at(0), a));
  CHECK(contains_ellipse(map.at(0), b));
  // AND the merge is not just a huge blob: its area is under twice the two areas summed
  const double area = map.at(0).a_m * map.at(0).b_m;
  CHECK(area < 2.0 * (a.a_m * a.b_m + b.a_m * b.b_m));
}

TEST(ObstacleMap, ANewObstacleBridgingTwoMergesAllThree) {
  CHECK(map.add_mapped(make_cylinder(0.0, 2.0, 0.3), 10, kOrigin) == MapStatus::kAdded);
  CHECK(map.add_mapped(make_cylinder(1.2, 2.0, 0.3), 10, kOrigin) == MapStatus::kAdded);
  LONGS_EQUAL(2, static_cast<long>(map.size()));
  CHECK(map.add_mapped(make_ellipse(0.6, 2.0, 0.5, 0.2, 0.0), 10, kOrigin) == MapStatus::kMerged);
  LONGS_EQUAL(1, static_cast<long>(map.size()));
  LONGS_EQUAL(2, map.merges());
}

TEST(ObstacleMap, SeparateObstaclesStaySeparateAndCommandedOnesNeverMerge) {
  CHECK(map.add_commanded(make_cylinder(0.0, 0.0, 0.5), kOrigin) == MapStatus::kAdded);
  CHECK(map.add_mapped(make_cylinder(0.2, 0.0, 0.5), 10, kOrigin) == MapStatus::kAdded);
  CHECK(map.add_mapped(make_cylinder(3.0, 0.0, 0.5), 10, kOrigin) == MapStatus::kAdded);
  LONGS_EQUAL(3, static_cast<long>(map.size()));
  map.clear_commanded();
  LONGS_EQUAL(2, static_cast<long>(map.size()));
  CHECK(map.source(0) == ObstacleSource::kMapped);
  map.clear_mapped();
  LONGS_EQUAL(0, static_cast<long>(map.size()));
}

TEST(ObstacleMap, AFullListKeepsTheNearestMappedObstacles) {
  for (int i = 0; i < 32; ++i) {
    CHECK(map.add_mapped(make_cylinder(2.0 * i + 1.0, 0.0, 0.2), 5, kOrigin) == MapStatus::kAdded);
  }
  // GIVEN a full list  WHEN a nearer obstacle arrives  THEN it replaces the farthest
  CHECK(map.add_mapped(make_cylinder(0.0, -1.0, 0.2), 5, kOrigin) == MapStatus::kAdded);
  for (std::size_t i = 0; i < map.size(); ++i) {
    CHECK(map.at(i).x_m < 63.0);
  }
  // WHEN a farther one arrives  THEN it is refused, with an event
  CHECK(map.add_mapped(make_cylinder(100.0, 0.0, 0.2), 5, kOrigin) == MapStatus::kFull);
  LONGS_EQUAL(1, static_cast<long>(events::log().count_of(kEventObstacleListFull)));
}

TEST(ObstacleMap, EveryEntryKeepsTheTiltOfItsObstacle) {
  // GIVEN commanded and mapped ellipses of different tilts, two of the mapped ones merging
  CHECK(map.add_commanded(make_ellipse(0.0, 0.0, 0.5, 0.2, 0.4), kOrigin) == MapStatus::kAdded);
  CHECK(map.add_mapped(make_ellipse(2.0, 0.0, 0.5, 0.3, 0.2), 40, kOrigin) == MapStatus::kAdded);
  CHECK(map.add_commanded(make_ellipse(0.0, 3.0, 0.6, 0.1, -1.3), kOrigin) == MapStatus::kAdded);
  CHECK(map.add_mapped(make_ellipse(5.0, 1.0, 0.4, 0.2, 2.5), 10, kOrigin) == MapStatus::kAdded);
  CHECK(map.add_mapped(make_ellipse(2.6, 0.3, 0.4, 0.3, -0.7), 20, kOrigin) == MapStatus::kMerged);
  LONGS_EQUAL(4, static_cast<long>(map.size()));
  // WHEN entries move (the merge removed one, forgetting a source removes more)  THEN each
  // entry's cosine and sine are still those of its own tilt
  for (int round = 0; round < 2; ++round) {
    for (std::size_t i = 0; i < map.size(); ++i) {
      DOUBLES_EQUAL(std::cos(map.at(i).tilt_rad), map.tilt(i).cos_tilt, 0.0);
      DOUBLES_EQUAL(std::sin(map.at(i).tilt_rad), map.tilt(i).sin_tilt, 0.0);
    }
    map.clear_commanded();
  }
  LONGS_EQUAL(2, static_cast<long>(map.size()));
}

TEST(ObstacleMap, ADesignatedRockGrowsByThreeSigmaOfThePositionEllipsesMajorAxis) {
  // GIVEN a designated cylinder (world frame) and a rover whose position is uncertain by
  // sigma 0.10 m along x, 0.05 m along y, and 0.1 rad in heading
  CHECK(map.add_commanded(make_cylinder(3.0, 0.0, 0.4), kOrigin) == MapStatus::kAdded);
  const PoseUncertainty now{0.01, 0.0, 0.0025, 0.01};
  // WHEN the map grows its entries for that uncertainty
  map.grow_for_uncertainty(now, kOrigin, 3.0);
  // THEN the rock grows by 3 sigma of the major axis, 0.30 m: the heading does not move a rock
  // fixed in the world
  DOUBLES_EQUAL(0.30, map.growth_m(0), 1e-12);
  DOUBLES_EQUAL(0.70, map.grown(0).a_m, 1e-12);
  DOUBLES_EQUAL(0.70, map.grown(0).b_m, 1e-12);
  DOUBLES_EQUAL(0.40, map.at(0).a_m, 0.0);  // the believed rock is unchanged
  DOUBLES_EQUAL(0.30, map.max_growth_m(), 1e-12);
  // AND a tilted ellipse of the same variances grows by its major axis too, rounded up to a cm
  map.grow_for_uncertainty(PoseUncertainty{0.005, 0.004, 0.005, 0.0}, kOrigin, 3.0);
  DOUBLES_EQUAL(0.29, map.growth_m(0), 1e-12);  // sqrt(0.009) = 0.0949 m: 3 sigma 0.285 m
  // AND with no uncertainty nothing grows
  map.grow_for_uncertainty(PoseUncertainty{}, kOrigin, 3.0);
  DOUBLES_EQUAL(0.0, map.growth_m(0), 0.0);
}

TEST(ObstacleMap, AMappedRockGrowsOnlyByTheUncertaintyGatheredSinceItWasSeen) {
  // GIVEN a rock placed from a range map 2 m from the rover while the pose's uncertainty was
  // already sigma 0.10 m (both axes) and 0.02 rad
  const PoseUncertainty seen{0.01, 0.0, 0.01, 0.0004};
  CHECK(map.add_mapped(make_cylinder(2.0, 0.0, 0.4), 30, kOrigin, seen) == MapStatus::kAdded);
  // WHEN the uncertainty has not grown since THEN the rock does not grow: it sits where the rover
  // saw it relative to itself
  map.grow_for_uncertainty(seen, kOrigin, 3.0);
  DOUBLES_EQUAL(0.0, map.growth_m(0), 0.0);
  // WHEN the position variance grows by 0.0016 m^2 along y and the heading's by 0.0009 rad^2
  const PoseUncertainty now{0.01, 0.0, 0.0116, 0.0013};
  map.grow_for_uncertainty(now, kOrigin, 3.0);
  // THEN it grows by 3 sqrt(0.0016 + 2^2 0.0009) = 0.2163 m, rounded up to 0.22 m: the heading
  // error since the sighting turns it about the rover
  DOUBLES_EQUAL(0.22, map.growth_m(0), 1e-12);
  // AND a designated rock beside it grows by the whole position uncertainty, 3 sqrt(0.0116)
  CHECK(map.add_commanded(make_cylinder(0.0, 3.0, 0.4), kOrigin) == MapStatus::kAdded);
  map.grow_for_uncertainty(now, kOrigin, 3.0);
  DOUBLES_EQUAL(0.33, map.growth_m(1), 1e-12);
  // AND when the rover sees the mapped rock again, the merged entry is placed from that sighting
  CHECK(map.add_mapped(make_cylinder(2.05, 0.0, 0.4), 30, kOrigin, now) == MapStatus::kMerged);
  map.grow_for_uncertainty(now, kOrigin, 3.0);
  LONGS_EQUAL(2, static_cast<long>(map.size()));
  for (std::size_t i = 0; i < map.size(); ++i) {
    DOUBLES_EQUAL(map.source(i) == ObstacleSource::kMapped ? 0.0 : 0.33, map.growth_m(i), 1e-12);
  }
}

TEST(ObstacleMap, ARockPlacedBeforeAFixGrowsByTheFixsCorrection) {
  // GIVEN a mapped rock 2 m away, placed while the pose was uncertain by sigma 0.2 m and 0.1 rad
  const PoseUncertainty seen{0.04, 0.0, 0.04, 0.01};
  CHECK(map.add_mapped(make_cylinder(2.0, 0.0, 0.4), 30, kOrigin, seen) == MapStatus::kAdded);
  // WHEN a fix has since made the pose surer (sigma 0.03 m, 0.01 rad)
  map.grow_for_uncertainty(PoseUncertainty{0.001, 0.0, 0.001, 0.0001}, kOrigin, 3.0);
  // THEN the rock, placed from the pose before the fix, may be off by the fix's correction,
  // whose covariance is the difference: 3 sqrt(0.039 + 2^2 0.0099) = 0.841 m, up to 0.85 m
  DOUBLES_EQUAL(0.85, map.growth_m(0), 1e-12);
  // AND a sighting after the fix places it anew: no growth
  CHECK(map.add_mapped(make_cylinder(2.02, 0.0, 0.4), 30, kOrigin,
                       PoseUncertainty{0.001, 0.0, 0.001, 0.0001}) == MapStatus::kMerged);
  map.grow_for_uncertainty(PoseUncertainty{0.001, 0.0, 0.001, 0.0001}, kOrigin, 3.0);
  DOUBLES_EQUAL(0.0, map.growth_m(0), 0.0);
  // WHEN the covariance is not finite THEN nothing grows (the sequencer stops on such a filter)
  map.grow_for_uncertainty(PoseUncertainty{HUGE_VAL, 0.0, 0.04, 0.01}, kOrigin, 3.0);
  DOUBLES_EQUAL(0.0, map.growth_m(0), 0.0);
  map.grow_for_uncertainty(PoseUncertainty{NAN, 0.0, 0.04, 0.01}, kOrigin, 3.0);
  DOUBLES_EQUAL(0.0, map.growth_m(0), 0.0);
}

TEST_GROUP(GroundFit){};

TEST(GroundFit, RecoversATiltedPlaneDespiteRocks) {
  // GIVEN a tilted ground and rocks standing on it (a tenth of the points)
  const Plane g{0.02, 0.04, -0.03};
  SyntheticRangeMap map;
  add_ground(&map, g, 0.5, 3.0, -1.5, 1.5, 0.05);
  add_rock(&map, g, 1.0, 1.4, -0.5, 0.1, 0.25, 0.02);
  // WHEN it is fitted with refits on points near the plane
  const GroundPlane p = fit_ground_plane(map, default_extractor_config().ground);
  // THEN the refits shed the rocks: the plane is the ground's
  CHECK(p.fitted);
  DOUBLES_EQUAL(g.z0, p.z0_m, 1e-4);
  DOUBLES_EQUAL(g.sx, p.dzdx, 1e-4);
  DOUBLES_EQUAL(g.sy, p.dzdy, 1e-4);
}

TEST(GroundFit, ABigRockThatHoldsMostOfThePointsDoesNotTiltTheGround) {
  // GIVEN flat ground out to 2 m and, 2 m ahead, the face of a rock 0.9 m across and 0.9 m high
  // with more points than the ground (as a Level-1 map of a big rock nearby has)
  const Plane flat{0.0, 0.0, 0.0};
  SyntheticRangeMap map;
  add_ground(&map, flat, 0.4, 2.0, -1.2, 1.2, 0.05);
  const std::size_t ground_points = map.points.size();
  add_mound_face(&map, flat, 2.45, 0.0, 0.45, 0.9, 0.015);
  CHECK(map.points.size() - ground_points > ground_points);
  // WHEN the ground is fitted
  const GroundPlane p = fit_ground_plane(map, default_extractor_config().ground);
  // THEN no ground point stands more than 3 cm off the plane (a fit over every point tilts up
  // toward the rock, and the ground in front of the rover then stands above it as obstacles)
  CHECK(p.fitted);
  double worst_m = 0.0;
  for (std::size_t i = 0; i < ground_points; ++i) {
    worst_m = std::fmax(worst_m, std::fabs(height_above_m(p, map.points[i])));
  }
  CHECK(worst_m < 0.03);
}

TEST(GroundFit, CollinearPointsGiveNoPlane) {
  SyntheticRangeMap map;
  for (int i = 0; i < 20; ++i) {
    map.points.emplace_back(0.5f + 0.1f * i, 0.0f, 0.0f);
  }
  CHECK_FALSE(fit_ground_plane(map, default_extractor_config().ground).fitted);
}

TEST_GROUP(ObstacleExtractor) {
  ObstacleExtractor extractor;
  ObstacleMap map;
  const Plane ground{0.0, 0.02, 0.01};
  void setup() override {
    events::log().clear();
    CHECK(extractor.configure(default_extractor_config()));
  }
};

TEST(ObstacleExtractor, RocksBecomeInflatedEllipsesInTheWorldFrame) {
  // GIVEN a range map with two rocks: one ahead-left, one ahead-right and elongated
  SyntheticRangeMap rm;
  add_ground(&rm, ground, 0.4, 4.0, -2.0, 2.0, 0.05);
  add_rock(&rm, ground, 1.5, 1.7, 0.4, 0.6, 0.15);
  add_rock(&rm, ground, 2.0, 2.2, -1.2, -0.4, 0.20);
  // AND the rover at (2, 1) facing +Y (rover x is world +Y, rover y is world -X)
  const geometry::Pose2 rover{2.0, 1.0, geometry::kPi / 2.0};
  const ExtractResult r = extractor.extract(rm, rover, &map);
  // THEN there are two ellipses, stored as mapped obstacles
  LONGS_EQUAL(2, r.clusters);
  LONGS_EQUAL(2, r.added);
  LONGS_EQUAL(2, static_cast<long>(map.size()));
  // AND each contains all of its rock's points (world frame) before the inflation...
  for (std::size_t i = 0; i < extractor.found(); ++i) {
    Obstacle core = extractor.found_at(i);
    core.a_m -= config::kRoverHalfWidthM;
    core.b_m -= config::kRoverHalfWidthM;
    int inside = 0;
    for (const Eigen::Vector3f& p : rm.points) {
      const double h = static_cast<double>(p.z()) - ground.at(p.x(), p.y());
      if (h < 0.1) {
        continue;
      }
      const geometry::Pose2 w = geometry::compose_pose(rover, {p.x(), p.y(), 0.0});
      inside += (normalized_radius_sq(core, w.x_m, w.y_m) <= 1.0 + 1e-6) ? 1 : 0;
    }
    // 36 points in the first rock (6 x 6), 6 x 21 in the second: each ellipse holds its own
    CHECK(inside == 36 || inside == 126);
  }
  // AND the elongated rock's ellipse is long along world X (rover y), near world (2.8, 3.1)
  const Obstacle& far = (extractor.found_at(0).a_m > extractor.found_at(1).a_m)
                            ? extractor.found_at(0)
                            : extractor.found_at(1);
  DOUBLES_EQUAL(2.8, far.x_m, 0.05);
  DOUBLES_EQUAL(3.1, far.y_m, 0.05);
  DOUBLES_EQUAL(0.0, std::sin(far.tilt_rad), 0.05);
  CHECK(far.a_m > far.b_m + 0.2);
  // AND its cluster's shape in the rover frame has the major axis across the heading (rover y)
  const std::size_t far_i = (extractor.found_at(0).a_m > extractor.found_at(1).a_m) ? 0U : 1U;
  DOUBLES_EQUAL(1.0, std::fabs(std::sin(extractor.found_shapes()[far_i].tilt_rad)), 0.01);
  DOUBLES_EQUAL(far.a_m - config::kRoverHalfWidthM, extractor.found_shapes()[far_i].a_m, 1e-9);
}

TEST(ObstacleExtractor, TheSameRockSeenTwiceIsOneObstacle) {
  // GIVEN a rock at world (3, 0) seen from (0, 0) facing +X and from (1, -1) facing 45 degrees
  const geometry::Pose2 first{0.0, 0.0, 0.0};
  const geometry::Pose2 second{1.0, -1.0, geometry::kPi / 4.0};
  for (const geometry::Pose2& rover : {first, second}) {
    SyntheticRangeMap rm;
    add_ground(&rm, ground, 0.4, 4.0, -2.0, 2.0, 0.05);
    for (double wx = 2.9; wx <= 3.1 + 1e-9; wx += 0.04) {
      for (double wy = -0.1; wy <= 0.1 + 1e-9; wy += 0.04) {
        const geometry::Pose2 local = geometry::relative_pose(rover, {wx, wy, 0.0});
        rm.points.emplace_back(local.x_m, local.y_m, ground.at(local.x_m, local.y_m) + 0.2);
      }
    }
    extractor.extract(rm, rover, &map);
  }
  // THEN the list holds one obstacle around it
  LONGS_EQUAL(1, static_cast<long>(map.size()));
  LONGS_EQUAL(1, map.merges());
  DOUBLES_EQUAL(3.0, map.at(0).x_m, 0.05);
  DOUBLES_EQUAL(0.0, map.at(0).y_m, 0.05);
}

TEST(ObstacleExtractor, SmallClustersAreNoise) {
  SyntheticRangeMap rm;
  add_ground(&rm, ground, 0.4, 4.0, -2.0, 2.0, 0.05);
  rm.points.emplace_back(1.0f, 0.0f, 0.5f);
  rm.points.emplace_back(1.02f, 0.0f, 0.5f);
  const ExtractResult r = extractor.extract(rm, kOrigin, &map);
  LONGS_EQUAL(2, r.obstacle_points);
  LONGS_EQUAL(0, r.clusters);
  LONGS_EQUAL(1, r.clusters_dropped);
  LONGS_EQUAL(0, static_cast<long>(map.size()));
}

TEST(ObstacleExtractor, OversizedMapsAreTruncatedWithAnEvent) {
  SyntheticRangeMap rm;
  add_ground(&rm, ground, 0.4, 4.0, -2.0, 2.0, 0.02);  // 181 x 201 = 36,381 points
  const ExtractResult r = extractor.extract(rm, kOrigin, &map);
  LONGS_EQUAL(config::kRangeMapCapacityPoints, r.points_read);
  LONGS_EQUAL(1, static_cast<long>(events::log().count_of(kEventRangeMapTruncated)));
  LONGS_EQUAL(0, r.obstacle_points);
}

TEST(ObstacleExtractor, PointsOffTheGridAreCountedNotClustered) {
  SyntheticRangeMap rm;
  add_ground(&rm, ground, 0.4, 3.0, -2.0, 2.0, 0.05);
  add_rock(&rm, ground, 1.0, 1.2, 5.5, 5.7, 0.3);  // 5.5 m to the left: beyond the grid
  const ExtractResult r = extractor.extract(rm, kOrigin, &map);
  CHECK(r.off_grid_points > 0U);
  LONGS_EQUAL(0, r.clusters);
}
