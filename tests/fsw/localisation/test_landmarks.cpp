// The project headers come first: CppUTest's leak-detector macros must not see the standard ones.
#include "fsw/localisation/landmarks.hpp"

#include <cmath>

#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::localisation;

namespace {

const geometry::Pose2 kOrigin{0.0, 0.0, 0.0};
// A filter sure of its pose: the gate is the sighting's sigma alone.
const estimation::Matrix3 kSure = estimation::Matrix3::Zero();

estimation::Matrix3 covariance(double sigma_xy_m, double sigma_theta_rad) {
  estimation::Matrix3 p = estimation::Matrix3::Zero();
  p(0, 0) = p(1, 1) = sigma_xy_m * sigma_xy_m;
  p(2, 2) = sigma_theta_rad * sigma_theta_rad;
  return p;
}

// The cluster a rover at `truth` sees of `rock`: its centroid on the near face, pulled toward the
// rover by the configured shift, the rock's size.
planning::ClusterShape cluster_of(const Landmark& rock, const geometry::Pose2& truth) {
  const geometry::Pose2 p =
      geometry::relative_pose(truth, geometry::Pose2{rock.x_m, rock.y_m, 0.0});
  const double range_m = std::hypot(p.x_m, p.y_m);
  const double pull = (range_m - config::kLandmarkCentroidShift * rock.radius_m) / range_m;
  return planning::ClusterShape{pull * p.x_m,        pull * p.y_m, rock.radius_m,
                                0.8 * rock.radius_m, 100U,         0.0};
}

// The designated row of the bench's obstructed trial: seven 0.2 m rocks along X = 4.5 m.
const LineLandmark kRow{4.5, 1.35, 4.5, 3.15, 0.2};

// The cluster a rover at `truth` sees of a north-south row at X = row_x_m whose visible part is
// centred at Y = centre_y_m: its centroid on the near face (pulled toward the rover by the
// configured shift), the major axis along the row.
planning::ClusterShape row_cluster(double row_x_m, double centre_y_m, double a_m,
                                   const geometry::Pose2& truth) {
  const double near_x_m =
      row_x_m + (truth.x_m < row_x_m ? -1.0 : 1.0) * config::kLandmarkCentroidShift * kRow.radius_m;
  const geometry::Pose2 p =
      geometry::relative_pose(truth, geometry::Pose2{near_x_m, centre_y_m, 0.0});
  double tilt_rad = geometry::wrap_angle_rad(0.5 * geometry::kPi - truth.theta_rad);
  if (tilt_rad > 0.5 * geometry::kPi) {
    tilt_rad -= geometry::kPi;
  } else if (tilt_rad <= -0.5 * geometry::kPi) {
    tilt_rad += geometry::kPi;
  }
  return planning::ClusterShape{p.x_m, p.y_m, a_m, 0.15, 500U, tilt_rad};
}

}  // namespace

TEST_GROUP(Landmarks){};

TEST(Landmarks, ARowSeenAsOneClusterGivesAPointOnIt) {
  // GIVEN a rover 1.5 m west of the row, heading 0.2 rad north of east, whose filter is 0.1 m
  // and 0.05 rad off and knows it is unsure; it sees the row's middle 1.8 m as one cluster
  const geometry::Pose2 truth{3.0, 2.0, 0.2};
  const geometry::Pose2 believed{2.9, 2.1, 0.25};
  const planning::ClusterShape cluster = row_cluster(4.5, 2.25, 0.9, truth);
  LineAssociation out[config::kMaxLineLandmarks];
  // WHEN it is associated
  const LineAssociationResult r = associate_lines(
      &cluster, 1, &kRow, 1, believed, covariance(0.2, 0.1), default_landmark_config(), out);
  // THEN it is a sighting of the row: the normal points east (world), and the point seen, moved
  // from the near face to the centre line, lies on the row when placed with the true pose
  LONGS_EQUAL(1, r.sightings);
  LONGS_EQUAL(0, out[0].line);
  DOUBLES_EQUAL(0.0, out[0].sighting.normal_rad, 1e-12);
  DOUBLES_EQUAL(4.5, out[0].sighting.distance_m, 1e-12);
  const geometry::Pose2 seen = geometry::compose_pose(
      truth, geometry::Pose2{out[0].sighting.seen_x_m, out[0].sighting.seen_y_m, 0.0});
  DOUBLES_EQUAL(4.5, seen.x_m, 1e-3);
  DOUBLES_EQUAL(2.25, seen.y_m, 0.01);
  // AND it is about 0.1 m from the row as the filter expects it (the filter is 0.1 m west, and
  // its 0.05 rad heading error moves a point 0.25 m along the row 1 cm more)
  DOUBLES_EQUAL(0.1, out[0].offset_m, 0.02);
  // AND from the east side, heading west, the normal is taken on that side
  const geometry::Pose2 east{6.0, 2.0, geometry::kPi};
  const planning::ClusterShape back = row_cluster(4.5, 2.25, 0.9, east);
  LONGS_EQUAL(1, associate_lines(&back, 1, &kRow, 1, east, covariance(0.05, 0.02),
                                 default_landmark_config(), out)
                     .sightings);
  DOUBLES_EQUAL(geometry::kPi, std::fabs(out[0].sighting.normal_rad), 1e-12);
  DOUBLES_EQUAL(-4.5, out[0].sighting.distance_m, 1e-12);
  DOUBLES_EQUAL(0.0, out[0].offset_m, 1e-9);
}

