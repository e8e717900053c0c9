#include "fsw/imaging/haar.hpp"

#include "platform/assert.hpp"

namespace rovernav::imaging {

namespace {

static_assert((-3 >> 1) == -2, "the S transform needs an arithmetic right shift (floor)");

std::uint16_t half_up(std::uint16_t n) {
  return static_cast<std::uint16_t>((n + 1U) / 2U);
}

// Size of the region that level `level` splits (level 0: the whole plane).
void region_at(std::uint16_t width, std::uint16_t height, std::uint8_t level, std::uint16_t* w,
               std::uint16_t* h) {
  *w = width;
  *h = height;
  for (std::uint8_t l = 0; l < level; ++l) {
    *w = half_up(*w);
    *h = half_up(*h);
  }
}

// One 1-D S-transform step over n samples at data[0], data[stride], ...: averages to the front,
// differences behind them.
void forward_1d(std::int16_t* data, std::size_t stride, std::uint16_t n, std::int16_t* line) {
  const std::uint16_t pairs = n / 2U;
  const std::uint16_t low = half_up(n);
  for (std::uint16_t k = 0; k < pairs; ++k) {
    const int a = data[(2U * k) * stride];
    const int b = data[(2U * k + 1U) * stride];
    const int d = a - b;
    line[k] = static_cast<std::int16_t>(b + (d >> 1));
    line[low + k] = static_cast<std::int16_t>(d);
  }
  if ((n & 1U) != 0U) {
    line[pairs] = data[(n - 1U) * stride];
  }
  for (std::uint16_t k = 0; k < n; ++k) {
    data[k * stride] = line[k];
  }
}

void inverse_1d(std::int16_t* data, std::size_t stride, std::uint16_t n, std::int16_t* line) {
  const std::uint16_t pairs = n / 2U;
  const std::uint16_t low = half_up(n);
  for (std::uint16_t k = 0; k < pairs; ++k) {
    const int s = data[k * stride];
    const int d = data[(low + k) * stride];
    const int b = s - (d >> 1);
    line[2U * k] = static_cast<std::int16_t>(d + b);
    line[2U * k + 1U] = static_cast<std::int16_t>(b);
  }
  if ((n & 1U) != 0U) {
    line[n - 1U] = data[pairs * stride];
  }
  for (std::uint16_t k = 0; k < n; ++k) {
    data[k * stride] = line[k];
  }
}

}  // namespace

BandRect WaveletPlane::band(std::uint8_t level, Channel channel) const {
  RN_ASSERT(level < levels);
  std::uint16_t w = 0;
  std::uint16_t h = 0;
  region_at(width_px, height_px, level, &w, &h);
  const std::uint16_t lw = half_up(w);
  const std::uint16_t lh = half_up(h);
  switch (channel) {
    case Channel::kVertical:
      return BandRect{lw, 0, static_cast<std::uint16_t>(w - lw), lh};
    case Channel::kHorizontal:
      return BandRect{0, lh, lw, static_cast<std::uint16_t>(h - lh)};
    case Channel::kDiagonal:
    default:
      return BandRect{lw, lh, static_cast<std::uint16_t>(w - lw),
                      static_cast<std::uint16_t>(h - lh)};
  }
}

BandRect WaveletPlane::approximation() const {
  std::uint16_t w = 0;
  std::uint16_t h = 0;
  region_at(width_px, height_px, levels, &w, &h);
  return BandRect{0, 0, w, h};
}

WaveletStatus haar_forward(const GreyView& image, std::uint8_t levels, std::int16_t* coeffs,
                           std::size_t coeff_capacity, std::int16_t* line,
                           std::size_t line_capacity, WaveletPlane* plane) {
  RN_ASSERT(coeffs != nullptr && line != nullptr && plane != nullptr && image.pixels != nullptr);
  if (levels == 0U || levels > config::kWaveletMaxLevels) {
    return WaveletStatus::kBadLevels;
  }
  const std::size_t count = std::size_t{image.width_px} * image.height_px;
  const std::size_t longest = image.width_px > image.height_px ? image.width_px : image.height_px;
  if (count > coeff_capacity || longest > line_capacity) {
    return WaveletStatus::kTooLarge;
  }
  std::uint16_t w = 0;
  std::uint16_t h = 0;
  region_at(image.width_px, image.height_px, static_cast<std::uint8_t>(levels - 1U), &w, &h);
  if (w < 2U || h < 2U) {
    return WaveletStatus::kBadLevels;
  }
  for (std::size_t i = 0; i < count; ++i) {
    coeffs[i] = image.pixels[i];
  }
  const std::size_t stride = image.width_px;
  for (std::uint8_t level = 0; level < levels; ++level) {
    region_at(image.width_px, image.height_px, level, &w, &h);
    for (std::uint16_t j = 0; j < h; ++j) {
      forward_1d(coeffs + j * stride, 1U, w, line);
    }
    for (std::uint16_t i = 0; i < w; ++i) {
      forward_1d(coeffs + i, stride, h, line);
    }
  }
  *plane = WaveletPlane{coeffs, image.width_px, image.height_px, levels};
  return WaveletStatus::kOk;
}

void haar_inverse(const WaveletPlane& plane, std::int16_t* line, std::size_t line_capacity,
                  std::uint8_t* pixels) {
  RN_ASSERT(plane.coeffs != nullptr && line != nullptr && pixels != nullptr);
  RN_ASSERT(line_capacity >= plane.width_px && line_capacity >= plane.height_px);
  const std::size_t stride = plane.width_px;
  for (std::uint8_t k = 0; k < plane.levels; ++k) {
    const std::uint8_t level = static_cast<std::uint8_t>(plane.levels - 1U - k);
    std::uint16_t w = 0;
    std::uint16_t h = 0;
    region_at(plane.width_px, plane.height_px, level, &w, &h);
    for (std::uint16_t i = 0; i < w; ++i) {
      inverse_1d(plane.coeffs + i, stride, h, line);
    }
    for (std::uint16_t j = 0; j < h; ++j) {
      inverse_1d(plane.coeffs + j * stride, 1U, w, line);
    }
  }
  const std::size_t count = std::size_t{plane.width_px} * plane.height_px;
  for (std::size_t i = 0; i < count; ++i) {
    const std::int16_t v = plane.coeffs[i];
    RN_ASSERT(v >= 0 && v <= 255);
    pixels[i] = static_cast<std::uint8_t>(v);
  }
}

}  // namespace rovernav::imaging
