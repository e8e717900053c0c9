// The range-map stage: its configuration and its built-in test on the nominal pair.
#include <cmath>

#include "fsw/camera/cahvor.hpp"
#include "fsw/rangemap/range_map_stage.hpp"
#include "hal/frame_grabber.hpp"

// CppUTest last: its leak-detection macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav;

namespace {
// Large: static, as on the board.
rangemap::FlightGeneratorBuffers g_buffers;
platform::ScratchOwner g_scratch_owner;
rangemap::RangeMapStage g_stage;
rangemap::FlightRangeMap g_map;
std::uint8_t g_left[hal::kFrameBytes];
std::uint8_t g_right[hal::kFrameBytes];

rangemap::RangeMapStageConfig nominal(std::uint8_t level_px, double danger_m) {
  rangemap::RangeMapStageConfig c{};
  camera::nominal_stereo_pair(&c.left_camera, &c.right_camera);
  c.level_px = level_px;
  c.danger_distance_m = danger_m;
  return c;
}
}  // namespace

TEST_GROUP(RangeMapStage){void setup()
                              override{CHECK(g_stage.connect(&g_buffers, &g_scratch_owner));
}
// Every call gives its scratch back.
void teardown() override {
  POINTERS_EQUAL(nullptr, g_scratch_owner.holder());
}
}
;

TEST(RangeMapStage, AcceptsTheFiveLevelsAndRefusesAnythingElse) {
  for (const std::uint8_t level : {16, 8, 4, 2, 1}) {
    CHECK(rangemap::level_valid(level));
    CHECK(g_stage.configure(nominal(level, 2.5)));
  }
  for (const std::uint8_t level : {0, 3, 5, 32}) {
    CHECK_FALSE(rangemap::level_valid(level));
    CHECK_FALSE(g_stage.configure(nominal(level, 2.5)));
  }
  CHECK_FALSE(g_stage.configure(nominal(4, 0.0)));
  CHECK_FALSE(g_stage.configure(nominal(4, std::nan(""))));
  // AND a camera pair that is not a pair (no baseline) is refused
  rangemap::RangeMapStageConfig same = nominal(4, 2.5);
  same.right_camera = same.left_camera;
  CHECK_FALSE(g_stage.configure(same));
}

TEST(RangeMapStage, BuiltInTestPassesAndLeavesTheMapEmpty) {
  CHECK(g_stage.self_check(g_left, g_right, hal::kFrameWidthPx, hal::kFrameHeightPx, &g_map));
  LONGS_EQUAL(0, g_map.size());
}
