// CSV fields: splitting, trimming and strict numbers.
#include <string>
#include <vector>

#include "tools/common/csv.hpp"

// CppUTest last: its leak detector redefines new for what follows.
#include <CppUTest/TestHarness.h>

using rovernav::tools::parse_number;
using rovernav::tools::split_fields;
using rovernav::tools::trim;

TEST_GROUP(Csv){};

TEST(Csv, SplitKeepsEmptyFieldsAndBlanks) {
  const std::vector<std::string> f = split_fields("a, b,,c,");
  LONGS_EQUAL(5, f.size());
  STRCMP_EQUAL("a", f[0].c_str());
  STRCMP_EQUAL(" b", f[1].c_str());
  STRCMP_EQUAL("", f[2].c_str());
  STRCMP_EQUAL("c", f[3].c_str());
  STRCMP_EQUAL("", f[4].c_str());
  LONGS_EQUAL(1, split_fields("").size());
}

TEST(Csv, TrimTakesBlanksFromBothEnds) {
  STRCMP_EQUAL("x y", trim(" \tx y\r\n").c_str());
  STRCMP_EQUAL("", trim(" \t ").c_str());
}

TEST(Csv, NumbersMustBeWholeAndFinite) {
  double v = 0.0;
  CHECK(parse_number("-1.25e-3", &v));
  DOUBLES_EQUAL(-1.25e-3, v, 0.0);
  CHECK_FALSE(parse_number("", &v));
  CHECK_FALSE(parse_number("1.5 ", &v));
  CHECK_FALSE(parse_number("1.5x", &v));
  CHECK_FALSE(parse_number("nan", &v));
  CHECK_FALSE(parse_number("inf", &v));
  CHECK_FALSE(parse_number("1e999", &v));
}
