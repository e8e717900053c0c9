// CSV fields: splitting, trimming and strict numbers.
#include <cstdio>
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

TEST(Csv, ATableIsItsFirstLineWithTextAndTheRowsAfterIt) {
  // GIVEN a file with a blank first line, CRLF line ends and a blank line between rows
  const std::string path = "test_csv_table.csv";
  FILE* f = std::fopen(path.c_str(), "wb");
  CHECK(f != nullptr);
  std::fputs("\na,b,c\r\n1,2,3\r\n\n4,,6\n", f);
  std::fclose(f);
  // WHEN it is read  THEN the header and rows carry their fields and line numbers
  rovernav::tools::CsvTable t;
  std::string error;
  CHECK_TEXT(rovernav::tools::read_csv_table(path, &t, &error), error.c_str());
  LONGS_EQUAL(3, t.header.size());
  STRCMP_EQUAL("c", t.header[2].c_str());
  LONGS_EQUAL(2, t.rows.size());
  LONGS_EQUAL(3, t.rows[0].line);
  STRCMP_EQUAL("3", t.rows[0].fields[2].c_str());
  LONGS_EQUAL(5, t.rows[1].line);
  STRCMP_EQUAL("", t.rows[1].fields[1].c_str());
  LONGS_EQUAL(1, rovernav::tools::column_index(t, "b"));
  LONGS_EQUAL(-1, rovernav::tools::column_index(t, "d"));
  // AND a file without text, or none at all, is an error that names it
  f = std::fopen(path.c_str(), "wb");
  std::fputs("\n\r\n", f);
  std::fclose(f);
  CHECK_FALSE(rovernav::tools::read_csv_table(path, &t, &error));
  STRCMP_EQUAL("test_csv_table.csv: empty file", error.c_str());
  std::remove(path.c_str());
  CHECK_FALSE(rovernav::tools::read_csv_table(path, &t, &error));
  STRCMP_CONTAINS("test_csv_table.csv", error.c_str());
}
