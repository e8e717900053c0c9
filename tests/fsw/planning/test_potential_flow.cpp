// The closed-form flow of eqs. (18)-(24): a lone obstacle's boundary is a streamline, and far from
// it the flow is the free stream.
#include <cmath>

#include "fsw/geometry/pose2.hpp"
#include "fsw/planning/potential_flow.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::planning;

namespace {

constexpr int kBoundaryPoints = 360;

// Largest |V . n| / U over kBoundaryPoints points of the boundary of o, and the largest |V| / U
// there (so that the test can show the flow is not trivially zero).
void boundary_normal_flow(const Obstacle& o, double speed, double alpha_rad, double* max_normal,
                          double* max_speed) {
  const ObstacleTerm term = make_term(o, speed, alpha_rad);
  *max_normal = 0.0;
  *max_speed = 0.0;
  for (int k = 0; k < kBoundaryPoints; ++k) {
    const double t = 2.0 * geometry::kPi * (k + 0.5) / kBoundaryPoints;
    const Complex rot = std::polar(1.0, o.tilt_rad);
    const Complex p =
        Complex(o.x_m, o.y_m) + Complex(o.a_m * std::cos(t), o.b_m * std::sin(t)) * rot;
    // Outward normal of the ellipse (x/a)^2 + (y/b)^2 = 1 in its own frame, rotated to the world.
    Complex n = Complex(std::cos(t) / o.a_m, std::sin(t) / o.b_m) * rot;
    n /= std::abs(n);
    const Velocity v = velocity_of(flow_dwdz(&term, 1, p, speed, alpha_rad));
    *max_normal = std::fmax(*max_normal, std::fabs(v.u * n.real() + v.v * n.imag()) / speed);
    *max_speed = std::fmax(*max_speed, std::hypot(v.u, v.v) / speed);
  }
}

}  // namespace

TEST_GROUP(PotentialFlow){};

TEST(PotentialFlow, UniformFlowPointsAlongAlpha) {
  // GIVEN a free stream of speed 2 toward 30 degrees  WHEN (u, v) is read from dw/dz (eq. 24)
  const double alpha = geometry::kPi / 6.0;
  const Velocity v = velocity_of(uniform_dwdz(2.0, alpha));
  // THEN it has that speed and direction
  DOUBLES_EQUAL(2.0 * std::cos(alpha), v.u, 1e-15);
  DOUBLES_EQUAL(2.0 * std::sin(alpha), v.v, 1e-15);
}

TEST(PotentialFlow, CylinderBoundaryIsAStreamline) {
  // GIVEN one cylinder off the origin in a flow at an oblique angle
  const Obstacle c = make_cylinder(1.5, -0.7, 0.4);
  for (const double alpha : {0.0, 0.9, -2.3}) {
    double normal = 0.0;
    double speed = 0.0;
    // WHEN the velocity is evaluated at 360 boundary points
    boundary_normal_flow(c, 1.3, alpha, &normal, &speed);
    // THEN its normal part vanishes (relative to U) while the flow itself does not (2U at the
    // shoulders of a cylinder)
    CHECK(normal < 1e-9);
    DOUBLES_EQUAL(2.0, speed, 1e-3);
  }
}

TEST(PotentialFlow, TiltedEllipseBoundaryIsAStreamline) {
  // GIVEN ellipses of several tilts and aspect ratios, the flow at several angles
  const Obstacle ellipses[] = {make_ellipse(2.0, 1.0, 0.9, 0.3, 0.6),
                               make_ellipse(-1.0, 0.5, 0.5, 0.45, -1.2),
                               make_ellipse(0.0, 0.0, 1.2, 0.05, 2.8)};
  for (const Obstacle& e : ellipses) {
    for (const double alpha : {0.0, 0.4, 1.5707963267948966, -2.0, 3.0}) {
      double normal = 0.0;
      double speed = 0.0;
      // WHEN the velocity of the Joukowski-mapped cylinder (eqs. 20-22) is read at 360 points
      boundary_normal_flow(e, 1.0, alpha, &normal, &speed);
      // THEN no flow crosses the boundary, and the flow along it is substantial
      CHECK(normal < 1e-9);
      CHECK(speed > 0.9);
    }
  }
}

TEST(PotentialFlow, AWrongBranchWouldBreakTheBoundaryCondition) {
  // GIVEN the inner root of the Joukowski inverse (the other sign of the square root)
  const Obstacle e = make_ellipse(0.0, 0.0, 1.0, 0.4, 0.3);
  const double c2 = e.a_m * e.a_m - e.b_m * e.b_m;
  const double r = 0.5 * (e.a_m + e.b_m);
  int outer_ok = 0;
  int inner_outside = 0;
  for (int k = 0; k < kBoundaryPoints; ++k) {
    const double t = 2.0 * geometry::kPi * (k + 0.5) / kBoundaryPoints;
    const Complex zp(1.7 * std::cos(t), 1.1 * std::sin(t));  // outside the ellipse
    Complex s;
    const Complex zeta = joukowski_inverse(zp, c2, &s);
    const Complex inner = 0.5 * (zp - s);
    // THEN the chosen root maps back and lies outside the circle (a + b) / 2; the other is inside
    const Complex back = zeta + c2 / (4.0 * zeta);
    outer_ok += (std::abs(back - zp) < 1e-12 && std::abs(zeta) >= r) ? 1 : 0;
    inner_outside += (std::abs(inner) >= r) ? 1 : 0;
  }
  LONGS_EQUAL(kBoundaryPoints, outer_ok);
  LONGS_EQUAL(0, inner_outside);
}

