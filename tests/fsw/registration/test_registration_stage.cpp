// The registration stage: its configuration, its near-point selection, and its verdicts on
// synthetic range maps of one rocky terrain (a measured motion, a failed fit, an implausible one)
// and the scale on R.
#include <cmath>
#include <vector>

#include "fsw/rangemap/range_map.hpp"
#include "fsw/registration/registration_stage.hpp"
#include "synthetic_terrain.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;

namespace {

// Large: static, as on the board.
rangemap::FlightRangeMap g_maps[2];
registration::RegistrationScratch g_scratch;
platform::ScratchOwner g_scratch_owner;
registration::RegistrationStage g_stage;
std::uint16_t g_near_index[2][rovernav::config::kRangeMapCapacityPoints];

void fill(rangemap::RangeMap* map, const std::vector<Eigen::Vector3f>& points) {
  map->reset(true);
  for (const Eigen::Vector3f& p : points) {
    rangemap::RangePoint point{};
    point.x = fixed::MetresQ3_12::from(p.x());
    point.y = fixed::MetresQ3_12::from(p.y());
    point.z = fixed::MetresQ3_12::from(p.z());
    point.level_px = 4;
    CHECK_TRUE(map->push(point));
  }
}

// Maps of the terrain from `previous` (slot 0) and from `previous` moved by `motion` (slot 1).
void two_stops(const geometry::Pose2& motion) {
  const test::Terrain terrain(42, 400);
  const test::RoverPose previous{0.3, -0.2, 0.4};
  const double c = std::cos(previous.theta_rad);
  const double s = std::sin(previous.theta_rad);
  const test::RoverPose current{previous.x_m + c * motion.x_m - s * motion.y_m,
                                previous.y_m + s * motion.x_m + c * motion.y_m,
                                previous.theta_rad + motion.theta_rad};
  fill(&g_maps[0], test::range_map(terrain, previous, 40, 50, 0.002, 3));
  fill(&g_maps[1], test::range_map(terrain, current, 40, 50, 0.002, 4));
}

}  // namespace

TEST_GROUP(RegistrationStage){void setup()
                                  override{CHECK(g_stage.connect(&g_scratch, &g_scratch_owner));
}
void teardown() override {
  POINTERS_EQUAL(nullptr, g_scratch_owner.holder());
}
}
;

TEST(RegistrationStage, RefusesBadBounds) {
  registration::RegistrationStageConfig bad = registration::default_registration_stage_config();
  bad.min_points = 2;
  CHECK_FALSE(g_stage.configure(bad));
  bad = registration::default_registration_stage_config();
  bad.range_m = 0.0;
  CHECK_FALSE(g_stage.configure(bad));
  bad = registration::default_registration_stage_config();
  bad.max_mu_m = std::nan("");
  CHECK_FALSE(g_stage.configure(bad));
  bad = registration::default_registration_stage_config();
  bad.icp.max_iterations = 0;
  CHECK_FALSE(g_stage.configure(bad));
  CHECK(g_stage.configure(registration::default_registration_stage_config()));
  // AND the built-in test passes on the stage's own ICP
  CHECK(g_stage.self_check());
}

TEST(RegistrationStage, SelectsOnlyTheNearPointsAndSaysWhenTooFew) {
  // GIVEN points 1 to 5 m ahead and a 3 m registration range
  registration::RegistrationStageConfig c = registration::default_registration_stage_config();
  c.range_m = 3.0;
  c.min_points = 30;
  CHECK(g_stage.configure(c));
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 40; ++i) {
    points.emplace_back(1.0F + 0.1F * static_cast<float>(i), 0.0F, 0.0F);
  }
  fill(&g_maps[0], points);
  // THEN 21 points lie within range (1.0 .. 3.0 m): too few for 30
  CHECK_FALSE(g_stage.select(0, g_maps[0]));
  c.min_points = 21;
  CHECK(g_stage.configure(c));
  CHECK(g_stage.select(0, g_maps[0]));
}

