#include "tools/plan/random_field.hpp"

#include <cmath>
#include <random>

namespace rovernav::tools::plan {

namespace {

constexpr int kGapSamples = 72;
constexpr int kPlacementTries = 400;

void to_local(const planning::Obstacle& o, double x_m, double y_m, double* u, double* v) {
  const double c = std::cos(o.tilt_rad);
  const double s = std::sin(o.tilt_rad);
  const double dx = x_m - o.x_m;
  const double dy = y_m - o.y_m;
  *u = c * dx + s * dy;
  *v = -s * dx + c * dy;
}

bool inside(const planning::Obstacle& o, double x_m, double y_m) {
  double u, v;
  to_local(o, x_m, y_m, &u, &v);
  return (u / o.a_m) * (u / o.a_m) + (v / o.b_m) * (v / o.b_m) < 1.0;
}

void boundary_point(const planning::Obstacle& o, double t, double* x_m, double* y_m) {
  const double u = o.a_m * std::cos(t);
  const double v = o.b_m * std::sin(t);
  const double c = std::cos(o.tilt_rad);
  const double s = std::sin(o.tilt_rad);
  *x_m = o.x_m + c * u - s * v;
  *y_m = o.y_m + s * u + c * v;
}

// Half extents of the obstacle's axis-aligned bounding box.
void half_extents(const planning::Obstacle& o, double* ex, double* ey) {
  *ex = planning::half_extent_along(o, 1.0, 0.0);
  *ey = planning::half_extent_along(o, 0.0, 1.0);
}

bool gap_at_least(const planning::Obstacle& a, const planning::Obstacle& b, double gap_m) {
  const double centres_m = std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
  if (centres_m - a.a_m - b.a_m >= gap_m) {
    return true;  // even the circumscribed circles are that far apart
  }
  if (centres_m - a.b_m - b.b_m < gap_m) {
    return false;  // even the inscribed circles are nearer
  }
  return gap_between(a, b) >= gap_m;
}

}  // namespace

double distance_to_obstacle(const planning::Obstacle& o, double x_m, double y_m) {
  if (inside(o, x_m, y_m)) {
    return 0.0;
  }
  double u, v;
  to_local(o, x_m, y_m, &u, &v);
  u = std::fabs(u);
  v = std::fabs(v);
  // The nearest boundary point of a point outside lies in the same quadrant and is unique there:
  // golden-section search on the parameter angle.
  auto d2 = [&](double t) {
    const double du = o.a_m * std::cos(t) - u;
    const double dv = o.b_m * std::sin(t) - v;
    return du * du + dv * dv;
  };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 0.0;
  double hi = 0.5 * geometry::kPi;
  double m1 = hi - g * (hi - lo);
  double m2 = lo + g * (hi - lo);
  double f1 = d2(m1);
  double f2 = d2(m2);
  for (int i = 0; i < 40; ++i) {
    if (f1 < f2) {
      hi = m2;
      m2 = m1;
      f2 = f1;
      m1 = hi - g * (hi - lo);
      f1 = d2(m1);
    } else {
      lo = m1;
      m1 = m2;
      f1 = f2;
      m2 = lo + g * (hi - lo);
      f2 = d2(m2);
    }
  }
  return std::sqrt(std::fmin(std::fmin(f1, f2), std::fmin(d2(0.0), d2(0.5 * geometry::kPi))));
}

double gap_between(const planning::Obstacle& a, const planning::Obstacle& b) {
  if (inside(a, b.x_m, b.y_m) || inside(b, a.x_m, a.y_m)) {
    return -1.0;
  }
  // The gap is the smallest distance from a's boundary to b: a coarse scan of a's boundary, then
  // a golden-section refinement around the best sample (the distance is smooth in the angle).
  auto distance_at = [&](double t, bool* in) {
    double x, y;
    boundary_point(a, t, &x, &y);
    *in = *in || inside(b, x, y);
    return distance_to_obstacle(b, x, y);
  };
  bool overlap = false;
  double best_t = 0.0;
  double best_m = INFINITY;
  const double dt = 2.0 * geometry::kPi / kGapSamples;
  for (int k = 0; k < kGapSamples; ++k) {
    const double d = distance_at(k * dt, &overlap);
    if (d < best_m) {
      best_m = d;
      best_t = k * dt;
    }
  }
  if (overlap) {
    return -1.0;
  }
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = best_t - dt;
  double hi = best_t + dt;
  for (int i = 0; i < 30; ++i) {
    const double m1 = hi - g * (hi - lo);
    const double m2 = lo + g * (hi - lo);
    if (distance_at(m1, &overlap) < distance_at(m2, &overlap)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  best_m = std::fmin(best_m, distance_at(0.5 * (lo + hi), &overlap));
  return overlap ? -1.0 : best_m;
}

Field generate_field(std::uint64_t seed, const FieldSpec& spec) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ULL + 0x2545F4914F6CDD1DULL);
  auto uniform = [&rng](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  for (;;) {
    Field field;
    const int n = std::uniform_int_distribution<int>(spec.min_obstacles, spec.max_obstacles)(rng);
    bool complete = true;
    for (int k = 0; k < n && complete; ++k) {
      bool placed = false;
      for (int tries = 0; tries < kPlacementTries && !placed; ++tries) {
        planning::Obstacle o{};
        if (uniform(0.0, 1.0) < 0.4) {
          o = planning::make_cylinder(0.0, 0.0, uniform(spec.min_radius_m, spec.max_radius_m));
        } else {
          const double a = uniform(spec.min_major_m, spec.max_major_m);
          const double b = uniform(spec.min_minor_m, a);
          o = planning::make_ellipse(0.0, 0.0, a, b, uniform(0.0, geometry::kPi));
        }
        double ex, ey;
        half_extents(o, &ex, &ey);
        const double x_lo = ex + spec.min_gap_m;
        const double x_hi = spec.width_m - ex - spec.min_gap_m;
        const double y_lo = ey + spec.min_gap_m;
        const double y_hi = spec.height_m - ey - spec.min_gap_m;
        if (x_lo >= x_hi || y_lo >= y_hi) {
          continue;
        }
        o.x_m = uniform(x_lo, x_hi);
        o.y_m = uniform(y_lo, y_hi);
        placed = true;
        for (const planning::Obstacle& other : field.obstacles) {
          if (!gap_at_least(o, other, spec.min_gap_m)) {
            placed = false;
            break;
          }
        }
        if (placed) {
          field.obstacles.push_back(o);
        }
      }
      complete = placed;
    }
    if (!complete) {
      continue;  // too crowded for this draw: draw the field again
    }
    const bool swap = uniform(0.0, 1.0) < 0.5;
    auto clear_point = [&](double x_lo, double x_hi, double* x, double* y) {
      for (int tries = 0; tries < kPlacementTries; ++tries) {
        *x = uniform(x_lo, x_hi);
        *y = uniform(0.3, spec.height_m - 0.3);
        bool ok = true;
        for (const planning::Obstacle& o : field.obstacles) {
          ok = ok && distance_to_obstacle(o, *x, *y) >= spec.endpoint_clearance_m;
        }
        if (ok) {
          return true;
        }
      }
      return false;
    };
    double sx, sy, gx, gy;
    const double near_lo = 0.3;
    const double near_hi = spec.endpoint_band_m;
    const double far_lo = spec.width_m - spec.endpoint_band_m;
    const double far_hi = spec.width_m - 0.3;
    if (!clear_point(swap ? far_lo : near_lo, swap ? far_hi : near_hi, &sx, &sy) ||
        !clear_point(swap ? near_lo : far_lo, swap ? near_hi : far_hi, &gx, &gy)) {
      continue;
    }
    field.start = geometry::Pose2{sx, sy, uniform(-geometry::kPi, geometry::kPi)};
    field.goal_x_m = gx;
    field.goal_y_m = gy;
    return field;
  }
}

}  // namespace rovernav::tools::plan