TEST(Landmarks, OnlyARowShapedClusterOnTheRowSightsIt) {
  const geometry::Pose2 truth{3.0, 2.0, 0.0};
  const estimation::Matrix3 unsure = covariance(0.2, 0.1);
  const LandmarkConfig config = default_landmark_config();
  LineAssociation out[config::kMaxLineLandmarks];
  // GIVEN clusters on the row's line: longer than the row (a wall), a blob (aspect 2), a short
  // one (semi-major 0.3 m), and a row-shaped one 1.6 m beyond the row's north end
  planning::ClusterShape wall = row_cluster(4.5, 2.25, 3.0, truth);
  planning::ClusterShape blob = row_cluster(4.5, 2.25, 0.6, truth);
  blob.b_m = 0.3;
  const planning::ClusterShape short_one = row_cluster(4.5, 2.25, 0.3, truth);
  const planning::ClusterShape beyond = row_cluster(4.5, 3.15 + 1.6, 0.9, truth);
  // AND one on the row but across it (its axis 0.5 rad off the row's), and the row seen at the
  // view's edge (55 degrees off the heading)
  planning::ClusterShape across = row_cluster(4.5, 2.25, 0.6, truth);
  across.tilt_rad -= 0.5;
  const geometry::Pose2 turned{3.0, 2.0, -0.96};
  const planning::ClusterShape edge = row_cluster(4.5, 2.25, 0.6, turned);
  CHECK(std::atan2(edge.y_m, edge.x_m) > config::kLandmarkMaxBearingRad);
  CHECK_EQUAL(0U, associate_lines(&edge, 1, &kRow, 1, turned, unsure, config, out).sightings);
  // THEN none of them sights it, and the row itself does
  for (const planning::ClusterShape& k : {wall, blob, short_one, beyond, across}) {
    LONGS_EQUAL(0, associate_lines(&k, 1, &kRow, 1, truth, unsure, config, out).sightings);
  }
  const planning::ClusterShape row = row_cluster(4.5, 3.0, 0.6, truth);
  LONGS_EQUAL(1, associate_lines(&row, 1, &kRow, 1, truth, unsure, config, out).sightings);
  // AND of two clusters on the row the longer one is the sighting
  const planning::ClusterShape two[] = {row_cluster(4.5, 1.6, 0.5, truth),
                                        row_cluster(4.5, 2.6, 0.7, truth)};
  LONGS_EQUAL(1, associate_lines(two, 2, &kRow, 1, truth, unsure, config, out).sightings);
  LONGS_EQUAL(2, associate_lines(two, 2, &kRow, 1, truth, unsure, config, out).candidates);
}

TEST(Landmarks, ARowFarFromWhereExpectedIsNoSighting) {
  // GIVEN a rover 1.5 m west of the row whose filter places it 0.6 m farther west, unsure
  // enough (0.35 m) for its gate to pass that
  const geometry::Pose2 truth{3.0, 2.0, 0.0};
  const planning::ClusterShape cluster = row_cluster(4.5, 2.25, 0.9, truth);
  const estimation::Matrix3 unsure = covariance(0.35, 0.1);
  LineAssociation out[config::kMaxLineLandmarks];
  const LandmarkConfig config = default_landmark_config();
  // THEN 0.6 m is more than 0.3 m plus 0.1 m per metre of range: no sighting (as for a lone rock)
  LONGS_EQUAL(
      0, associate_lines(&cluster, 1, &kRow, 1, geometry::Pose2{2.4, 2.0, 0.0}, unsure, config, out)
             .sightings);
  // AND 0.3 m off it is one
  LONGS_EQUAL(
      1, associate_lines(&cluster, 1, &kRow, 1, geometry::Pose2{2.7, 2.0, 0.0}, unsure, config, out)
             .sightings);
  // AND a sure filter's gate refuses even that
  LONGS_EQUAL(0, associate_lines(&cluster, 1, &kRow, 1, geometry::Pose2{2.7, 2.0, 0.0},
                                 covariance(0.02, 0.01), config, out)
                     .sightings);
}

