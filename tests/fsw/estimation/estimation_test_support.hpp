#pragma once
// Helpers of the estimation tests: a filter started where a test puts it, and a seeded Gaussian
// source, chi-square quantiles and the true motion of the rover, written independently of the
// code under test.
#include <cmath>
#include <cstdint>
#include <random>

#include "fsw/estimation/estimator.hpp"
#include "fsw/geometry/pose2.hpp"

namespace rovernav::estimation::test {

//! The default filter, started at `believed` with standard deviations sigma_xy_m in X and in Y
//! and sigma_theta_rad in heading, uncorrelated.
inline FilterConfig filter_config_at(const geometry::Pose2& believed, double sigma_xy_m,
                                     double sigma_theta_rad) {
  FilterConfig c = default_filter_config();
  c.initial_pose = believed;
  c.p0_diag =
      Vector3(sigma_xy_m * sigma_xy_m, sigma_xy_m * sigma_xy_m, sigma_theta_rad * sigma_theta_rad);
  return c;
}

//! Seeded standard normal samples (Box-Muller on the standardised mt19937_64, so the sequence is
//! the same with every standard library).
class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : engine_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = uniform();
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * geometry::kPi * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  double uniform() {  // in (0, 1)
    return (static_cast<double>(engine_() >> 11U) + 0.5) * (1.0 / 9007199254740992.0);
  }
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

//! Regularised lower incomplete gamma function P(a, x), by its power series (fine for x near a).
inline double lower_gamma_regularised(double a, double x) {
  if (x <= 0.0) {
    return 0.0;
  }
  double term = 1.0 / a;
  double sum = term;
  for (int n = 1; n < 200000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (term < sum * 1e-17) {
      break;
    }
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * sum;
}

//! Chi-square cumulative distribution with k degrees of freedom.
inline double chi_square_cdf(double x, double k) {
  return lower_gamma_regularised(0.5 * k, 0.5 * x);
}

//! The chi-square value with k degrees of freedom not exceeded with probability p (bisection).
inline double chi_square_quantile(double p, double k) {
  double low = 0.0;
  double high = k + 40.0 * std::sqrt(2.0 * k) + 100.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (low + high);
    if (chi_square_cdf(mid, k) < p) {
      low = mid;
    } else {
      high = mid;
    }
  }
  return 0.5 * (low + high);
}

//! True rover motion for wheel rotations (dl, dr): circle geometry, not the code under test.
inline geometry::Pose2 true_motion(const geometry::Pose2& start, double dphi_left_rad,
                                   double dphi_right_rad, double wheel_radius_m,
                                   double half_base_m) {
  const bool opposite = (dphi_left_rad < 0.0 && dphi_right_rad > 0.0) ||
                        (dphi_left_rad > 0.0 && dphi_right_rad < 0.0);
  const double dtheta_rad = wheel_radius_m * (dphi_right_rad - dphi_left_rad) / (2.0 * half_base_m);
  geometry::Pose2 end = start;
  end.theta_rad = geometry::wrap_angle_rad(start.theta_rad + dtheta_rad);
  if (opposite) {
    return end;  // turn in place
  }
  const double ds_m = wheel_radius_m * (dphi_right_rad + dphi_left_rad) / 2.0;
  if (dtheta_rad == 0.0) {
    end.x_m += ds_m * std::cos(start.theta_rad);
    end.y_m += ds_m * std::sin(start.theta_rad);
    return end;
  }
  const double radius_m = ds_m / dtheta_rad;  // signed: positive turning left
  const double cx = start.x_m - radius_m * std::sin(start.theta_rad);
  const double cy = start.y_m + radius_m * std::cos(start.theta_rad);
  const double theta_end = start.theta_rad + dtheta_rad;
  end.x_m = cx + radius_m * std::sin(theta_end);
  end.y_m = cy - radius_m * std::cos(theta_end);
  return end;
}

}  // namespace rovernav::estimation::test
