#pragma once
// A smooth random texture that can be sampled at any real position: the synthetic scenes of the
// stereo and range-map tests shift it by known (fractional) disparities.
#include <cmath>
#include <cstdint>
#include <vector>

namespace rovernav::test {

class SyntheticTexture {
 public:
  //! `components` cosines with wavelengths in [min_wavelength_px, max_wavelength_px].
  explicit SyntheticTexture(std::uint32_t seed, int components = 24, double min_wavelength_px = 3.0,
                            double max_wavelength_px = 8.0)
      : state_(seed) {
    const double pi = 3.14159265358979323846;
    for (int k = 0; k < components; ++k) {
      const double wavelength =
          min_wavelength_px + (max_wavelength_px - min_wavelength_px) * next();
      const double angle = pi * next();
      Wave w{};
      w.u = std::cos(angle) * 2.0 * pi / wavelength;
      w.v = std::sin(angle) * 2.0 * pi / wavelength;
      w.phase = 2.0 * pi * next();
      w.amplitude = 1.0;
      waves_.push_back(w);
    }
    scale_ = 100.0 / std::sqrt(static_cast<double>(components) / 2.0) / 2.2;
  }

  //! Intensity at a real position, about 128 +- 100, not clamped.
  double at(double x, double y) const {
    double s = 0.0;
    for (const Wave& w : waves_) {
      s += w.amplitude * std::cos(w.u * x + w.v * y + w.phase);
    }
    return 128.0 + scale_ * s;
  }

  //! The texture rendered into a w x h 8-bit image with pixel (x, y) = at(x + dx, y + dy).
  std::vector<std::uint8_t> render(int w, int h, double dx = 0.0, double dy = 0.0) const {
    std::vector<std::uint8_t> img(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        img[static_cast<std::size_t>(y) * w + x] = to_grey(at(x + dx, y + dy));
      }
    }
    return img;
  }

  static std::uint8_t to_grey(double v) {
    const double r = std::round(v);
    return static_cast<std::uint8_t>(r < 0.0 ? 0.0 : (r > 255.0 ? 255.0 : r));
  }

 private:
  struct Wave {
    double u, v, phase, amplitude;
  };
  double next() {
    state_ = state_ * 1664525U + 1013904223U;
    return static_cast<double>(state_ >> 8) / static_cast<double>(1U << 24);
  }
  std::uint32_t state_;
  std::vector<Wave> waves_;
  double scale_ = 1.0;
};

}  // namespace rovernav::test
