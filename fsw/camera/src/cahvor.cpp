// CAHVOR geometry: projection, unprojection, triangulation and the pair's fundamental matrix.
#include "fsw/camera/cahvor.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "cahvor_internal.hpp"
#include "fsw/config/camera_config.hpp"
#include "platform/assert.hpp"

namespace rovernav::camera {

namespace {

// Radial distortion in terms of s = tan of the angle off O: the observed (distorted) tangent is
// s' = g(s) = s (1 + mu), mu = r0 + r1 s^2 + r2 s^4 (Gennery's tau = s^2).
double distort_tan(const Eigen::Vector3d& r, double s) {
  const double s2 = s * s;
  return s * (1.0 + r(0) + r(1) * s2 + r(2) * s2 * s2);
}

double distort_tan_slope(const Eigen::Vector3d& r, double s) {
  const double s2 = s * s;
  return 1.0 + r(0) + 3.0 * r(1) * s2 + 5.0 * r(2) * s2 * s2;
}

// Solves g(s) = s_observed for s in [0, s_fold): Newton steps safeguarded by bisection (a step
// leaving the bracket or shrinking it too slowly bisects instead), so a root stays bracketed.
bool undistort_tan(const Eigen::Vector3d& r, double fold_tau, double s_observed, double* s_out) {
  const double s_fold = std::sqrt(fold_tau);
  double lo = 0.0;
  double hi = s_fold;
  if (std::isinf(s_fold)) {
    // No fold: bracket the root within a factor of two by doubling from 1.
    hi = 1.0;
    constexpr std::uint32_t kMaxDoublings = 64;
    for (std::uint32_t i = 0; i < kMaxDoublings && distort_tan(r, hi) < s_observed; ++i) {
      lo = hi;
      hi *= 2.0;
    }
  }
  if (!(distort_tan(r, hi) >= s_observed)) {
    return false;  // the pixel lies beyond the field the distortion maps monotonically
  }
  double s = (s_observed > lo && s_observed < hi) ? s_observed : 0.5 * (lo + hi);
  double step = hi - lo;
  double previous_step = step;
  for (std::uint32_t i = 0; i < config::kUnprojectMaxIterations; ++i) {
    const double residual = distort_tan(r, s) - s_observed;
    if (residual == 0.0) {
      *s_out = s;
      return true;
    }
    if (residual < 0.0) {
      lo = s;
    } else {
      hi = s;
    }
    const double slope = distort_tan_slope(r, s);
    const double newton = s - residual / slope;
    const bool newton_ok = slope > 0.0 && newton > lo && newton < hi &&
                           std::fabs(2.0 * residual) <= std::fabs(previous_step * slope);
    previous_step = step;
    if (newton_ok) {
      step = newton - s;
      s = newton;
    } else {
      step = 0.5 * (hi - lo);
      s = lo + step;
    }
    if (std::fabs(step) <= config::kUnprojectTolerance * (1.0 + s)) {
      *s_out = s;
      return true;
    }
  }
  return false;
}

}  // namespace

namespace internal {

double fold_tau(const Eigen::Vector3d& r) {
  // Smallest positive root of dg/ds = k1 + 3 r1 tau + 5 r2 tau^2 (tau = s^2); past it the
  // distortion folds back and pixels no longer map to unique rays.
  const double inf = std::numeric_limits<double>::infinity();
  const double k1 = 1.0 + r(0);
  const double b = 3.0 * r(1);
  const double a = 5.0 * r(2);
  if (!(k1 > 0.0)) {
    return 0.0;
  }
  if (a == 0.0) {
    return (b < 0.0) ? -k1 / b : inf;
  }
  const double disc = b * b - 4.0 * a * k1;
  if (disc < 0.0) {
    return inf;
  }
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  const double roots[2] = {(q != 0.0) ? q / a : 0.0, (q != 0.0) ? k1 / q : 0.0};
  double best = inf;
  for (double root : roots) {
    if (root > 0.0 && root < best) {
      best = root;
    }
  }
  return best;
}

}  // namespace internal

double fold_limit_tau(const Cahvor& m) {
  return internal::fold_tau(m.r);
}

bool project(const Cahvor& m, const Eigen::Vector3d& point, Eigen::Vector2d* pixel) {
  return project(m, internal::fold_tau(m.r), point, pixel);
}

bool project(const Cahvor& m, double fold_tau, const Eigen::Vector3d& point,
             Eigen::Vector2d* pixel) {
  RN_ASSERT(pixel != nullptr);
  const Eigen::Vector3d d = point - m.c;
  const double zeta = d.dot(m.o);
  if (!(zeta > 0.0)) {
    return false;
  }
  // Gennery's distortion: P' = P + mu lambda, lambda the part of P - C perpendicular to O.
  const Eigen::Vector3d lambda = d - zeta * m.o;
  const double tau = lambda.squaredNorm() / (zeta * zeta);
  if (!(tau < fold_tau)) {
    return false;
  }
  const double mu = m.r(0) + m.r(1) * tau + m.r(2) * tau * tau;
  const Eigen::Vector3d distorted = d + mu * lambda;
  const double alpha = distorted.dot(m.a);
  if (!(alpha > 0.0)) {
    return false;
  }
  // CAHV: x = (P' - C) . H / (P' - C) . A, y likewise with V.
  *pixel = Eigen::Vector2d(distorted.dot(m.h) / alpha, distorted.dot(m.v) / alpha);
  return true;
}

bool in_image(const Cahvor& m, const Eigen::Vector2d& pixel) {
  return pixel.x() >= -0.5 && pixel.x() < m.width_px - 0.5 && pixel.y() >= -0.5 &&
         pixel.y() < m.height_px - 0.5;
}

bool unproject(const Cahvor& m, const Eigen::Vector2d& pixel, Eigen::Vector3d* origin,
               Eigen::Vector3d* unit_direction) {
  return unproject(m, internal::fold_tau(m.r), pixel, origin, unit_direction);
}

bool unproject(const Cahvor& m, double fold_tau, const Eigen::Vector2d& pixel,
               Eigen::Vector3d* origin, Eigen::Vector3d* unit_direction) {
  RN_ASSERT(origin != nullptr && unit_direction != nullptr);
  // The CAHV ray is perpendicular to both planes (H - x A) . d = 0 and (V - y A) . d = 0.
  Eigen::Vector3d ray = (m.h - pixel.x() * m.a).cross(m.v - pixel.y() * m.a);
  const double ray_norm = ray.norm();
  if (!(ray_norm > 0.0)) {
    return false;
  }
  ray /= ray_norm;
  if (ray.dot(m.a) < 0.0) {
    ray = -ray;
  }
  const double omega = ray.dot(m.o);
  if (!(omega > 0.0)) {
    return false;
  }
  const Eigen::Vector3d along_o = omega * m.o;
  const Eigen::Vector3d lambda_observed = ray - along_o;
  const double s_observed = lambda_observed.norm() / omega;
  Eigen::Vector3d direction = ray;
  if (s_observed > 0.0) {
    double s = 0.0;
    if (!undistort_tan(m.r, fold_tau, s_observed, &s)) {
      return false;
    }
    direction = along_o + (s / s_observed) * lambda_observed;
  }
  *origin = m.c;
  *unit_direction = direction.normalized();
  return true;
}

bool triangulate(const Cahvor& left, const Cahvor& right, const Eigen::Vector2d& left_px,
                 const Eigen::Vector2d& right_px, Eigen::Vector3d* point, double* ray_gap_m) {
  RN_ASSERT(point != nullptr && ray_gap_m != nullptr);
  Eigen::Vector3d p1;
  Eigen::Vector3d u1;
  Eigen::Vector3d p2;
  Eigen::Vector3d u2;
  if (!unproject(left, left_px, &p1, &u1) || !unproject(right, right_px, &p2, &u2)) {
    return false;
  }
  // Closest approach of p1 + t1 u1 and p2 + t2 u2 (unit directions): the normal equations of
  // |p1 + t1 u1 - p2 - t2 u2|^2 have the determinant 1 - (u1 . u2)^2 = sin^2 of the ray angle.
  const Eigen::Vector3d w = p1 - p2;
  const double b = u1.dot(u2);
  const double d = u1.dot(w);
  const double e = u2.dot(w);
  const double sin2 = 1.0 - b * b;
  if (!(sin2 > config::kTriangulateMinSinAngle * config::kTriangulateMinSinAngle)) {
    return false;
  }
  const double t1 = (b * e - d) / sin2;
  const double t2 = (e - b * d) / sin2;
  if (!(t1 > 0.0 && t2 > 0.0)) {
    return false;
  }
  const Eigen::Vector3d q1 = p1 + t1 * u1;
  const Eigen::Vector3d q2 = p2 + t2 * u2;
  *point = 0.5 * (q1 + q2);
  *ray_gap_m = (q1 - q2).norm();
  return true;
}

Cahvor cahvor_from_pinhole(const PinholeSpec& spec) {
  constexpr double kUnitTol = 1e-6;
  RN_ASSERT(std::fabs(spec.axis.norm() - 1.0) < kUnitTol);
  RN_ASSERT(std::fabs(spec.right.norm() - 1.0) < kUnitTol);
  RN_ASSERT(std::fabs(spec.down.norm() - 1.0) < kUnitTol);
  RN_ASSERT(std::fabs(spec.axis.dot(spec.right)) < kUnitTol);
  RN_ASSERT(std::fabs(spec.axis.dot(spec.down)) < kUnitTol);
  Cahvor m;
  m.c = spec.centre_m;
  m.a = spec.axis;
  m.h = spec.fx_px * spec.right + spec.cx_px * spec.axis;
  m.v = spec.fy_px * spec.down + spec.cy_px * spec.axis;
  m.o = spec.axis;
  m.r = Eigen::Vector3d(spec.r0, spec.r1, spec.r2);
  m.width_px = spec.width_px;
  m.height_px = spec.height_px;
  return m;
}

double baseline_m(const Cahvor& left, const Cahvor& right) {
  return (right.c - left.c).norm();
}

LinearIntrinsics linear_intrinsics(const Cahvor& m) {
  return LinearIntrinsics{m.a.cross(m.h).norm(), m.a.cross(m.v).norm(), m.a.dot(m.h), m.a.dot(m.v)};
}

bool stereo_pair_valid(const Cahvor& left, const Cahvor& right) {
  return validate_cahvor(left) == ParseStatus::kOk && validate_cahvor(right) == ParseStatus::kOk &&
         left.width_px == right.width_px && left.height_px == right.height_px &&
         baseline_m(left, right) > 0.0;
}

void nominal_stereo_pair(Cahvor* left, Cahvor* right) {
  RN_ASSERT(left != nullptr && right != nullptr);
  const double c = std::cos(config::kCameraPitchDownRad);
  const double s = std::sin(config::kCameraPitchDownRad);
  PinholeSpec spec;
  spec.axis = Eigen::Vector3d(c, 0.0, -s);
  spec.right = Eigen::Vector3d(0.0, -1.0, 0.0);  // image right is the rover's -y
  spec.down = Eigen::Vector3d(-s, 0.0, -c);
  spec.fx_px = config::kCameraFocalPx;
  spec.fy_px = config::kCameraFocalPx;
  spec.cx_px = 0.5 * (config::kFlightImageWidthPx - 1);
  spec.cy_px = 0.5 * (config::kFlightImageHeightPx - 1);
  spec.r0 = config::kCameraRadialR0;
  spec.r1 = config::kCameraRadialR1;
  spec.r2 = config::kCameraRadialR2;
  spec.width_px = config::kFlightImageWidthPx;
  spec.height_px = config::kFlightImageHeightPx;
  const double half_baseline_m = 0.5 * config::kStereoBaselineM;
  spec.centre_m =
      Eigen::Vector3d(config::kCameraMountForwardM, half_baseline_m, config::kCameraMountHeightM);
  *left = cahvor_from_pinhole(spec);
  spec.centre_m =
      Eigen::Vector3d(config::kCameraMountForwardM, -half_baseline_m, config::kCameraMountHeightM);
  *right = cahvor_from_pinhole(spec);
}

}  // namespace rovernav::camera
