#pragma once
// Views of 8-bit grey images and pixel rectangles. Pixel (x, y): x = column, y = row, the integer
// coordinates being pixel centres, row 0 at the top.
#include <cstddef>
#include <cstdint>

namespace rovernav::imaging {

//! A caller-owned 8-bit grey image, row-major without padding.
struct GreyView {
  const std::uint8_t* pixels;
  std::uint16_t width_px;
  std::uint16_t height_px;
  //! The pixel at column x, row y; the caller keeps (x, y) inside the image.
  std::uint8_t at(int x, int y) const {
    return pixels[static_cast<std::size_t>(y) * width_px + static_cast<std::size_t>(x)];
  }
};

//! A half-open pixel rectangle [x0, x1) x [y0, y1).
struct PixelRect {
  std::uint16_t x0_px;
  std::uint16_t y0_px;
  std::uint16_t x1_px;
  std::uint16_t y1_px;
  //! True when the rectangle holds no pixel.
  bool empty() const { return x1_px <= x0_px || y1_px <= y0_px; }
  //! True when (x, y) lies inside.
  bool contains(int x, int y) const { return x >= x0_px && x < x1_px && y >= y0_px && y < y1_px; }
};

}  // namespace rovernav::imaging