TEST(RegistrationStage, MeasuresTheMotionBetweenTwoStops) {
  // GIVEN two stops 15 cm and 8 degrees apart and a guess from the wheels (12 cm, 6 degrees)
  const geometry::Pose2 motion{0.15, 0.0, 8.0 * 3.14159265358979323846 / 180.0};
  two_stops(motion);
  registration::RegistrationStageConfig c = registration::default_registration_stage_config();
  c.noise_reference_matches = 500;
  CHECK(g_stage.configure(c));
  CHECK(g_stage.select(0, g_maps[0]));
  CHECK(g_stage.select(1, g_maps[1]));
  const registration::Measurement m = g_stage.measure(1, 0, geometry::Pose2{0.12, 0.0, 0.105}, 1);
  // THEN it is ICP's motion on the two maps' points within the registration range
  registration::NearPoints near[2];
  near[0].select(g_maps[0], c.range_m, g_near_index[0]);
  near[1].select(g_maps[1], c.range_m, g_near_index[1]);
  static registration::StaticIcp<rovernav::config::kRegistrationCapacityPoints> icp;
  CHECK(icp.configure(c.icp));
  const registration::Result direct = icp.register_maps(
      near[1], near[0], registration::planar_isometry(geometry::Pose2{0.12, 0.0, 0.105}));
  CHECK(registration::Verdict::kMeasured == m.verdict);
  DOUBLES_EQUAL(direct.dx_m, m.motion.x_m, 1e-12);
  DOUBLES_EQUAL(direct.dy_m, m.motion.y_m, 1e-12);
  DOUBLES_EQUAL(direct.dtheta_rad, m.motion.theta_rad, 1e-12);
  // AND that is the true motion within 1 cm and 0.3 degrees (fewer, nearer points than the
  // whole map's, which ICP itself meets within 0.2 degrees: SyntheticRangeMaps)
  DOUBLES_EQUAL(motion.x_m, m.motion.x_m, 0.01);
  DOUBLES_EQUAL(motion.y_m, m.motion.y_m, 0.01);
  DOUBLES_EQUAL(motion.theta_rad, m.motion.theta_rad, 0.3 * 3.14159265358979323846 / 180.0);
  // AND the filter gets the scale on R of its pairs
  DOUBLES_EQUAL(registration::vision_noise_scale(500, m.icp.matches), m.noise_scale, 1e-15);
}

TEST(RegistrationStage, PairsThatFitWorseThanTheBoundAreAFailure) {
  two_stops(geometry::Pose2{0.15, 0.0, 0.1});
  registration::RegistrationStageConfig c = registration::default_registration_stage_config();
  c.max_mu_m = 1e-6;  // no real fit is this good
  CHECK(g_stage.configure(c));
  CHECK(g_stage.select(0, g_maps[0]));
  CHECK(g_stage.select(1, g_maps[1]));
  const registration::Measurement m = g_stage.measure(1, 0, geometry::Pose2{0.15, 0.0, 0.1}, 1);
  CHECK(registration::Verdict::kFailed == m.verdict);
  DOUBLES_EQUAL(1.0, m.noise_scale, 0.0);
}

TEST(RegistrationStage, AMotionLongerThanTheStepsAllowIsImplausible) {
  // GIVEN two stops 0.7 m apart, more than one step can drive (config::kMaxVisionStepM)
  two_stops(geometry::Pose2{0.7, 0.0, 0.0});
  CHECK(g_stage.configure(registration::default_registration_stage_config()));
  CHECK(g_stage.select(0, g_maps[0]));
  CHECK(g_stage.select(1, g_maps[1]));
  // WHEN they are one step apart  THEN the measured motion is implausible
  registration::Measurement m = g_stage.measure(1, 0, geometry::Pose2{0.7, 0.0, 0.0}, 1);
  CHECK(registration::Verdict::kImplausible == m.verdict);
  DOUBLES_EQUAL(0.7, m.motion.x_m, 0.02);
  // AND two steps apart it is measured
  m = g_stage.measure(1, 0, geometry::Pose2{0.7, 0.0, 0.0}, 2);
  CHECK(registration::Verdict::kMeasured == m.verdict);
}

TEST(RegistrationStage, VisionNoiseGrowsAsRegistrationPairsThinOut) {
  // GIVEN R measured at 500 pairs
  // THEN 500 pairs keep R, 250 pairs quadruple it, 1000 quarter it
  DOUBLES_EQUAL(1.0, registration::vision_noise_scale(500, 500), 1e-15);
  DOUBLES_EQUAL(4.0, registration::vision_noise_scale(500, 250), 1e-15);
  DOUBLES_EQUAL(0.25, registration::vision_noise_scale(500, 1000), 1e-15);
  // AND the scale stays within its bounds however many pairs there are
  DOUBLES_EQUAL(config::kVisionNoiseScaleMin, registration::vision_noise_scale(500, 5000), 1e-15);
  DOUBLES_EQUAL(config::kVisionNoiseScaleMax, registration::vision_noise_scale(500, 30), 1e-15);
  // AND without a reference count (the flight default) R is used as configured
  DOUBLES_EQUAL(1.0, registration::vision_noise_scale(0, 30), 1e-15);
  LONGS_EQUAL(0, registration::default_registration_stage_config().noise_reference_matches);
}
