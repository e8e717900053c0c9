// Zhang's four cases for D_max and the histogram valley xi.
#include "fsw/config/registration_config.hpp"
#include "fsw/registration/adaptive_threshold.hpp"

// CppUTest last: its leak-detector macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav::registration;

TEST_GROUP(AdaptiveThreshold){};

TEST(AdaptiveThreshold, EachOfZhangsFourCases) {
  const double d = 0.01;  // data resolution D
  const double sigma = 0.002;
  const double xi = 0.05;
  // GIVEN mu below D  THEN the registration is quite good: D_max = mu + 3 sigma
  CHECK_TRUE(threshold_case(0.009, d) == ThresholdCase::kQuiteGood);
  DOUBLES_EQUAL(0.009 + 3 * sigma, next_max_distance_m(ThresholdCase::kQuiteGood, 0.009, sigma, xi),
                1e-15);
  // GIVEN D <= mu < 3D  THEN still good: mu + 2 sigma
  CHECK_TRUE(threshold_case(0.01, d) == ThresholdCase::kStillGood);
  CHECK_TRUE(threshold_case(0.029, d) == ThresholdCase::kStillGood);
  DOUBLES_EQUAL(0.02 + 2 * sigma, next_max_distance_m(ThresholdCase::kStillGood, 0.02, sigma, xi),
                1e-15);
  // GIVEN 3D <= mu < 6D  THEN not too bad: mu + sigma
  CHECK_TRUE(threshold_case(0.03, d) == ThresholdCase::kNotTooBad);
  CHECK_TRUE(threshold_case(0.059, d) == ThresholdCase::kNotTooBad);
  DOUBLES_EQUAL(0.04 + sigma, next_max_distance_m(ThresholdCase::kNotTooBad, 0.04, sigma, xi),
                1e-15);
  // GIVEN mu >= 6D  THEN really bad: xi
  CHECK_TRUE(threshold_case(0.06, d) == ThresholdCase::kReallyBad);
  DOUBLES_EQUAL(xi, next_max_distance_m(ThresholdCase::kReallyBad, 0.5, sigma, xi), 0.0);
}

TEST(AdaptiveThreshold, ValleyAfterTheFirstPeak) {
  // GIVEN well-matched pairs near 0 and a broad hump of wrong pairs further out
  std::uint32_t counts[20] = {10, 60, 90, 70, 30, 8,  3,  2, 5, 12,
                              25, 40, 45, 40, 30, 20, 10, 5, 2, 1};
  // THEN xi is the upper edge of the valley bin (bin 7: smoothed counts fall to bin 7, then rise)
  DOUBLES_EQUAL(8 * 0.001, histogram_valley_m(counts, 20, 0.001), 1e-15);
  // GIVEN a noise bump below a fifth of the highest before the main peak  THEN it is no peak
  std::uint32_t early[12] = {3, 0, 0, 20, 80, 100, 60, 20, 5, 4, 9, 12};
  DOUBLES_EQUAL(10 * 0.002, histogram_valley_m(early, 12, 0.002), 1e-15);
}

TEST(AdaptiveThreshold, NoValleyKeepsTheWholeHistogram) {
  // GIVEN counts that only fall after the peak, or nothing at all  THEN xi is the upper edge
  std::uint32_t falling[8] = {50, 40, 30, 20, 10, 5, 2, 1};
  DOUBLES_EQUAL(8 * 0.01, histogram_valley_m(falling, 8, 0.01), 1e-15);
  std::uint32_t empty[8] = {};
  DOUBLES_EQUAL(8 * 0.01, histogram_valley_m(empty, 8, 0.01), 1e-15);
  std::uint32_t one_bin[1] = {7};
  DOUBLES_EQUAL(0.01, histogram_valley_m(one_bin, 1, 0.01), 1e-15);
}
