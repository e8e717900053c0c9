#pragma once
// Integer 2-D Haar wavelet decomposition (paper section 2.1.1; Stollnitz et al. 1996), the
// reversible "S transform" form: per pair (a, b) the average s = floor((a + b) / 2) and the
// difference d = a - b. Every coefficient fits int16 at any level and the inverse is exact.
//
// Layout (Mallat): the plane has the image's size; level 0 splits the whole plane into LL | V on
// the upper rows and H | D on the lower rows, level l + 1 splits level l's LL again. An odd
// length leaves its last sample in the low band. Channels: V = differences along x (vertical
// features), H = differences along y (horizontal features), D = both.
#include <cstddef>
#include <cstdint>

#include "fsw/config/rangemap_config.hpp"
#include "fsw/imaging/image.hpp"

namespace rovernav::imaging {

//! The three detail channels of eq. (1).
enum class Channel : std::uint8_t { kHorizontal = 0, kVertical = 1, kDiagonal = 2 };
constexpr std::size_t kChannelCount = 3;

//! Where one band lies in the coefficient plane (coefficient units).
struct BandRect {
  std::uint16_t x0;
  std::uint16_t y0;
  std::uint16_t width;
  std::uint16_t height;
};

//! A decomposition held in a caller-owned int16 plane of width_px x height_px coefficients.
struct WaveletPlane {
  std::int16_t* coeffs;
  std::uint16_t width_px;
  std::uint16_t height_px;
  std::uint8_t levels;
  //! The band of `channel` at `level` (0 = finest); level < levels.
  BandRect band(std::uint8_t level, Channel channel) const;
  //! The low-pass (average) band left after the last level.
  BandRect approximation() const;
  //! Coefficient at column i, row j of the plane.
  std::int16_t at(std::uint32_t i, std::uint32_t j) const { return coeffs[j * width_px + i]; }
};

//! Why a decomposition was refused.
enum class WaveletStatus : std::uint8_t {
  kOk = 0,
  kBadLevels = 1,  //!< levels is 0, above kWaveletMaxLevels, or the image is too small
  kTooLarge = 2,   //!< the coefficient or line buffer is smaller than the image needs
};

//! Decomposes `image` into `levels` levels in `coeffs` (capacity in coefficients), using `line`
//! (>= max(width, height) entries) as scratch; fills `plane` on kOk.
WaveletStatus haar_forward(const GreyView& image, std::uint8_t levels, std::int16_t* coeffs,
                           std::size_t coeff_capacity, std::int16_t* line,
                           std::size_t line_capacity, WaveletPlane* plane);

//! Inverts `plane` in place (its coefficients are destroyed) and writes the exact 8-bit image to
//! `pixels` (width_px * height_px bytes); `line` as for haar_forward.
void haar_inverse(const WaveletPlane& plane, std::int16_t* line, std::size_t line_capacity,
                  std::uint8_t* pixels);

//! Static storage for one decomposition of an image up to kMaxW x kMaxH.
template <std::uint16_t kMaxW, std::uint16_t kMaxH>
struct WaveletBuffers {
  static constexpr std::size_t kCoeffs = std::size_t{kMaxW} * kMaxH;
  static constexpr std::size_t kLine = kMaxW > kMaxH ? kMaxW : kMaxH;
  std::int16_t coeffs[kCoeffs];
  std::int16_t line[kLine];
};

}  // namespace rovernav::imaging
