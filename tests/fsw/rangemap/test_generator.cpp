#include <cmath>
#include <cstdint>
#include <vector>

#include "fsw/rangemap/generator.hpp"
#include "fsw/rangemap/self_check.hpp"
#include "fsw/stereo/epipolar.hpp"
#include "synthetic_scene.hpp"

// CppUTest last: its leak-detection macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::rangemap;

namespace {

constexpr int kW = 256;
constexpr int kH = 243;
constexpr double kFocalPx = 200.0;
constexpr double kBaselineM = 0.1;
// Rock at disparity 20 (Z = 1 m), background at 8 (Z = 2.5 m).
const test::SceneBox kRock{100, 60, 180, 140};

FlightRangeMapGenerator generator;
FlightRangeMap map;
StaticRangeMap<8> tiny_map;

// Built before the tests run (a function-local static would count as a leak of the first test).
const test::SyntheticScene g_scene(kW, kH, 8.0, 20.0, kRock);
const test::SyntheticScene& scene() {
  return g_scene;
}

GeneratorConfig config_for(std::uint8_t level, bool refine_all, double danger_m) {
  GeneratorConfig c = default_generator_config(kW, kH);
  c.final_step_px = level;
  c.refine_all = refine_all;
  c.danger_distance_m = danger_m;
  return c;
}

void check_counts_add_up(const RangeMap& m) {
  const RangeMapStats& s = m.stats();
  LONGS_EQUAL(s.candidates, s.accepted + s.total_rejected());
  LONGS_EQUAL(m.size(), s.accepted);
  std::uint32_t by_level = 0;
  for (std::size_t i = 0; i < kLevelCount; ++i) {
    by_level += s.accepted_by_level[i];
  }
  LONGS_EQUAL(s.accepted, by_level);
}

}  // namespace

TEST_GROUP(Generator) {
  stereo::RectifiedGeometry geometry;
  void setup() override {
    CHECK(geometry.configure(stereo::RectifiedConfig{0.0, 30.0, 0, 0}));
  }
  GenerateStatus run(const GeneratorConfig& c, const Triangulator* tri, RangeMap* out) {
    CHECK(generator.configure(c));
    const imaging::GreyView l{scene().left().data(), kW, kH};
    const imaging::GreyView r{scene().right().data(), kW, kH};
    return generator.generate(l, r, geometry, tri, out);
  }
};

TEST(Generator, Level16FindsTheRockAndNotTheGround) {
  // GIVEN a rectified pair: textured rock on mildly textured ground
  // WHEN a Level-16 map is made
  CHECK(GenerateStatus::kOk == run(config_for(16, true, 0.0), nullptr, &map));
  // THEN the interesting points lie on the rock or within reach of eq. (1)'s windows (16 px
  // wide at every level, aligned to the level's cells: up to 15 px away) and each match on the
  // rock has the scene's disparity
  CHECK(map.size() >= 15);
  CHECK_FALSE(map.metric());
  for (std::size_t i = 0; i < map.size(); ++i) {
    const RangePoint& p = map.at(i);
    CHECK(p.xl_px >= kRock.x0 - 15 && p.xl_px < kRock.x1 + 15);
    CHECK(p.yl_px >= kRock.y0 - 15 && p.yl_px < kRock.y1 + 15);
    LONGS_EQUAL(16, p.level_px);
    if (scene().on_rock(p.xl_px - 4, p.yl_px) && scene().on_rock(p.xl_px + 4, p.yl_px)) {
      DOUBLES_EQUAL(20.0, p.xl_px - p.xr.to_double(), 0.15);
      DOUBLES_EQUAL(p.yl_px, p.yr.to_double(), 0.0);
      CHECK(p.score_q15 > 26214);  // S > 0.8
    }
    CHECK(p.x.is_nan());
  }
  check_counts_add_up(map);
  const RangeMapStats& s = map.stats();
  CHECK(s.examined > 200);  // the whole image at stepsize 16
  CHECK(s.candidates < s.examined / 4);
}

