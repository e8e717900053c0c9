// The tools' shared argument parsers: whole values in range, or nothing.
#include <cmath>

#include "tools/common/args.hpp"

// CppUTest last: its leak-detection macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav;

TEST_GROUP(Args){};

TEST(Args, IntegersMustBeWholeAndInRange) {
  int v = 7;
  CHECK(tools::parse_int("12", 1, 16, &v));
  LONGS_EQUAL(12, v);
  CHECK(tools::parse_int("-3", -5, 5, &v));
  LONGS_EQUAL(-3, v);
  // AND nothing changes on a refusal
  CHECK_FALSE(tools::parse_int("17", 1, 16, &v));
  CHECK_FALSE(tools::parse_int("", 1, 16, &v));
  CHECK_FALSE(tools::parse_int("4x", 1, 16, &v));
  CHECK_FALSE(tools::parse_int("2.5", 1, 16, &v));
  LONGS_EQUAL(-3, v);
}

TEST(Args, NumbersMustBeWholeAndInRange) {
  double v = 1.5;
  CHECK(tools::parse_double("0.25", 0.0, 0.5, &v));
  DOUBLES_EQUAL(0.25, v, 0.0);
  CHECK(tools::parse_double("-0.5", -0.5, 0.5, &v));
  DOUBLES_EQUAL(-0.5, v, 0.0);
  CHECK(tools::parse_double("5e-2", 0.0, 0.5, &v));
  DOUBLES_EQUAL(0.05, v, 0.0);
  // AND nothing changes on a refusal: out of range, empty, trailing text, not a number
  CHECK_FALSE(tools::parse_double("0.6", 0.0, 0.5, &v));
  CHECK_FALSE(tools::parse_double("-0.1", 0.0, 0.5, &v));
  CHECK_FALSE(tools::parse_double("", 0.0, 0.5, &v));
  CHECK_FALSE(tools::parse_double("0.1m", 0.0, 0.5, &v));
  CHECK_FALSE(tools::parse_double("nan", 0.0, 0.5, &v));
  CHECK_FALSE(tools::parse_double("inf", 0.0, 1e300, &v));
  DOUBLES_EQUAL(0.05, v, 0.0);
}
