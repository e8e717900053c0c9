#pragma once
// Built-in test of the range-map pipeline: a synthetic rectified pair with a known disparity,
// run through the whole pipeline (wavelet, interest points, correlation, refinement) at boot.
#include <cstddef>
#include <cstdint>

#include "fsw/imaging/image.hpp"
#include "fsw/rangemap/generator.hpp"
#include "fsw/rangemap/range_map.hpp"
#include "fsw/stereo/epipolar.hpp"

namespace rovernav::rangemap {

//! Disparity of the self-check's textured box, in pixels.
constexpr int kSelfCheckDisparityPx = 6;

//! Renders the test pair into `left` and `right` (width * height bytes each).
void render_self_check_pair(std::uint8_t* left, std::uint8_t* right, std::uint16_t width_px,
                            std::uint16_t height_px);
//! The self-check's configuration: the defaults for the size, Level 8, every point refined.
GeneratorConfig self_check_config(std::uint16_t width_px, std::uint16_t height_px);
//! The self-check's search geometry: rectified, disparities 0..16.
stereo::RectifiedConfig self_check_geometry();
//! True when `map` found the box, every box point at its disparity.
bool verify_self_check(const RangeMap& map, std::uint16_t width_px, std::uint16_t height_px);

//! Runs the self-check with `generator` (reconfigured: configure it again afterwards) into
//! `map`, using `left` and `right` as image buffers; true when it passes.
template <class Generator>
bool self_check(Generator* generator, RangeMap* map, std::uint8_t* left, std::uint8_t* right,
                std::uint16_t width_px, std::uint16_t height_px) {
  render_self_check_pair(left, right, width_px, height_px);
  stereo::RectifiedGeometry geometry;
  if (!generator->configure(self_check_config(width_px, height_px)) ||
      !geometry.configure(self_check_geometry())) {
    return false;
  }
  const GenerateStatus status =
      generator->generate(imaging::GreyView{left, width_px, height_px},
                          imaging::GreyView{right, width_px, height_px}, geometry, nullptr, map);
  return status == GenerateStatus::kOk && verify_self_check(*map, width_px, height_px);
}

}  // namespace rovernav::rangemap