TEST(Landmarks, BadRowsAreRefused) {
  CHECK(line_landmark_valid(kRow));
  CHECK_FALSE(line_landmark_valid(LineLandmark{4.5, 1.0, 4.5, 1.0, 0.2}));
  CHECK(line_landmark_valid(LineLandmark{9.1, 0.0, 9.1, 4.5, 0.0}));  // a wall's face
  CHECK_FALSE(line_landmark_valid(LineLandmark{4.5, 1.0, 4.5, 3.0, -0.01}));
  CHECK_FALSE(line_landmark_valid(LineLandmark{NAN, 1.0, 4.5, 3.0, 0.2}));
  LandmarkConfig c = default_landmark_config();
  c.line_min_aspect = 0.5;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.line_max_skew_rad = 0.0;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.line_gate_chi2 = -1.0;
  CHECK_FALSE(landmark_config_valid(c));
}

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
  c = default_landmark_config();
  c.min_fix_radius_m = -0.1;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lone_match_m = 0.0;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lone_view_rad = 0.0;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lone_view_rad = 4.0;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lone_match_rad = -0.1;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.max_bearing_rad = 4.0;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.min_size_radii = 2.5;  // above max_size_radii
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lost_max_skew_rad = 0.8;  // a wall could be taken for one across it
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lost_min_aspect = 0.5;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lost_sigma_m = -1.0;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lost_sigma_m = config::kLostSigmaMaxM * 1.01;  // its square could overflow the covariance
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lost_sigma_rad = 0.0;  // a lost filter that does not widen its heading gates the wall out
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lost_min_semi_axis_m = 0.0;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lost_min_aspect = NAN;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lost_max_semi_minor_m = 0.0;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lost_max_offset_m = 0.0;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lost_ambiguity_m = -0.1;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.wall_heading_sigma_rad = 0.0;
  CHECK_FALSE(landmark_config_valid(c));
  c = default_landmark_config();
  c.lost_agreement_rad = 0.0;
  CHECK_FALSE(landmark_config_valid(c));
}

TEST(Landmarks, AClusterWhereARockIsExpectedSightsIt) {
  // GIVEN two rocks, a rover on its estimate, seeing the first one 2 m ahead
  const Landmark rocks[] = {{2.0, 0.0, 0.3}, {1.0, 2.0, 0.25}};
  const planning::ClusterShape clusters[] = {cluster_of(rocks[0], kOrigin)};
  LandmarkAssociation out[config::kMaxClustersPerMap];
  // WHEN it is associated
  const AssociationResult r =
      associate_landmarks(clusters, 1, rocks, 2, kOrigin, kSure, default_landmark_config(), out);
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
      associate_landmarks(clusters, 3, rocks, 2, kOrigin, kSure, default_landmark_config(), out);
  LONGS_EQUAL(0, r.sightings);
  LONGS_EQUAL(0, r.candidates);
}

TEST(Landmarks, AClusterBetweenTwoRocksIsAmbiguous) {
  // GIVEN two rocks 0.4 m apart and a cluster half way
  const Landmark rocks[] = {{2.0, 0.2, 0.25}, {2.0, -0.2, 0.25}};
  planning::ClusterShape between = cluster_of(Landmark{2.0, 0.0, 0.25}, kOrigin);
  LandmarkAssociation out[config::kMaxClustersPerMap];
  const AssociationResult r =
      associate_landmarks(&between, 1, rocks, 2, kOrigin, kSure, default_landmark_config(), out);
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
      associate_landmarks(clusters, 2, rocks, 1, kOrigin, kSure, default_landmark_config(), out);
  LONGS_EQUAL(0, r.sightings);
  LONGS_EQUAL(2, r.candidates);
  LONGS_EQUAL(2, r.duplicated);
}

