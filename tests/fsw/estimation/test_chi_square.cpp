#include <cmath>

#include "estimation_test_support.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav::estimation::test;

TEST_GROUP(ChiSquareQuantile){};

TEST(ChiSquareQuantile, MatchesTabulatedValues) {
  // GIVEN the test helper that sets the NEES interval  THEN it reproduces the tables
  DOUBLES_EQUAL(0.2158, chi_square_quantile(0.025, 3.0), 1e-4);
  DOUBLES_EQUAL(9.3484, chi_square_quantile(0.975, 3.0), 1e-4);
  DOUBLES_EQUAL(16.266, chi_square_quantile(0.999, 3.0), 1e-3);
  DOUBLES_EQUAL(3.8415, chi_square_quantile(0.95, 1.0), 1e-4);
  DOUBLES_EQUAL(124.342, chi_square_quantile(0.95, 100.0), 1e-3);
}

TEST(ChiSquareQuantile, AgreesWithWilsonHilfertyForManyDof) {
  // GIVEN 1200 dof (400 runs x 3)  THEN the quantiles agree with Wilson-Hilferty to 1e-4
  const double k = 1200.0;
  const double z975 = 1.959963985;
  const double c = 2.0 / (9.0 * k);
  const double wh_high = k * std::pow(1.0 - c + z975 * std::sqrt(c), 3.0);
  const double wh_low = k * std::pow(1.0 - c - z975 * std::sqrt(c), 3.0);
  DOUBLES_EQUAL(wh_high, chi_square_quantile(0.975, k), 1e-4 * k);
  DOUBLES_EQUAL(wh_low, chi_square_quantile(0.025, k), 1e-4 * k);
}

TEST(ChiSquareQuantile, GaussianHasUnitVariance) {
  // GIVEN the seeded Gaussian source  THEN 20000 samples have mean ~0 and variance ~1
  Gaussian g(7);
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double v = g();
    sum += v;
    sum2 += v * v;
  }
  DOUBLES_EQUAL(0.0, sum / n, 0.03);
  DOUBLES_EQUAL(1.0, sum2 / n, 0.03);
}
