// A pit wall as a line landmark, against the simulator's geometry: the flight range map of a
// rendered pair, the flight obstacle extractor and the flight line association give a point on
// the wall the rover faces, and the filter's update on it takes out its error across the wall.
#include <cmath>
#include <memory>

#include "flight_range_map.hpp"
#include "fsw/estimation/estimator.hpp"
#include "fsw/localisation/landmarks.hpp"
#include "fsw/planning/obstacle_extractor.hpp"
#include "host_sim/sim/simulator.hpp"

// CppUTest last: its leak detector redefines operator new for what follows.
#include <CppUTest/TestHarness.h>

using namespace rovernav;

namespace {

// Static, like the flight instances (the generator's buffers are large).
rangemap::FlightRangeMapGenerator generator;
rangemap::FlightRangeMap range_map;
planning::ObstacleExtractor extractor;
const std::shared_ptr<const sim::StereoRig> kRig =
    std::make_shared<const sim::StereoRig>(sim::StereoRigConfig::nominal());

// The flight range map and clusters of what the simulator shows from `truth`, at Level 1 (the
// bench's level), the clusters placed with the filter's `believed` pose.
void see_from(const geometry::Pose2& truth, const geometry::Pose2& believed) {
  sim::SimConfig c;
  c.world.random_rock_count = 0;  // the wall alone
  c.rover.start = truth;
  sim::Simulator sim(c, kRig);
  rangemap::GeneratorConfig gc =
      rangemap::default_generator_config(hal::kFrameWidthPx, hal::kFrameHeightPx);
  gc.final_step_px = 1;
  CHECK_TRUE(bench_test::flight_range_map(sim, gc, &generator, &range_map));
  CHECK_TRUE(extractor.configure(planning::default_extractor_config()));
  (void)extractor.extract(range_map, believed, nullptr);
}

// The pit's four wall faces, as the bench designates them (9.1 x 4.5 m).
const localisation::LineLandmark kWalls[4] = {{0.0, 0.0, 9.1, 0.0, 0.0},
                                              {9.1, 0.0, 9.1, 4.5, 0.0},
                                              {9.1, 4.5, 0.0, 4.5, 0.0},
                                              {0.0, 4.5, 0.0, 0.0, 0.0}};

}  // namespace

TEST_GROUP(BenchWallSighting){};

TEST(BenchWallSighting, TheWallAheadGivesAPointOnItsFaceThatFixesTheErrorAcrossIt) {
  // GIVEN a rover 1.2 m from the pit's east wall, facing it, whose filter believes it 0.12 m
  // short of the truth (west) and 0.06 m north, 0.2 m sure on each axis
  const geometry::Pose2 truth{7.9, 2.3, 0.0};
  const geometry::Pose2 believed{7.78, 2.36, 0.0};
  see_from(truth, believed);
  estimation::FilterConfig fc = estimation::default_filter_config();
  fc.initial_pose = believed;
  fc.p0_diag = estimation::Vector3(0.04, 0.04, 0.0025);
  estimation::Estimator filter;
  CHECK_TRUE(filter.configure(fc));
  // WHEN the wall faces are looked for among the map's clusters
  localisation::LineAssociation sightings[config::kMaxLineLandmarks] = {};
  const localisation::LineAssociationResult r = localisation::associate_lines(
      extractor.found_shapes(), extractor.found(), kWalls, 4, believed, filter.covariance(),
      localisation::default_landmark_config(), sightings);
  // THEN the east wall, and only it, is sighted
  LONGS_EQUAL(1, r.sightings);
  LONGS_EQUAL(0, r.ambiguous);
  LONGS_EQUAL(1, sightings[0].line);
  // AND its point, placed with the TRUE pose, lies on the face. Tolerance: at 1.2 m a wall
  // point's range is off ~1.2^2 / (f B) = 0.19 m per pixel of disparity (f = 73.9 px, B = 0.1 m)
  // and the walls' disparities are off 0.15-0.19 px rms (tools/bench/README.md), ~3 cm per point;
  // their centroid is better unless the error is a bias: 2 cm (measured 9.0945 m, 5.5 mm short).
  const estimation::LineSighting& s = sightings[0].sighting;
  const double seen_x_m = truth.x_m + s.seen_x_m;  // heading 0: the rover frame is the world's
  DOUBLES_EQUAL(9.1, seen_x_m, 0.02);
  // AND the filter's error across the wall is what the sighting says it is (0.12 m; measured
  // 0.1255 m)
  DOUBLES_EQUAL(0.12, sightings[0].offset_m, 0.02);
  // AND the update on it takes out the error across the wall (X; measured 7.8982 m) and leaves Y
  // as it was
  CHECK(filter.update_line(s).status == estimation::VisionStatus::kUsed);
  DOUBLES_EQUAL(truth.x_m, filter.state().x_m, 0.02);
  DOUBLES_EQUAL(believed.y_m, filter.state().y_m, 0.01);
}

TEST(BenchWallSighting, AWallFarFromWhereTheFilterExpectsItIsNoSighting) {
  // GIVEN the same view, the filter 0.6 m short of the truth, and sure of it (5 cm)
  const geometry::Pose2 truth{7.9, 2.3, 0.0};
  const geometry::Pose2 believed{7.3, 2.3, 0.0};
  see_from(truth, believed);
  estimation::Matrix3 covariance = estimation::Matrix3::Zero();
  covariance.diagonal() = estimation::Vector3(0.0025, 0.0025, 0.0004);
  // WHEN the walls are looked for
  localisation::LineAssociation sightings[config::kMaxLineLandmarks] = {};
  const localisation::LineAssociationResult r = localisation::associate_lines(
      extractor.found_shapes(), extractor.found(), kWalls, 4, believed, covariance,
      localisation::default_landmark_config(), sightings);
  // THEN the wall is not sighted: it is 0.6 m beyond where the filter's gate allows it (the
  // cluster is there: the test above sights it in this same view)
  LONGS_EQUAL(0, r.sightings);
}