TEST(Landmarks, AnotherRockTakenForADesignatedOneIsCaughtByTheRocksSpacing) {
  // GIVEN designated rocks A, C and D, and a filter unsure of its position by 10 cm. The rover
  // sees A, D and a rock X that nobody designated, 0.25 m from where C should be (C itself is
  // hidden): X passes C's gate, and no other rock's.
  const Landmark a{1.0, -0.8, 0.25};
  const Landmark c{1.8, 0.3, 0.3};
  const Landmark d{1.2, 0.9, 0.25};
  const Landmark x{1.8, 0.05, 0.3};
  const Landmark rocks[] = {a, c, d};
  const planning::ClusterShape clusters[] = {cluster_of(a, kOrigin), cluster_of(x, kOrigin),
                                             cluster_of(d, kOrigin)};
  LandmarkAssociation out[config::kMaxClustersPerMap];
  const LandmarkConfig config = default_landmark_config();
  const estimation::Matrix3 p = covariance(0.1, 0.01);
  const AssociationResult r = associate_landmarks(clusters, 3, rocks, 3, kOrigin, p, config, out);
  // THEN all three clusters matched a rock at first ...
  LONGS_EQUAL(3, r.candidates);
  // ... and X, whose distances to A and D do not fit C's, is dropped
  LONGS_EQUAL(1, r.inconsistent);
  LONGS_EQUAL(2, r.sightings);
  LONGS_EQUAL(0, out[0].landmark);
  LONGS_EQUAL(2, out[1].landmark);
  // AND without the pairwise check (an unbounded tolerance) X would have been taken for C
  LandmarkConfig lax = config;
  lax.pair_tolerance_m = 1e9;
  LONGS_EQUAL(3, associate_landmarks(clusters, 3, rocks, 3, kOrigin, p, lax, out).sightings);
  LONGS_EQUAL(1, out[1].landmark);
}

TEST(Landmarks, TwoSightingsThatDisagreeAreBothDropped) {
  // GIVEN two clusters whose spacing is 0.5 m off their rocks' (one of them is wrong, but which?)
  const Landmark rocks[] = {{1.6, -0.5, 0.3}, {1.6, 0.5, 0.3}};
  planning::ClusterShape second = cluster_of(rocks[1], kOrigin);
  second.y_m += 0.45;
  const planning::ClusterShape clusters[] = {cluster_of(rocks[0], kOrigin), second};
  LandmarkAssociation out[config::kMaxClustersPerMap];
  const AssociationResult r = associate_landmarks(
      clusters, 2, rocks, 2, kOrigin, covariance(0.2, 0.0), default_landmark_config(), out);
  LONGS_EQUAL(2, r.candidates);
  LONGS_EQUAL(0, r.sightings);
}

TEST(Landmarks, TheSearchWidensWithTheFiltersUncertainty) {
  // GIVEN a rover whose filter believes it heads 0.25 rad too far right, seeing a rock 1.8 m
  // ahead, which it expects 0.45 m to the left of where it sees it
  const Landmark rocks[] = {{1.8, 0.0, 0.3}};
  const geometry::Pose2 believed{0.0, 0.0, -0.25};
  const planning::ClusterShape cluster = cluster_of(rocks[0], kOrigin);
  LandmarkAssociation out[config::kMaxClustersPerMap];
  const LandmarkConfig config = default_landmark_config();
  // WHEN the filter is sure of its heading (0.02 rad)  THEN the cluster is no sighting
  LONGS_EQUAL(
      0, associate_landmarks(&cluster, 1, rocks, 1, believed, covariance(0.02, 0.02), config, out)
             .sightings);
  // WHEN it knows it is unsure (0.15 rad)  THEN it sights the rock
  LONGS_EQUAL(
      1, associate_landmarks(&cluster, 1, rocks, 1, believed, covariance(0.02, 0.15), config, out)
             .sightings);
  // AND never beyond match_m, however unsure
  LandmarkConfig tight = config;
  tight.match_m = 0.3;
  LONGS_EQUAL(
      0, associate_landmarks(&cluster, 1, rocks, 1, believed, covariance(0.02, 0.15), tight, out)
             .sightings);
}