TEST(PotentialFlow, FarFieldIsTheUniformFlow) {
  // GIVEN a cylinder and a tilted ellipse
  const Obstacle obstacles[] = {make_cylinder(0.3, 0.2, 0.5),
                                make_ellipse(-0.4, 0.1, 0.8, 0.2, 1.1)};
  const double alpha = 0.7;
  for (const Obstacle& o : obstacles) {
    const ObstacleTerm term = make_term(o, 1.0, alpha);
    for (int k = 0; k < 36; ++k) {
      // WHEN the flow is read 1 km away in any direction
      const Complex z = std::polar(1000.0, 2.0 * geometry::kPi * k / 36.0);
      const Velocity v = velocity_of(flow_dwdz(&term, 1, z, 1.0, alpha));
      // THEN it equals the free stream (the disturbance decays as 1/|z|^2: ~1e-6 here)
      DOUBLES_EQUAL(std::cos(alpha), v.u, 2e-6);
      DOUBLES_EQUAL(std::sin(alpha), v.v, 2e-6);
    }
    // AND near the obstacle it does not (the test can fail)
    const Complex near(o.x_m + 1.2 * o.a_m, o.y_m);
    const Velocity v = velocity_of(flow_dwdz(&term, 1, near, 1.0, alpha));
    CHECK(std::hypot(v.u - std::cos(alpha), v.v - std::sin(alpha)) > 0.05);
  }
}

TEST(PotentialFlow, EllipseWithEqualAxesIsTheCylinder) {
  // GIVEN an "ellipse" with a = b  THEN its disturbance equals the cylinder's (eq. 19)
  const ObstacleTerm e = make_term(make_ellipse(1.0, 2.0, 0.5, 0.5, 0.8), 1.0, 0.3);
  const ObstacleTerm c = make_term(make_cylinder(1.0, 2.0, 0.5), 1.0, 0.3);
  for (int k = 0; k < 12; ++k) {
    const Complex z = Complex(1.0, 2.0) + std::polar(0.5 + 0.2 * k, 0.5 * k);
    const Complex de = term_dwdz(e, z);
    const Complex dc = term_dwdz(c, z);
    DOUBLES_EQUAL(dc.real(), de.real(), 1e-12);
    DOUBLES_EQUAL(dc.imag(), de.imag(), 1e-12);
  }
}

TEST(PotentialFlow, DerivativeMatchesThePotential) {
  // GIVEN the ellipse's potential w and its closed-form dw/dz
  const ObstacleTerm t = make_term(make_ellipse(0.2, -0.1, 0.9, 0.35, -0.5), 1.0, 1.9);
  const Complex z(1.4, 0.8);
  const double h = 1e-6;
  // THEN a central difference of w agrees with dw/dz
  const Complex numeric = (term_potential(t, z + h) - term_potential(t, z - h)) / (2.0 * h);
  const Complex analytic = term_dwdz(t, z);
  DOUBLES_EQUAL(analytic.real(), numeric.real(), 1e-7);
  DOUBLES_EQUAL(analytic.imag(), numeric.imag(), 1e-7);
}

TEST(PotentialFlow, StreamFunctionIsConstantOnTheBoundary) {
  // GIVEN a tilted ellipse  THEN Im w is the same at every boundary point (it is a streamline)
  const Obstacle e = make_ellipse(0.5, 0.5, 0.7, 0.25, 0.4);
  const ObstacleTerm t = make_term(e, 1.0, -0.6);
  const Complex rot = std::polar(1.0, e.tilt_rad);
  const double psi0 =
      flow_potential(&t, 1, Complex(e.x_m, e.y_m) + Complex(e.a_m, 0.0) * rot, 1.0, -0.6).imag();
  for (int k = 1; k < 36; ++k) {
    const double s = 2.0 * geometry::kPi * k / 36.0;
    const Complex p =
        Complex(e.x_m, e.y_m) + Complex(e.a_m * std::cos(s), e.b_m * std::sin(s)) * rot;
    DOUBLES_EQUAL(psi0, flow_potential(&t, 1, p, 1.0, -0.6).imag(), 1e-12);
  }
}

TEST(PotentialFlow, ValidatesObstacles) {
  CHECK(obstacle_valid(make_cylinder(0.0, 0.0, 0.1)));
  CHECK(obstacle_valid(make_ellipse(0.0, 0.0, 0.5, 0.5, 0.0)));
  CHECK_FALSE(obstacle_valid(make_cylinder(0.0, 0.0, 0.0)));
  CHECK_FALSE(obstacle_valid(make_cylinder(0.0, 0.0, -1.0)));
  CHECK_FALSE(obstacle_valid(make_ellipse(0.0, 0.0, 0.3, 0.5, 0.0)));  // b > a
  CHECK_FALSE(obstacle_valid(make_ellipse(0.0, 0.0, 0.5, -0.1, 0.0)));
  CHECK_FALSE(obstacle_valid(make_ellipse(NAN, 0.0, 0.5, 0.1, 0.0)));
}