TEST(Generator, RefinementDensifiesAroundInterestingPoints) {
  // GIVEN the same pair  WHEN Level 16, 8, 4 and 1 maps are made refining every point
  std::size_t sizes[4] = {};
  const std::uint8_t levels[4] = {16, 8, 4, 1};
  for (int k = 0; k < 4; ++k) {
    CHECK(GenerateStatus::kOk == run(config_for(levels[k], true, 0.0), nullptr, &map));
    sizes[k] = map.size();
    check_counts_add_up(map);
    for (std::size_t i = 0; i < map.size(); ++i) {
      CHECK(map.at(i).level_px >= levels[k]);
    }
  }
  // THEN each level holds several times the points of the coarser one
  CHECK(sizes[1] > 2 * sizes[0]);
  CHECK(sizes[2] > 2 * sizes[1]);
  CHECK(sizes[3] > 4 * sizes[2]);
  // AND the Level-1 map covers the rock densely with the right disparity
  std::size_t on_rock = 0;
  std::size_t right_disparity = 0;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const RangePoint& p = map.at(i);
    if (scene().on_rock(p.xl_px - 4, p.yl_px) && scene().on_rock(p.xl_px + 4, p.yl_px)) {
      ++on_rock;
      right_disparity += std::fabs(p.xl_px - p.xr.to_double() - 20.0) < 0.2 ? 1U : 0U;
    }
  }
  CHECK(on_rock > 4000);
  CHECK(right_disparity * 100 >= on_rock * 99);
}

TEST(Generator, TriangulatedPointsAndDangerDrivenRefinement) {
  // GIVEN a calibrated pinhole pair (Z = f B / d: rock at 1.0 m, ground at 2.5 m)
  const test::PinholeTriangulator tri(kFocalPx, kBaselineM, kW / 2.0, kH / 2.0);
  // WHEN a Level-4 map is made with a danger distance of 1.5 m
  CHECK(GenerateStatus::kOk == run(config_for(4, false, 1.5), &tri, &map));
  // THEN the rock's points are at Z = 1 m and were refined to Level 4
  CHECK(map.metric());
  check_counts_add_up(map);
  std::size_t fine = 0;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const RangePoint& p = map.at(i);
    const Eigen::Vector3f xyz = map.point(i);
    if (scene().on_rock(p.xl_px - 4, p.yl_px) && scene().on_rock(p.xl_px + 4, p.yl_px)) {
      DOUBLES_EQUAL(1.0, xyz.z(), 0.01);
      DOUBLES_EQUAL((p.xl_px - kW / 2.0) / kFocalPx, xyz.x(), 0.01);
    }
    fine += p.level_px == 4 ? 1U : 0U;
  }
  CHECK(fine > 100);
  const std::size_t refined = map.size();
  // WHEN the danger distance is below the rock  THEN nothing is refined: Level 16 only
  CHECK(GenerateStatus::kOk == run(config_for(4, false, 0.8), &tri, &map));
  for (std::size_t i = 0; i < map.size(); ++i) {
    LONGS_EQUAL(16, map.at(i).level_px);
  }
  CHECK(map.size() * 4 < refined);
  // WHEN the range bounds exclude the rock  THEN its points are rejected as out of range
  GeneratorConfig c = config_for(16, false, 1.5);
  c.min_range_m = 1.2;
  CHECK(GenerateStatus::kOk == run(c, &tri, &map));
  CHECK(map.stats().rejected[static_cast<int>(RejectReason::kOutOfRange)] > 10);
  check_counts_add_up(map);
}

TEST(Generator, ChecksSwitchOffAndAreCounted) {
  // GIVEN the pair  WHEN both checks are off  THEN nothing is rejected by them
  GeneratorConfig c = config_for(8, true, 0.0);
  c.match.uniqueness_test = false;
  c.match.left_right_check = false;
  CHECK(GenerateStatus::kOk == run(c, nullptr, &map));
  LONGS_EQUAL(0, map.stats().rejected[static_cast<int>(RejectReason::kNotUnique)]);
  LONGS_EQUAL(0, map.stats().rejected[static_cast<int>(RejectReason::kLeftRightMismatch)]);
  const std::size_t unchecked = map.size();
  // WHEN they are on  THEN at most as many points survive
  CHECK(GenerateStatus::kOk == run(config_for(8, true, 0.0), nullptr, &map));
  CHECK(map.size() <= unchecked);
  check_counts_add_up(map);
}