TEST(Landmarks, ALoneSightingFarFromWhereExpectedNeedsASecondThatAgrees) {
  // GIVEN a filter that believes itself 0.5 m north of the truth and knows it is unsure (0.35 m),
  // and two rocks 1.5 m ahead of the true rover, 1.8 m apart
  const Landmark rocks[] = {{1.5, -0.9, 0.3}, {1.5, 0.9, 0.3}};
  const geometry::Pose2 believed{0.0, 0.5, 0.0};
  const estimation::Matrix3 unsure = covariance(0.35, 0.05);
  const planning::ClusterShape clusters[] = {cluster_of(rocks[0], kOrigin),
                                             cluster_of(rocks[1], kOrigin)};
  LandmarkAssociation out[config::kMaxClustersPerMap];
  const LandmarkConfig config = default_landmark_config();
  // WHEN it sees one rock  THEN the sighting is 0.5 m from where expected, more than 0.3 m plus
  // 0.1 m per metre of its 1.75 m range: it is in the gate, but alone it does not stand
  AssociationResult r = associate_landmarks(clusters, 1, rocks, 2, believed, unsure, config, out);
  LONGS_EQUAL(1, r.candidates);
  LONGS_EQUAL(1, r.lone_far);
  LONGS_EQUAL(0, r.sightings);
  // WHEN it sees both  THEN their spacing fits the rocks', and both are sightings
  r = associate_landmarks(clusters, 2, rocks, 2, believed, unsure, config, out);
  LONGS_EQUAL(0, r.lone_far);
  LONGS_EQUAL(2, r.sightings);
  DOUBLES_EQUAL(0.5, out[0].offset_m, 1e-6);
  // AND a lone sighting near where expected stands: the same rock from a filter 0.2 m off
  r = associate_landmarks(clusters, 1, rocks, 2, geometry::Pose2{0.0, 0.2, 0.0}, unsure, config,
                          out);
  LONGS_EQUAL(1, r.sightings);
}

TEST(Landmarks, ALoneSightingOfARockExpectedOutOfViewDoesNotStand) {
  // GIVEN (obstructed seed 5, iteration 101) an unsure filter that expects a 0.33 m rock 70
  // degrees to the right of its heading, behind the edge of the cameras' view, and a cluster of
  // the rock's size 46 degrees to the right, 0.37 m from where it expects the rock (something
  // else: the true rover had the rock behind it)
  const Landmark rocks[] = {{0.30, -0.84, 0.33}};
  const planning::ClusterShape cluster = cluster_of(Landmark{0.56, -0.58, 0.33}, kOrigin);
  const estimation::Matrix3 unsure = covariance(0.3, 0.15);
  LandmarkAssociation out[config::kMaxClustersPerMap];
  LandmarkConfig config = default_landmark_config();
  // WHEN it is the map's only sighting
  AssociationResult r = associate_landmarks(&cluster, 1, rocks, 1, kOrigin, unsure, config, out);
  // THEN it is near enough to where expected, but the rock is not expected in view: no sighting
  LONGS_EQUAL(1, r.candidates);
  LONGS_EQUAL(0, r.lone_far);
  LONGS_EQUAL(1, r.lone_unseen);
  LONGS_EQUAL(0, r.sightings);
  // AND it is the view rule that drops it: with the view opened to the whole circle it stands
  config.lone_view_rad = geometry::kPi;
  r = associate_landmarks(&cluster, 1, rocks, 1, kOrigin, unsure, config, out);
  LONGS_EQUAL(0, r.lone_unseen);
  LONGS_EQUAL(1, r.sightings);
  DOUBLES_EQUAL(std::atan2(-0.84, 0.30), out[0].expected_bearing_rad, 1e-9);
}

TEST(Landmarks, AnUncertainFilterFindsTwoRocksInItsGateAmbiguous) {
  // GIVEN two rocks 1.8 m away, 0.4 rad apart, a cluster on one of them
  const Landmark rocks[] = {{1.8, 0.0, 0.3}, {1.8 * std::cos(0.4), 1.8 * std::sin(0.4), 0.3}};
  const planning::ClusterShape cluster = cluster_of(rocks[0], kOrigin);
  LandmarkAssociation out[config::kMaxClustersPerMap];
  const LandmarkConfig config = default_landmark_config();
  // THEN a sure filter sights the rock, an unsure one (both rocks in its gate) neither
  LONGS_EQUAL(
      1, associate_landmarks(&cluster, 1, rocks, 2, kOrigin, covariance(0.02, 0.02), config, out)
             .sightings);
  LONGS_EQUAL(
      0, associate_landmarks(&cluster, 1, rocks, 2, kOrigin, covariance(0.02, 0.3), config, out)
             .sightings);
}

TEST(Landmarks, ClustersAtTheEdgeOfTheViewAreNoSightings) {
  // GIVEN a rock 1.5 m away, 1 rad off the heading (the view's edge cuts it)
  const Landmark rocks[] = {{1.5 * std::cos(1.0), 1.5 * std::sin(1.0), 0.3}};
  const planning::ClusterShape cluster = cluster_of(rocks[0], kOrigin);
  LandmarkAssociation out[config::kMaxClustersPerMap];
  LONGS_EQUAL(
      0, associate_landmarks(&cluster, 1, rocks, 1, kOrigin, kSure, default_landmark_config(), out)
             .sightings);
}

