#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "flight_range_map.hpp"
#include "fsw/rangemap/range_map.hpp"
#include "host_sim/sim/simulator.hpp"

// CppUTest last: its leak detector redefines operator new for what follows.
#include <CppUTest/TestHarness.h>

using namespace rovernav;

namespace {

// Static, like the flight instances (the generator's buffers are large); built before the tests.
rangemap::FlightRangeMapGenerator generator;
rangemap::FlightRangeMap range_map;
const std::shared_ptr<const sim::StereoRig> kRig =
    std::make_shared<const sim::StereoRig>(sim::StereoRigConfig::nominal());

}  // namespace

TEST_GROUP(BenchRangeMapOnFlatPlane){};

TEST(BenchRangeMapOnFlatPlane, FlightRangeMapPointsLieOnTheGround) {
  // GIVEN a flat sand plane (no relief, no rocks; sand texture at 0.25 relative sd, the default
  // 0.08 gives fewer points) rendered with noise by the simulator, the rover level on it
  sim::SimConfig c;
  c.world.undulation_amplitude_m = 0.0;
  c.world.ripple_amplitude_m = 0.0;
  c.world.random_rock_count = 0;
  c.world.sand_texture_contrast = 0.25;
  c.rover.start = geometry::Pose2{3.0, 2.25, 0.0};
  sim::Simulator sim(c, kRig);
  // WHEN the FLIGHT range-map code runs on it with the simulator's own camera models
  rangemap::GeneratorConfig gc =
      rangemap::default_generator_config(hal::kFrameWidthPx, hal::kFrameHeightPx);
  gc.refine_all = false;
  CHECK_TRUE(bench_test::flight_range_map(sim, gc, &generator, &range_map));
  // THEN there are points, and they lie on the plane z = 0 of the rover frame. Tolerance: a
  // point at range r has a depth error of about r^2 / (f B) per pixel of disparity error
  // (f = 73.9 px, B = 0.1 m: 0.14 m per pixel at 1 m); the renderer puts texture where the
  // geometry says to ~0.2 px (BenchRender geometric-disparity test) and the plane is seen
  // obliquely (height error ~ depth error x sin(depression), ~0.5 at 1 m), so a correct match is
  // within ~0.015 r^2 m; we allow 2x that, 0.03 r^2 m. Stereo also makes gross mismatches (the
  // flight matcher's business, not the simulator's): at least 85 % of the points must be
  // within the tolerance (measured 95 %: 447 of 469), the median |z| under 1 cm (measured
  // 5.5 mm), and the signed median under 5 mm (measured 1.2 mm) so that a camera-height or
  // pose error in the simulator (a bias) fails the test.
  const std::size_t n = range_map.size();
  CHECK(n > 100);
  std::size_t within = 0;
  std::vector<double> abs_z;
  std::vector<double> signed_z;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f p = range_map.point(i);
    const double r = (p.cast<double>() - sim.rig().left_model().c).norm();
    within += std::fabs(p.z()) < 0.03 * r * r;
    abs_z.push_back(std::fabs(p.z()));
    signed_z.push_back(p.z());
    CHECK(p.x() > 0.0);  // in front of the rover
  }
  std::sort(abs_z.begin(), abs_z.end());
  std::sort(signed_z.begin(), signed_z.end());
  CHECK(within >= 0.85 * n);
  CHECK(abs_z[n / 2] < 0.01);
  CHECK(std::fabs(signed_z[n / 2]) < 0.005);
}
