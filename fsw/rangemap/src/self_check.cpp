#include "fsw/rangemap/self_check.hpp"

#include <cmath>

#include "platform/assert.hpp"

namespace rovernav::rangemap {

namespace {

std::uint32_t hash(std::uint32_t x, std::uint32_t y) {
  std::uint32_t h = x * 73856093U ^ y * 19349663U;
  h ^= h >> 13;
  h *= 0x5bd1e995U;
  h ^= h >> 15;
  return h;
}

// Scene: a box of strong texture (the middle third) in front of faintly textured ground.
bool in_box(int u, int y, std::uint16_t w, std::uint16_t h) {
  return u >= w / 3 && u < 2 * w / 3 && y >= h / 4 && y < h / 2;
}

std::uint8_t scene(int u, int y, std::uint16_t w, std::uint16_t h) {
  const std::uint32_t v = hash(static_cast<std::uint32_t>(u), static_cast<std::uint32_t>(y));
  return static_cast<std::uint8_t>(in_box(u, y, w, h) ? 30U + v % 200U : 120U + v % 6U);
}

}  // namespace

void render_self_check_pair(std::uint8_t* left, std::uint8_t* right, std::uint16_t width_px,
                            std::uint16_t height_px) {
  RN_ASSERT(left != nullptr && right != nullptr);
  constexpr int kGroundDisparityPx = 2;
  for (int y = 0; y < height_px; ++y) {
    for (int x = 0; x < width_px; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width_px + static_cast<std::size_t>(x);
      left[i] = scene(x, y, width_px, height_px);
      const int u = x + kSelfCheckDisparityPx;
      right[i] = in_box(u, y, width_px, height_px)
                     ? scene(u, y, width_px, height_px)
                     : scene(x + kGroundDisparityPx, y, width_px, height_px);
    }
  }
}

GeneratorConfig self_check_config(std::uint16_t width_px, std::uint16_t height_px) {
  GeneratorConfig config = default_generator_config(width_px, height_px);
  config.final_step_px = 8;
  config.refine_all = true;
  return config;
}

stereo::RectifiedConfig self_check_geometry() {
  return stereo::RectifiedConfig{0.0, 16.0, 0, 0};
}

bool verify_self_check(const RangeMap& map, std::uint16_t width_px, std::uint16_t height_px) {
  std::size_t on_box = 0;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const RangePoint& p = map.at(i);
    if (in_box(p.xl_px - 4, p.yl_px, width_px, height_px) &&
        in_box(p.xl_px + 4, p.yl_px, width_px, height_px)) {
      ++on_box;
      if (std::fabs(static_cast<double>(p.xl_px) - p.xr.to_double() - kSelfCheckDisparityPx) >
          0.5) {
        return false;
      }
    }
  }
  return on_box > 0U;
}

}  // namespace rovernav::rangemap