TEST(Landmarks, SightingsFartherThanTheSigmaRangeAreTrustedLess) {
  const LandmarkConfig c = default_landmark_config();
  DOUBLES_EQUAL(c.sigma_m, sighting_sigma_m(c, 0.5), 1e-15);
  DOUBLES_EQUAL(c.sigma_m, sighting_sigma_m(c, c.sigma_range_m), 1e-15);
  DOUBLES_EQUAL(4.0 * c.sigma_m, sighting_sigma_m(c, 2.0 * c.sigma_range_m), 1e-15);
}

namespace {

// The pit's walls as line landmarks (faces, radius 0): south, north, west, east.
const LineLandmark kWalls[4] = {{0.0, 0.0, 9.1, 0.0, 0.0},
                                {0.0, 4.5, 9.1, 4.5, 0.0},
                                {0.0, 0.0, 0.0, 4.5, 0.0},
                                {9.1, 0.0, 9.1, 4.5, 0.0}};

// The cluster a rover at `truth` sees of the south wall (Y = 0) around X = centre_x_m: its
// centroid on the face, the major axis along the wall.
planning::ClusterShape south_wall_cluster(double centre_x_m, double a_m, double b_m,
                                          const geometry::Pose2& truth) {
  const geometry::Pose2 p = geometry::relative_pose(truth, geometry::Pose2{centre_x_m, 0.0, 0.0});
  return planning::ClusterShape{p.x_m, p.y_m, a_m, b_m, 800U, -truth.theta_rad};
}

// A rover driving along the south wall 0.6 m from it, heading 0.3 rad toward it, whose filter
// believes itself 0.5 m farther north and 0.4 rad to the left, sure of itself (unobstructed seed
// 9 at about iteration 33 of the bench). The filter places the wall's point 1.17 m from the
// south wall and 3.33 m from the north one.
const geometry::Pose2 kAlongTheWall{5.0, 0.6, -0.3};
const geometry::Pose2 kLostBelief{5.0, 1.1, 0.1};

}  // namespace

TEST(Landmarks, ALostFilterFindsTheWallItsAssociationRefuses) {
  const planning::ClusterShape wall = south_wall_cluster(6.6, 1.5, 0.2, kAlongTheWall);
  const estimation::Matrix3 sure = covariance(0.2, 0.08);
  const LandmarkConfig c = default_landmark_config();
  // GIVEN the wall's cluster, which the association does not take for a wall
  LineAssociation out[config::kMaxLineLandmarks];
  LONGS_EQUAL(0, associate_lines(&wall, 1, kWalls, 4, kLostBelief, sure, c, out).sightings);
  // WHEN the lost filter looks for a wall in it
  const LostWall lost = find_lost_wall(&wall, 1, kWalls, 4, kLostBelief, sure, c);
  // THEN it is the south wall: its normal points south from the rover, and the point seen lies
  // on the wall when placed with the true pose
  CHECK(lost.found);
  LONGS_EQUAL(0, lost.line);
  DOUBLES_EQUAL(-0.5 * geometry::kPi, lost.point.normal_rad, 1e-12);
  DOUBLES_EQUAL(0.0, lost.point.distance_m, 1e-12);
  const geometry::Pose2 seen = geometry::compose_pose(
      kAlongTheWall, geometry::Pose2{lost.point.seen_x_m, lost.point.seen_y_m, 0.0});
  DOUBLES_EQUAL(0.0, seen.y_m, 1e-9);
  // AND the heading is the true one: the wall's direction less the cluster's tilt
  DOUBLES_EQUAL(kAlongTheWall.theta_rad, lost.heading.heading_rad, 1e-12);
  DOUBLES_EQUAL(config::kWallHeadingSigmaRad, lost.heading.sigma_rad, 0.0);
  // AND the filter places the wall's point far from the wall (its 0.5 m and 0.4 rad)
  DOUBLES_EQUAL(1.17, lost.offset_m, 0.01);
  // AND placed 1.5 m from the south wall it is 3.0 m from the north one, less than 2 m farther:
  // which wall it is cannot be told
  CHECK_FALSE(find_lost_wall(&wall, 1, kWalls, 4, geometry::Pose2{5.0, 1.43, 0.1}, sure, c).found);
}

