#include <Eigen/Core>

#include "fsw/stereo/epipolar.hpp"

// CppUTest last: its leak-detection macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav::stereo;

TEST_GROUP(Epipolar){};

TEST(Epipolar, HorizontalSegmentRowsAndSpans) {
  // GIVEN a row segment from x = 10 to 20 on row 5 with 2 rows and 3 columns of tolerance
  const SearchRegion r = segment_region(Eigen::Vector2d(10, 5), Eigen::Vector2d(20, 5), 2, 3);
  int y0 = 0;
  int y1 = 0;
  region_rows(r, &y0, &y1);
  // THEN rows 3..7 are searched, each over columns 7..23
  LONGS_EQUAL(3, y0);
  LONGS_EQUAL(7, y1);
  for (int y = 3; y <= 7; ++y) {
    LONGS_EQUAL(7, region_span(r, y).x_first);
    LONGS_EQUAL(23, region_span(r, y).x_last);
  }
  CHECK(region_span(r, 8).x_first > region_span(r, 8).x_last);
}

TEST(Epipolar, SubpixelRowRoundsToTheNearestRow) {
  // GIVEN a row segment at y = 5.3 and no row tolerance  THEN only row 5 is searched
  const SearchRegion r = segment_region(Eigen::Vector2d(10, 5.3), Eigen::Vector2d(20, 5.3), 0, 0);
  int y0 = 0;
  int y1 = 0;
  region_rows(r, &y0, &y1);
  LONGS_EQUAL(5, y0);
  LONGS_EQUAL(5, y1);
  LONGS_EQUAL(10, region_span(r, 5).x_first);
  LONGS_EQUAL(20, region_span(r, 5).x_last);
}

TEST(Epipolar, SlantedSegmentSpansFollowTheLine) {
  // GIVEN a segment from (0, 0) to (40, 20) (slope 1/2) with 1 row and no column tolerance
  const SearchRegion r = segment_region(Eigen::Vector2d(0, 0), Eigen::Vector2d(40, 20), 1, 0);
  // THEN row 10 holds the line's points with y in [8.5, 11.5]: x in [17, 23]
  const RowSpan s = region_span(r, 10);
  LONGS_EQUAL(17, s.x_first);
  LONGS_EQUAL(23, s.x_last);
  // AND rows past the end are clipped to the segment
  const RowSpan end = region_span(r, 21);
  LONGS_EQUAL(39, end.x_first);
  LONGS_EQUAL(40, end.x_last);
}

TEST(Epipolar, CurveSpansAreTheHullOfItsSegments) {
  // GIVEN a bent polyline (0, 0) - (20, 10) - (40, 10) with 1 row and no column tolerance
  SearchRegion r = segment_region(Eigen::Vector2d(0, 0), Eigen::Vector2d(20, 10), 1, 0);
  r.vertex_px[2] = Eigen::Vector2d(40, 10);
  r.vertex_count = 3;
  int y0 = 0;
  int y1 = 0;
  region_rows(r, &y0, &y1);
  LONGS_EQUAL(-1, y0);
  LONGS_EQUAL(11, y1);
  // THEN row 10 reaches from the slanted segment's x = 17 to the flat one's end
  const RowSpan s = region_span(r, 10);
  LONGS_EQUAL(17, s.x_first);
  LONGS_EQUAL(40, s.x_last);
  // AND row 5 follows the slanted segment only: y in [3.5, 6.5], x in [7, 13]
  const RowSpan mid = region_span(r, 5);
  LONGS_EQUAL(7, mid.x_first);
  LONGS_EQUAL(13, mid.x_last);
  CHECK(region_span(r, 12).x_first > region_span(r, 12).x_last);
}

TEST(Epipolar, RectifiedAndFundamentalAgreeForARectifiedPair) {
  // GIVEN a rectified pair's F (m2^T F m1 = y1 - y2 = 0) and disparities 4..30
  Eigen::Matrix3d f;
  f << 0, 0, 0, 0, 0, -1, 0, 1, 0;
  RectifiedGeometry rect;
  FundamentalGeometry fund;
  CHECK(rect.configure(RectifiedConfig{4.0, 30.0, 0, 0}));
  CHECK(fund.configure(FundamentalConfig{f, 4.0, 30.0, 0, 0}));
  SearchRegion a{};
  SearchRegion b{};
  // WHEN the regions for left pixel (100, 50) and right pixel (80, 50) are built
  CHECK(rect.right_region(Eigen::Vector2d(100, 50), &a));
  CHECK(fund.right_region(Eigen::Vector2d(100, 50), &b));
  // THEN both run along row 50 from x = 70 to 96, and back from 84 to 110
  CHECK(a.vertex_px[0].isApprox(Eigen::Vector2d(70, 50)) &&
        a.vertex_px[1].isApprox(Eigen::Vector2d(96, 50)));
  CHECK(b.vertex_px[0].isApprox(a.vertex_px[0]) && b.vertex_px[1].isApprox(a.vertex_px[1]));
  CHECK(rect.left_region(Eigen::Vector2d(80, 50), &a));
  CHECK(fund.left_region(Eigen::Vector2d(80, 50), &b));
  CHECK(a.vertex_px[0].isApprox(Eigen::Vector2d(84, 50)) &&
        a.vertex_px[1].isApprox(Eigen::Vector2d(110, 50)));
  CHECK(b.vertex_px[0].isApprox(a.vertex_px[0]) && b.vertex_px[1].isApprox(a.vertex_px[1]));
}

TEST(Epipolar, RejectsInvalidConfigurationsAndVerticalLines) {
  RectifiedGeometry rect;
  FundamentalGeometry fund;
  CHECK_FALSE(rect.configure(RectifiedConfig{10.0, 5.0, 0, 0}));
  CHECK_FALSE(fund.configure(FundamentalConfig{Eigen::Matrix3d::Zero(), 0.0, 5.0, 0, 0}));
  // GIVEN an F whose epipolar lines are vertical (x2 = x1)  THEN no region can be built
  Eigen::Matrix3d f;
  f << 0, 0, 1, 0, 0, 0, -1, 0, 0;
  CHECK(fund.configure(FundamentalConfig{f, 0.0, 5.0, 0, 0}));
  SearchRegion r{};
  CHECK_FALSE(fund.right_region(Eigen::Vector2d(10, 10), &r));
}
