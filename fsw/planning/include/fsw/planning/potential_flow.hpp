#pragma once
// The analytic potential flow of paper section 5.2 (eqs. (18)-(24)), after Feder and Slotine
// 1997: the world is the complex plane z = X + iY; a uniform flow toward the goal plus, for each
// obstacle, the closed-form disturbance that makes that obstacle's boundary a streamline when it
// is alone. Superposing the disturbances is exact for one obstacle and approximate for several
// (the planner's guard covers the difference; see planner.hpp). Header-only, no heap.
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>

namespace rovernav::planning {

using Complex = std::complex<double>;

//! Shape of an obstacle.
enum class ObstacleKind : std::uint8_t { kCylinder = 0, kEllipse = 1 };

//! An obstacle in the world frame: a cylinder of radius a_m, or an ellipse with semi-axes
//! a_m >= b_m whose major axis is tilted tilt_rad counter-clockwise from +X.
struct Obstacle {
  ObstacleKind kind;
  double x_m;
  double y_m;
  double a_m;
  double b_m;  //!< equals a_m for a cylinder
  double tilt_rad;
};

//! Velocity of the flow, world frame (eq. (24): u - iv = dw/dz).
struct Velocity {
  double u;
  double v;
};

//! True when the numbers describe a usable obstacle (finite, sizes > 0, b <= a for an ellipse).
inline bool obstacle_valid(const Obstacle& o) {
  const bool finite = std::isfinite(o.x_m) && std::isfinite(o.y_m) && std::isfinite(o.a_m) &&
                      std::isfinite(o.b_m) && std::isfinite(o.tilt_rad);
  if (!finite || !(o.a_m > 0.0)) {
    return false;
  }
  if (o.kind == ObstacleKind::kCylinder) {
    return true;
  }
  return o.kind == ObstacleKind::kEllipse && o.b_m > 0.0 && o.b_m <= o.a_m;
}

//! A cylinder of radius r_m at (x_m, y_m).
inline Obstacle make_cylinder(double x_m, double y_m, double r_m) {
  return Obstacle{ObstacleKind::kCylinder, x_m, y_m, r_m, r_m, 0.0};
}

//! An ellipse with semi-axes a_m >= b_m, major axis tilted tilt_rad from +X.
inline Obstacle make_ellipse(double x_m, double y_m, double a_m, double b_m, double tilt_rad) {
  return Obstacle{ObstacleKind::kEllipse, x_m, y_m, a_m, b_m, tilt_rad};
}

//! The cosine and sine of an obstacle's tilt. Every geometry test and flow term rotates into the
//! obstacle's frame, so the obstacle list computes them once, when it stores the obstacle.
struct Tilt {
  double cos_tilt;
  double sin_tilt;
};

//! The tilt of o as its cosine and sine.
inline Tilt tilt_of(const Obstacle& o) {
  return Tilt{std::cos(o.tilt_rad), std::sin(o.tilt_rad)};
}

//! How far the obstacle reaches from its centre along the unit direction (ex, ey): half its width
//! projected on that direction (along (1, 0) and (0, 1), the half extents of its bounding box).
inline double half_extent_along(const Obstacle& o, const Tilt& tilt, double ex, double ey) {
  const double major = tilt.cos_tilt * ex + tilt.sin_tilt * ey;
  const double minor = -tilt.sin_tilt * ex + tilt.cos_tilt * ey;
  return std::sqrt(o.a_m * o.a_m * major * major + o.b_m * o.b_m * minor * minor);
}

//! half_extent_along() with the tilt's cosine and sine computed here.
inline double half_extent_along(const Obstacle& o, double ex, double ey) {
  return half_extent_along(o, tilt_of(o), ex, ey);
}

//! The obstacle grown by margin_m on both semi-axes (it contains the true offset curve).
inline Obstacle inflated(const Obstacle& o, double margin_m) {
  Obstacle g = o;
  g.a_m += margin_m;
  g.b_m = (o.kind == ObstacleKind::kCylinder) ? g.a_m : o.b_m + margin_m;
  return g;
}

//! A point in the obstacle's own frame scaled to its unit circle: |q| < 1 is inside. The rotation
//! by e^{-i tilt} is written out term by term as the complex product rounds it.
inline Complex unit_frame(const Obstacle& o, const Tilt& tilt, double x_m, double y_m) {
  const double dx_m = x_m - o.x_m;
  const double dy_m = y_m - o.y_m;
  const double along_m = dx_m * tilt.cos_tilt + dy_m * tilt.sin_tilt;
  const double across_m = dy_m * tilt.cos_tilt - dx_m * tilt.sin_tilt;
  return Complex(along_m / o.a_m, across_m / o.b_m);
}

//! unit_frame() with the tilt's cosine and sine computed here.
inline Complex unit_frame(const Obstacle& o, double x_m, double y_m) {
  return unit_frame(o, tilt_of(o), x_m, y_m);
}

//! (x'/a)^2 + (y'/b)^2 of a point in the obstacle's frame: < 1 inside, 1 on the boundary.
inline double normalized_radius_sq(const Obstacle& o, const Tilt& tilt, double x_m, double y_m) {
  return std::norm(unit_frame(o, tilt, x_m, y_m));
}

//! normalized_radius_sq() with the tilt's cosine and sine computed here.
inline double normalized_radius_sq(const Obstacle& o, double x_m, double y_m) {
  return normalized_radius_sq(o, tilt_of(o), x_m, y_m);
}

//! True when the point is strictly inside the obstacle.
inline bool contains(const Obstacle& o, const Tilt& tilt, double x_m, double y_m) {
  return normalized_radius_sq(o, tilt, x_m, y_m) < 1.0;
}

//! contains() with the tilt's cosine and sine computed here.
inline bool contains(const Obstacle& o, double x_m, double y_m) {
  return contains(o, tilt_of(o), x_m, y_m);
}

//! dw/dz of the uniform flow of speed U toward angle alpha, w = U z e^{-i alpha}: eq. (18), (23).
inline Complex uniform_dwdz(double speed, double alpha_rad) {
  return speed * std::polar(1.0, -alpha_rad);
}

//! The inverse of the Joukowski map z' = zeta + c^2 / (4 zeta) (eq. (20)):
//! zeta = (z' + sqrt(z'^2 - c^2)) / 2, eq. (22), on the branch with |zeta| >= (a + b) / 2.
//! Of the two roots (their product is c^2/4 <= ((a+b)/2)^2) the outer one is the one whose
//! square root points the same way as z' (|z'+s|^2 - |z'-s|^2 = 4 Re(conj(z') s)); `root`
//! receives that s, which the derivative needs.
inline Complex joukowski_inverse(Complex zp, double c2, Complex* root) {
  Complex s = std::sqrt(zp * zp - c2);
  if ((std::conj(zp) * s).real() < 0.0) {
    s = -s;
  }
  if (root != nullptr) {
    *root = s;
  }
  return 0.5 * (zp + s);
}

//! Per-obstacle constants of the disturbance for one free-stream direction (computed once per
//! planning iteration, used at every evaluation point).
struct ObstacleTerm {
  Complex z0;   //!< centre
  Complex rot;  //!< e^{-i tilt}
  Complex k;    //!< strength: U r^2 e^{i alpha} (cylinder), U (R^2 e^{i a'} - c^2/4 e^{-i a'})
  double c2;    //!< a^2 - b^2 (0 for a cylinder)
  bool ellipse;
};

//! The constants of obstacle o's disturbance in a uniform flow U toward alpha; `stream` is
//! e^{i alpha}, the same for every obstacle of one iteration.
inline ObstacleTerm make_term(const Obstacle& o, const Tilt& tilt, double speed, double alpha_rad,
                              Complex stream) {
  ObstacleTerm t{};
  t.z0 = Complex(o.x_m, o.y_m);
  if (o.kind == ObstacleKind::kCylinder) {
    // eq. (19): w = U (z e^{-i alpha} + r^2 e^{i alpha} / (z - z0))
    t.rot = Complex(1.0, 0.0);
    t.k = speed * o.a_m * o.a_m * stream;
    t.c2 = 0.0;
    t.ellipse = false;
    return t;
  }
  // eq. (21): in the zeta plane the ellipse is a cylinder of radius R = (a + b) / 2 in a free
  // stream at alpha' = alpha - tilt. Its potential minus the free stream is
  // U (R^2 e^{i alpha'} - c^2/4 e^{-i alpha'}) / zeta, since zeta - z' = -c^2 / (4 zeta).
  const double r = 0.5 * (o.a_m + o.b_m);
  const double c2 = (o.a_m - o.b_m) * (o.a_m + o.b_m);
  const Complex local = std::polar(1.0, alpha_rad - o.tilt_rad);
  t.rot = Complex(tilt.cos_tilt, -tilt.sin_tilt);
  t.k = speed * (r * r * local - 0.25 * c2 * std::conj(local));
  t.c2 = c2;
  t.ellipse = true;
  return t;
}

//! make_term() with the tilt and the free stream's direction computed here.
inline ObstacleTerm make_term(const Obstacle& o, double speed, double alpha_rad) {
  return make_term(o, tilt_of(o), speed, alpha_rad, std::polar(1.0, alpha_rad));
}

//! The disturbance's potential w_i(z) (its imaginary part adds to the stream function).
inline Complex term_potential(const ObstacleTerm& t, Complex z) {
  if (!t.ellipse) {
    const Complex d = z - t.z0;
    return (std::norm(d) > 0.0) ? t.k / d : Complex(0.0, 0.0);
  }
  const Complex zeta = joukowski_inverse((z - t.z0) * t.rot, t.c2, nullptr);
  return (std::norm(zeta) > 0.0) ? t.k / zeta : Complex(0.0, 0.0);
}

//! The disturbance's dw_i/dz. Singular only inside the obstacle (its centre or foci); there it
//! returns 0 so that callers never see a non-finite number.
inline Complex term_dwdz(const ObstacleTerm& t, Complex z) {
  if (!t.ellipse) {
    const Complex d = z - t.z0;
    const Complex d2 = d * d;
    return (std::norm(d2) > 0.0) ? -t.k / d2 : Complex(0.0, 0.0);
  }
  // d/dz (k / zeta) = -k / zeta^2 * dzeta/dz' * dz'/dz, dzeta/dz' = zeta / s, dz'/dz = e^{-i tilt}
  Complex s;
  const Complex zeta = joukowski_inverse((z - t.z0) * t.rot, t.c2, &s);
  const Complex den = zeta * s;
  return (std::norm(den) > 0.0) ? -t.k * t.rot / den : Complex(0.0, 0.0);
}

//! u - iv = dw/dz of the free stream plus every obstacle's disturbance at z (superposition).
inline Complex flow_dwdz(const ObstacleTerm* terms, std::size_t count, Complex z, double speed,
                         double alpha_rad) {
  Complex dwdz = uniform_dwdz(speed, alpha_rad);
  for (std::size_t i = 0; i < count; ++i) {
    dwdz += term_dwdz(terms[i], z);
  }
  return dwdz;
}

//! Eq. (24): u = Re(dw/dz), v = -Im(dw/dz).
inline Velocity velocity_of(Complex dwdz) {
  return Velocity{dwdz.real(), -dwdz.imag()};
}

//! The complex potential w(z) of the free stream plus every disturbance; Im w is the stream
//! function, whose level lines are the streamlines (for plots).
inline Complex flow_potential(const ObstacleTerm* terms, std::size_t count, Complex z, double speed,
                              double alpha_rad) {
  Complex w = speed * z * std::polar(1.0, -alpha_rad);
  for (std::size_t i = 0; i < count; ++i) {
    w += term_potential(terms[i], z);
  }
  return w;
}

}  // namespace rovernav::planning