TEST(Landmarks, AFilterThatExpectsTheWallThereIsNotLost) {
  const planning::ClusterShape wall = south_wall_cluster(6.6, 1.5, 0.2, kAlongTheWall);
  // GIVEN a filter 5 cm and 0.02 rad off  THEN the wall is where it expects it: no relocalisation
  const geometry::Pose2 near{5.0, 0.65, -0.28};
  CHECK_FALSE(
      find_lost_wall(&wall, 1, kWalls, 4, near, covariance(0.05, 0.02), default_landmark_config())
          .found);
}

TEST(Landmarks, OnlyALongStraightClusterAlongOneWallShowsAFilterLost) {
  const estimation::Matrix3 sure = covariance(0.2, 0.08);
  const LandmarkConfig c = default_landmark_config();
  // GIVEN clusters too short, or too wide for their length  THEN no wall
  const planning::ClusterShape short_one = south_wall_cluster(6.0, 0.8, 0.1, kAlongTheWall);
  CHECK_FALSE(find_lost_wall(&short_one, 1, kWalls, 4, kLostBelief, sure, c).found);
  const planning::ClusterShape blob = south_wall_cluster(6.6, 1.5, 0.4, kAlongTheWall);
  CHECK_FALSE(find_lost_wall(&blob, 1, kWalls, 4, kLostBelief, sure, c).found);
  // AND a long cluster 4.3 times longer than wide but 0.7 m wide, as rocks by a wall seen with it
  // make (unobstructed seed 38), while one 4.4 times longer than 0.45 m is the wall (seed 9's
  // were 4.0-5.5 times longer than wide)
  const planning::ClusterShape wide = south_wall_cluster(6.6, 3.0, 0.7, kAlongTheWall);
  CHECK_FALSE(find_lost_wall(&wide, 1, kWalls, 4, kLostBelief, sure, c).found);
  const planning::ClusterShape thin = south_wall_cluster(6.6, 2.0, 0.45, kAlongTheWall);
  CHECK(find_lost_wall(&thin, 1, kWalls, 4, kLostBelief, sure, c).found);
  // AND a cluster turned 0.8 rad off every wall's direction (as the filter sees it)
  planning::ClusterShape across = south_wall_cluster(6.6, 1.5, 0.2, kAlongTheWall);
  across.tilt_rad += 0.8 - 0.4;  // the filter's 0.4 rad error plus 0.4 more
  CHECK_FALSE(find_lost_wall(&across, 1, kWalls, 4, kLostBelief, sure, c).found);
  // AND a row of rocks (radius > 0) where the wall is: rows are not walls
  LineLandmark rows[4] = {kWalls[0], kWalls[1], kWalls[2], kWalls[3]};
  rows[0].radius_m = 0.2;
  const planning::ClusterShape wall = south_wall_cluster(6.6, 1.5, 0.2, kAlongTheWall);
  CHECK_FALSE(find_lost_wall(&wall, 1, rows, 4, kLostBelief, sure, c).found);
  // AND a second wall parallel to it 1.5 m away: which one it is cannot be told
  const LineLandmark two[2] = {kWalls[0], {0.0, 1.5, 9.1, 1.5, 0.0}};
  CHECK_FALSE(find_lost_wall(&wall, 1, two, 2, kLostBelief, sure, c).found);
  // AND a row of rocks beside the wall, which the filter places the cluster nearer: it may be
  // the row
  const LineLandmark row_beside[5] = {
      kWalls[0], kWalls[1], kWalls[2], kWalls[3], {3.0, 1.0, 8.0, 1.0, 0.2}};
  CHECK_FALSE(find_lost_wall(&wall, 1, row_beside, 5, kLostBelief, sure, c).found);
  // AND a wall that ends 1 m short of where the filter places the cluster
  const LineLandmark short_wall[4] = {{0.0, 0.0, 5.6, 0.0, 0.0}, kWalls[1], kWalls[2], kWalls[3]};
  CHECK_FALSE(find_lost_wall(&wall, 1, short_wall, 4, kLostBelief, sure, c).found);
  // AND with the walls alone it is found
  CHECK(find_lost_wall(&wall, 1, kWalls, 4, kLostBelief, sure, c).found);
}