TEST(Generator, RegionOfInterestBoundsTheSearch) {
  // GIVEN an ROI over the left half of the rock only
  GeneratorConfig c = config_for(4, true, 0.0);
  c.roi = imaging::PixelRect{0, 0, 140, kH};
  CHECK(GenerateStatus::kOk == run(c, nullptr, &map));
  CHECK(map.size() > 50);
  for (std::size_t i = 0; i < map.size(); ++i) {
    CHECK(map.at(i).xl_px < 140);
  }
}

TEST(Generator, AFullMapCountsTheRest) {
  // GIVEN a map of 8 points  WHEN a Level-4 map is made  THEN 8 points and the rest rejected
  CHECK(GenerateStatus::kOk == run(config_for(4, true, 0.0), nullptr, &tiny_map));
  LONGS_EQUAL(8, tiny_map.size());
  CHECK(tiny_map.stats().rejected[static_cast<int>(RejectReason::kCapacityFull)] > 0);
  check_counts_add_up(tiny_map);
}

TEST(Generator, RefusesBadPairs) {
  CHECK(generator.configure(config_for(16, true, 0.0)));
  const std::vector<std::uint8_t> big(300 * 300, 0);
  const imaging::GreyView l{scene().left().data(), kW, kH};
  // GIVEN images of different sizes, bigger than the flight buffers, or too small
  CHECK(GenerateStatus::kSizeMismatch ==
        generator.generate(l, imaging::GreyView{big.data(), 250, 243}, geometry, nullptr, &map));
  CHECK(GenerateStatus::kImageTooLarge ==
        generator.generate(imaging::GreyView{big.data(), 300, 243},
                           imaging::GreyView{big.data(), 300, 243}, geometry, nullptr, &map));
  CHECK(GenerateStatus::kImageTooSmall == generator.generate(imaging::GreyView{big.data(), 3, 3},
                                                             imaging::GreyView{big.data(), 3, 3},
                                                             geometry, nullptr, &map));
  // THEN the map stays empty; a ground region outside the image is refused too
  LONGS_EQUAL(0, map.size());
  GeneratorConfig c = config_for(16, true, 0.0);
  c.texture.ground = imaging::PixelRect{0, 200, 64, 250};
  CHECK(GenerateStatus::kGroundOutside == run(c, nullptr, &map));
  c.texture.ground = imaging::PixelRect{0, 200, 10, 243};
  CHECK(GenerateStatus::kNoGroundWindow == run(c, nullptr, &map));
}

TEST(Generator, RejectsBadConfigurations) {
  GeneratorConfig c = config_for(3, true, 0.0);
  CHECK_FALSE(generator.configure(c));
  c = config_for(4, true, 0.0);
  c.min_range_m = 2.0;
  c.max_range_m = 1.0;
  CHECK_FALSE(generator.configure(c));
  c = config_for(4, true, -1.0);
  CHECK_FALSE(generator.configure(c));
}

TEST(Generator, SelfCheckPassesAndNoticesABrokenPair) {
  // GIVEN flight-size buffers  WHEN the boot self-check runs  THEN it passes
  static std::uint8_t left[kW * kH];
  static std::uint8_t right[kW * kH];
  CHECK(self_check(&generator, &map, left, right, kW, kH));
  CHECK(map.size() > 20);
  // AND the check fails when the pair is broken (the right image loses its texture)
  render_self_check_pair(left, right, kW, kH);
  for (auto& p : right) {
    p = 100;
  }
  CHECK(generator.configure(self_check_config(kW, kH)));
  stereo::RectifiedGeometry g;
  CHECK(g.configure(self_check_geometry()));
  CHECK(GenerateStatus::kOk == generator.generate(imaging::GreyView{left, kW, kH},
                                                  imaging::GreyView{right, kW, kH}, g, nullptr,
                                                  &map));
  CHECK_FALSE(verify_self_check(map, kW, kH));
}
