// The fixed-point types of stored sensor data: rounding, saturation, "no value", arithmetic.
#include "fsw/geometry/fixed_point.hpp"

#include <cmath>

#include <CppUTest/TestHarness.h>

using rovernav::fixed::MetresQ3_12;
using rovernav::fixed::PixelsQ10_6;

TEST_GROUP(FixedPoint){};

TEST(FixedPoint, MetresRoundToTheNearestStepAndReadBack) {
  // 1.2345 m is 5056.51 steps of 1/4096 m
  LONGS_EQUAL(5057, MetresQ3_12::from(1.2345001).raw());
  LONGS_EQUAL(-5057, MetresQ3_12::from(-1.2345001).raw());
  DOUBLES_EQUAL(5057.0 / 4096.0, MetresQ3_12::from(1.2345001).to_double(), 1e-12);
  DOUBLES_EQUAL(-2.0 / 4096.0, MetresQ3_12::from(-0.0006).to_float(), 1e-7);
  // AND every value in the range reads back within half a step
  for (double v = -7.9; v <= 7.9; v += 0.0123) {
    CHECK(std::fabs(MetresQ3_12::from(v).to_double() - v) <=
          0.5 * MetresQ3_12::kResolution + 1e-12);
  }
}

TEST(FixedPoint, OutOfRangeSaturatesAndSaysSo) {
  bool saturated = false;
  LONGS_EQUAL(32767, MetresQ3_12::from(8.0, &saturated).raw());
  CHECK(saturated);
  LONGS_EQUAL(-32767, MetresQ3_12::from(-8.0, &saturated).raw());
  CHECK(saturated);
  MetresQ3_12::from(32767.0 / 4096.0, &saturated);
  CHECK_FALSE(saturated);
  DOUBLES_EQUAL(7.999755859375, MetresQ3_12::kMax, 0.0);
  LONGS_EQUAL(0, PixelsQ10_6::from(-3.0, &saturated).raw());
  CHECK(saturated);
  LONGS_EQUAL(65535, PixelsQ10_6::from(2000.0, &saturated).raw());
  CHECK(saturated);
  DOUBLES_EQUAL(1023.984375, PixelsQ10_6::kMax, 0.0);
}

TEST(FixedPoint, NoValueIsKeptWhereTheTypeHoldsIt) {
  bool saturated = true;
  const MetresQ3_12 none = MetresQ3_12::from(std::nan(""), &saturated);
  CHECK(none.is_nan());
  CHECK_FALSE(saturated);
  CHECK(std::isnan(none.to_float()));
  CHECK(std::isnan(none.to_double()));
  CHECK(MetresQ3_12::from(HUGE_VAL).raw() == MetresQ3_12::kMaxRaw);
  // AND an unsigned type has no such value: NaN becomes its minimum and is flagged
  const PixelsQ10_6 p = PixelsQ10_6::from(std::nan(""), &saturated);
  CHECK_FALSE(p.is_nan());
  CHECK(saturated);
  LONGS_EQUAL(0, p.raw());
}

TEST(FixedPoint, SumsSaturateAndNoValuePropagates) {
  const MetresQ3_12 a = MetresQ3_12::from(6.0);
  LONGS_EQUAL(32767, (a + a).raw());
  LONGS_EQUAL(-32767, (MetresQ3_12::from(-6.0) - a).raw());
  LONGS_EQUAL(6144, (MetresQ3_12::from(1.0) + MetresQ3_12::from(0.5)).raw());
  CHECK((a + MetresQ3_12::nan()).is_nan());
  LONGS_EQUAL(0, (PixelsQ10_6::from(1.0) - PixelsQ10_6::from(2.0)).raw());
  CHECK(PixelsQ10_6::from(10.5) == PixelsQ10_6::from_raw(672));
}
