#include <cmath>

#include "fsw/rangemap/range_map.hpp"

// CppUTest last: its leak-detection macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav::rangemap;

namespace {
using rovernav::fixed::MetresQ3_12;
using rovernav::fixed::PixelsQ10_6;
RangePoint point_at(double x, double y, double z) {
  RangePoint p{};
  p.x = MetresQ3_12::from(x);
  p.y = MetresQ3_12::from(y);
  p.z = MetresQ3_12::from(z);
  p.xr = PixelsQ10_6::from(10.5);
  p.yr = PixelsQ10_6::from(20.25);
  p.score_q15 = 30000;
  p.xl_px = 11;
  p.yl_px = 20;
  p.level_px = 16;
  return p;
}
StaticRangeMap<3> small_map;
}  // namespace

TEST_GROUP(RangeMap){void setup() override{small_map.reset(true);
}
}
;

TEST(RangeMap, AdaptorReadsThePoints) {
  // GIVEN two points  THEN size() and point(i) expose them in metres, at() the provenance
  CHECK(small_map.push(point_at(1.0, 2.0, 3.0)));
  CHECK(small_map.push(point_at(-1.0, 0.5, 0.25)));
  LONGS_EQUAL(2, small_map.size());
  CHECK(small_map.point(1).isApprox(Eigen::Vector3f(-1.0F, 0.5F, 0.25F)));
  DOUBLES_EQUAL(20.25, small_map.at(0).yr.to_double(), 0.0);
  LONGS_EQUAL(16, small_map.at(0).level_px);
  CHECK(small_map.metric());
}

TEST(RangeMap, CapacityIsARefusalNotAnOverflow) {
  // GIVEN a map of capacity 3  WHEN a fourth point is pushed  THEN it is refused
  for (int i = 0; i < 3; ++i) {
    CHECK(small_map.push(point_at(0.0F, 0.0F, static_cast<float>(i))));
  }
  CHECK_FALSE(small_map.push(point_at(9.0F, 9.0F, 9.0F)));
  LONGS_EQUAL(3, small_map.size());
  LONGS_EQUAL(3, small_map.capacity());
  // AND truncate/reset shrink it
  small_map.truncate(1);
  LONGS_EQUAL(1, small_map.size());
  small_map.mutable_stats().accepted = 5;
  small_map.reset(false);
  LONGS_EQUAL(0, small_map.size());
  LONGS_EQUAL(0, small_map.stats().accepted);
  CHECK_FALSE(small_map.metric());
}

TEST(RangeMap, LevelsAndNames) {
  LONGS_EQUAL(0, level_index(16));
  LONGS_EQUAL(4, level_index(1));
  STRCMP_EQUAL("left-right-mismatch", reject_reason_name(RejectReason::kLeftRightMismatch));
  STRCMP_EQUAL("refinement", stage_name(Stage::kRefinement));
  RangeMapStats s{};
  s.rejected[0] = 2;
  s.rejected[kRejectReasonCount - 1] = 3;
  LONGS_EQUAL(5, s.total_rejected());
  // The flight map holds config::kRangeMapCapacityPoints points of 28 bytes
  CHECK(sizeof(FlightRangeMap) >= 16384U * 16U && sizeof(FlightRangeMap) < 16384U * 16U + 256U);
}
