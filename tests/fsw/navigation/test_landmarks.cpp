// The project headers come first: CppUTest's leak-detector macros must not see the standard ones.
#include "fsw/navigation/landmarks.hpp"

#include <cmath>

#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::navigation;

namespace {

const geometry::Pose2 kOrigin{0.0, 0.0, 0.0};

// The cluster a rover at `truth` sees of `rock`: its centroid on the near face, pulled toward the
// rover by the configured shift, the rock's size.
planning::ClusterShape cluster_of(const Landmark& rock, const geometry::Pose2& truth) {
  const geometry::Pose2 p =
      geometry::relative_pose(truth, geometry::Pose2{rock.x_m, rock.y_m, 0.0});
  const double range_m = std::hypot(p.x_m, p.y_m);
  const double pull = (range_m - config::kLandmarkCentroidShift * rock.radius_m) / range_m;
  return planning::ClusterShape{pull * p.x_m, pull * p.y_m, rock.radius_m, 0.8 * rock.radius_m,
                                100U};
}

}  // namespace

TEST_GROUP(Landmarks){};

TEST(Landmarks, DefaultsAreValidAndBadValuesAreRefused) {
  LandmarkConfig c = default_landmark_config();
  CHECK(landmark_config_valid(c));
  c.sigma_m = 0.0;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.match_m = std::nan("");
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.min_sightings = 0;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.centroid_shift = -0.1;
  CHECK_FALSE(landmark_config_valid(c));
}

TEST(Landmarks, AClusterWhereARockIsExpectedSightsIt) {
  // GIVEN two rocks, a rover on its estimate, seeing the first one 2 m ahead
  const Landmark rocks[] = {{2.0, 0.0, 0.3}, {1.0, 2.0, 0.25}};
  const planning::ClusterShape clusters[] = {cluster_of(rocks[0], kOrigin)};
  LandmarkAssociation out[config::kMaxClustersPerMap];
  // WHEN it is associated
  const AssociationResult r =
      associate_landmarks(clusters, 1, rocks, 2, kOrigin, default_landmark_config(), out);
  // THEN it sights rock 0, moved from the near face back to the rock's centre
  LONGS_EQUAL(1, r.sightings);
  LONGS_EQUAL(0, out[0].landmark);
  DOUBLES_EQUAL(2.0, out[0].seen_x_m, 1e-9);
  DOUBLES_EQUAL(0.0, out[0].seen_y_m, 1e-9);
}

TEST(Landmarks, ClustersOfTheWrongSizeOrTooFarAreNoSightings) {
  const Landmark rocks[] = {{2.0, 0.0, 0.3}, {3.5, 1.0, 0.3}};
  planning::ClusterShape small = cluster_of(rocks[0], kOrigin);
  small.a_m = 0.1;  // under half the radius
  planning::ClusterShape large = cluster_of(rocks[0], kOrigin);
  large.a_m = 0.8;  // over twice the radius and 0.1 m
  const planning::ClusterShape far = cluster_of(rocks[1], kOrigin);  // beyond 3 m
  const planning::ClusterShape clusters[] = {small, large, far};
  LandmarkAssociation out[config::kMaxClustersPerMap];
  const AssociationResult r =
      associate_landmarks(clusters, 3, rocks, 2, kOrigin, default_landmark_config(), out);
  LONGS_EQUAL(0, r.sightings);
  LONGS_EQUAL(0, r.candidates);
}

TEST(Landmarks, AClusterBetweenTwoRocksIsAmbiguous) {
  // GIVEN two rocks 0.4 m apart and a cluster half way
  const Landmark rocks[] = {{2.0, 0.2, 0.25}, {2.0, -0.2, 0.25}};
  planning::ClusterShape between = cluster_of(Landmark{2.0, 0.0, 0.25}, kOrigin);
  LandmarkAssociation out[config::kMaxClustersPerMap];
  const AssociationResult r =
      associate_landmarks(&between, 1, rocks, 2, kOrigin, default_landmark_config(), out);
  // THEN it sights neither
  LONGS_EQUAL(0, r.sightings);
}

TEST(Landmarks, ARockClaimedByTwoClustersIsSightedByNeither) {
  const Landmark rocks[] = {{2.0, 0.0, 0.3}};
  planning::ClusterShape a = cluster_of(rocks[0], kOrigin);
  planning::ClusterShape b = a;
  b.y_m += 0.15;
  const planning::ClusterShape clusters[] = {a, b};
  LandmarkAssociation out[config::kMaxClustersPerMap];
  const AssociationResult r =
      associate_landmarks(clusters, 2, rocks, 1, kOrigin, default_landmark_config(), out);
  LONGS_EQUAL(0, r.sightings);
  LONGS_EQUAL(2, r.candidates);
  LONGS_EQUAL(2, r.duplicated);
}

TEST(Landmarks, AWrongAssociationAfterHeadingDriftIsCaughtByTheRocksSpacing) {
  // GIVEN a rover at the origin whose filter believes it heads 0.15 rad further left. Rock B, 3 m
  // ahead, then appears where the filter expects rock C, which the rover does not see (C is B
  // turned by the heading error about the rover); rocks A and D, nearer, are sighted rightly.
  const double drift_rad = 0.15;
  const Landmark a{1.0, -0.8, 0.25};
  const Landmark b{2.9, 0.0, 0.3};
  const Landmark c{2.9 * std::cos(drift_rad), 2.9 * std::sin(drift_rad), 0.3};
  const Landmark d{1.2, 0.9, 0.25};
  const Landmark rocks[] = {a, b, c, d};
  const geometry::Pose2 believed{0.0, 0.0, drift_rad};
  const planning::ClusterShape clusters[] = {cluster_of(a, kOrigin), cluster_of(b, kOrigin),
                                             cluster_of(d, kOrigin)};
  LandmarkAssociation out[config::kMaxClustersPerMap];
  const LandmarkConfig config = default_landmark_config();
  const AssociationResult r = associate_landmarks(clusters, 3, rocks, 4, believed, config, out);
  // THEN all three clusters matched a rock at first (B's cluster matched C) ...
  LONGS_EQUAL(3, r.candidates);
  // ... and the one whose spacing to the others does not fit its rock's is dropped
  LONGS_EQUAL(1, r.inconsistent);
  LONGS_EQUAL(2, r.sightings);
  LONGS_EQUAL(0, out[0].landmark);
  LONGS_EQUAL(3, out[1].landmark);
  // AND without the pairwise check (an unbounded tolerance) C would have been sighted
  LandmarkConfig lax = config;
  lax.pair_tolerance_m = 1e9;
  LONGS_EQUAL(3, associate_landmarks(clusters, 3, rocks, 4, believed, lax, out).sightings);
  LONGS_EQUAL(2, out[1].landmark);
}

TEST(Landmarks, TwoSightingsThatDisagreeAreBothDropped) {
  // GIVEN two clusters whose spacing is 0.5 m off their rocks' (one of them is wrong, but which?)
  const Landmark rocks[] = {{2.0, -0.5, 0.3}, {2.0, 0.5, 0.3}};
  planning::ClusterShape second = cluster_of(rocks[1], kOrigin);
  second.y_m += 0.45;
  const planning::ClusterShape clusters[] = {cluster_of(rocks[0], kOrigin), second};
  LandmarkAssociation out[config::kMaxClustersPerMap];
  const AssociationResult r =
      associate_landmarks(clusters, 2, rocks, 2, kOrigin, default_landmark_config(), out);
  LONGS_EQUAL(2, r.candidates);
  LONGS_EQUAL(0, r.sightings);
}
