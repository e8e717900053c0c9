#pragma once
// Deterministic random numbers for the simulator: std::mt19937_64 (its output sequence is fixed by
// the standard) with our own uniform and normal transforms, because the std distributions may
// differ between library versions. Lattice hashing (splitmix64) gives procedural textures.
#include <cmath>
#include <cstdint>
#include <random>

namespace rovernav::sim {

//! A seeded stream of uniform and normal draws, identical on every run for one seed.
class Rng {
 public:
  //! A stream for `seed`.
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  //! Uniform in [0, 1), 53 random bits.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  //! Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

  //! Normal with `mean` and standard deviation `sd` (Box-Muller, one value per call).
  double normal(double mean, double sd) {
    double u1 = uniform01();
    while (u1 <= 0.0) {
      u1 = uniform01();
    }
    const double u2 = uniform01();
    constexpr double kTwoPi = 6.283185307179586;
    return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
  }

  //! Raw 64-bit output.
  std::uint64_t next() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

//! splitmix64 finaliser: a well-mixed 64-bit hash of `x`.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

//! A hash of a seed and two lattice coordinates, mapped to [-1, 1).
inline double lattice_value(std::uint64_t seed, std::int64_t ix, std::int64_t iy) {
  const std::uint64_t h =
      mix64(seed ^ mix64(static_cast<std::uint64_t>(ix) * 0xD1B54A32D192ED03ull ^
                         static_cast<std::uint64_t>(iy) * 0xABC98388FB8FAC03ull));
  return static_cast<double>(h >> 11) * 0x1.0p-52 - 1.0;
}

//! Smooth value noise in [-1, 1] at (x, y) in lattice units (smoothstep between lattice values).
inline double value_noise(std::uint64_t seed, double x, double y) {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx);
  const auto iy = static_cast<std::int64_t>(fy);
  const double tx = x - fx;
  const double ty = y - fy;
  const double sx = tx * tx * (3.0 - 2.0 * tx);
  const double sy = ty * ty * (3.0 - 2.0 * ty);
  const double v00 = lattice_value(seed, ix, iy);
  const double v10 = lattice_value(seed, ix + 1, iy);
  const double v01 = lattice_value(seed, ix, iy + 1);
  const double v11 = lattice_value(seed, ix + 1, iy + 1);
  const double a = v00 + (v10 - v00) * sx;
  const double b = v01 + (v11 - v01) * sx;
  return a + (b - a) * sy;
}

}  // namespace rovernav::sim