TEST(Landmarks, TheLongestLostClusterIsTakenAndAnExpectedWallVetoesThem) {
  const estimation::Matrix3 sure = covariance(0.2, 0.08);
  const LandmarkConfig c = default_landmark_config();
  // GIVEN two clusters of the south wall in one map, 1.2 m and 1.5 m long
  const planning::ClusterShape two[2] = {south_wall_cluster(6.0, 1.2, 0.2, kAlongTheWall),
                                         south_wall_cluster(6.6, 1.5, 0.2, kAlongTheWall)};
  // THEN the lost filter fixes on the longer
  const LostWall lost = find_lost_wall(two, 2, kWalls, 4, kLostBelief, sure, c);
  CHECK(lost.found);
  DOUBLES_EQUAL(two[1].x_m, lost.point.seen_x_m, 0.0);
  // GIVEN a filter 5 cm and 0.02 rad off that sees the wall where it expects it, and beside it a
  // long straight cluster turned 0.3 rad and 0.8 m inside the pit (rocks along the wall)
  const geometry::Pose2 near{5.0, 0.65, -0.28};
  const estimation::Matrix3 right = covariance(0.05, 0.02);
  planning::ClusterShape beside = south_wall_cluster(6.6, 1.5, 0.2, kAlongTheWall);
  const geometry::Pose2 inside = geometry::relative_pose(kAlongTheWall, {6.6, 0.8, 0.0});
  beside.x_m = inside.x_m;
  beside.y_m = inside.y_m;
  beside.tilt_rad += 0.3;
  // THEN alone it shows the filter lost, but with the wall's cluster in the same map it does not
  CHECK(find_lost_wall(&beside, 1, kWalls, 4, near, right, c).found);
  const planning::ClusterShape both[2] = {beside, south_wall_cluster(5.8, 1.0, 0.1, kAlongTheWall)};
  CHECK_FALSE(find_lost_wall(both, 2, kWalls, 4, near, right, c).found);
}

TEST(Landmarks, TwoMapsInARowConfirmALostWallWhenTheirHeadingsAgree) {
  const estimation::Matrix3 sure = covariance(0.2, 0.08);
  const LandmarkConfig c = default_landmark_config();
  // GIVEN the lost filter's map at iteration 33, and the map after a step of 0.3 m and a turn of
  // 0.1 rad to the right that the filter predicted exactly: it is then 0.62 m and 0.4 rad off
  const geometry::Pose2 truth_after =
      geometry::compose_pose(kAlongTheWall, geometry::Pose2{0.3, 0.0, -0.1});
  const geometry::Pose2 belief_after =
      geometry::compose_pose(kLostBelief, geometry::Pose2{0.3, 0.0, -0.1});
  const planning::ClusterShape before = south_wall_cluster(6.6, 1.5, 0.2, kAlongTheWall);
  const planning::ClusterShape after = south_wall_cluster(6.4, 1.5, 0.2, truth_after);
  const LostWall lost_before = find_lost_wall(&before, 1, kWalls, 4, kLostBelief, sure, c);
  const LostWall lost_after = find_lost_wall(&after, 1, kWalls, 4, belief_after, sure, c);
  CHECK(lost_before.found);
  CHECK(lost_after.found);
  const LostWallTrack previous{true, 33U, lost_before.line, lost_before.heading.heading_rad,
                               kLostBelief.theta_rad};
  const LostWallTrack current{true, 34U, lost_after.line, lost_after.heading.heading_rad,
                              belief_after.theta_rad};
  // THEN the walls' headings turned as the filter did: the loss is confirmed
  CHECK(lost_wall_confirmed(previous, current, c));
  // AND not when the map before is not the one just before, showed no wall or another wall
  LostWallTrack older = previous;
  older.iteration = 32U;
  CHECK_FALSE(lost_wall_confirmed(older, current, c));
  LostWallTrack none = previous;
  none.seen = false;
  CHECK_FALSE(lost_wall_confirmed(none, current, c));
  CHECK_FALSE(lost_wall_confirmed(LostWallTrack{}, LostWallTrack{}, c));
  LostWallTrack other = previous;
  other.line = 1U;
  CHECK_FALSE(lost_wall_confirmed(other, current, c));
  // AND not when the filter turned 0.06 rad more than the walls' headings did (a cluster that is
  // not the wall moves with the rover otherwise than the wall would), but at 0.04 rad it is
  LostWallTrack turned = current;
  turned.filter_heading_rad -= 0.06;
  CHECK_FALSE(lost_wall_confirmed(previous, turned, c));
  turned.filter_heading_rad = current.filter_heading_rad + 0.04;
  CHECK(lost_wall_confirmed(previous, turned, c));
  // AND headings either side of +-pi are compared the short way round
  const LostWallTrack west_before{true, 10U, 2U, 3.1, 3.0};
  const LostWallTrack west_after{true, 11U, 2U, -3.1, 3.08};
  CHECK(lost_wall_confirmed(west_before, west_after, c));
}
