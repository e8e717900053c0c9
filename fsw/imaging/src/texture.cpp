#include "fsw/imaging/texture.hpp"

#include "platform/assert.hpp"

namespace rovernav::imaging {

namespace {

constexpr std::uint16_t kLevelZeroWindow = 8;  // n = m = 8 at l = 0, 4 at l = 1, 2 at l = 2

std::uint32_t isqrt(std::uint64_t v) {
  std::uint64_t r = 0;
  std::uint64_t bit = std::uint64_t{1} << 62;
  while (bit > v) {
    bit >>= 2;
  }
  while (bit != 0U) {  // at most 32 iterations
    if (v >= r + bit) {
      v -= r + bit;
      r = (r >> 1) + bit;
    } else {
      r >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<std::uint32_t>(r);
}

// Replaces row[0, count) by the running sums of its thresholded magnitudes, modulo 2^16 in the
// int16 slots: any window's sum is then the difference of two entries, exact while it stays
// below 2^16 (a window row holds at most 8 coefficients of |W| <= 510).
void running_sums(std::int16_t* row, std::int32_t count, std::int16_t threshold) {
  std::uint16_t total = 0;
  for (std::int32_t i = 0; i < count; ++i) {
    const std::int32_t v = row[i] < 0 ? -row[i] : row[i];
    total = static_cast<std::uint16_t>(total + (v >= threshold ? v : 0));
    row[i] = static_cast<std::int16_t>(total);
  }
}

// The sum of the thresholded magnitudes at [i0, i1) of a row of running sums (i0 < i1).
std::int32_t window_row_sum(const std::int16_t* row, std::int32_t i0, std::int32_t i1) {
  const auto end = static_cast<std::uint16_t>(row[i1 - 1]);
  const auto start = i0 > 0 ? static_cast<std::uint16_t>(row[i0 - 1]) : std::uint16_t{0};
  return static_cast<std::uint16_t>(end - start);
}

}  // namespace

TextureConfig default_texture_config(std::uint16_t width_px, std::uint16_t height_px) {
  // Two rows of ground windows across the middle third, at the bottom of the image.
  const std::uint16_t w = config::kGroundWindowPx;
  const std::uint16_t x0 = static_cast<std::uint16_t>(width_px / 3U);
  const std::uint16_t x1 = static_cast<std::uint16_t>(width_px - width_px / 3U);
  const std::uint16_t y1 = height_px;
  const std::uint16_t y0 = static_cast<std::uint16_t>(height_px > 2U * w ? height_px - 2U * w : 0);
  return TextureConfig{config::kWaveletDefaultLevels, config::kWaveletNoiseThreshold,
                       PixelRect{x0, y0, x1, y1},     w,
                       config::kGroundBandK,          8};
}

bool TextureAnalyser::configure(const TextureConfig& config) {
  configured_ = config.levels >= 1U && config.levels <= config::kWaveletMaxLevels &&
                config.noise_threshold >= 0 && !config.ground.empty() &&
                config.ground_window_px >= 2U && config.band_k > 0.0F && config.min_spread_q4 >= 0;
  analysed_ = false;
  if (configured_) {
    config_ = config;
  }
  return configured_;
}

Signature TextureAnalyser::signature(std::uint16_t x_px, std::uint16_t y_px) const {
  RN_ASSERT(analysed_);
  RN_ASSERT(x_px < plane_.width_px && y_px < plane_.height_px);
  Signature out{{0, 0, 0}};
  for (std::size_t c = 0; c < kChannelCount; ++c) {
    std::int32_t total_q4 = 0;
    std::int32_t levels_used = 0;
    for (std::uint8_t l = 0; l < config_.levels; ++l) {
      const BandRect& band = bands_[c][l];
      const std::int32_t n = (kLevelZeroWindow >> l) > 0 ? (kLevelZeroWindow >> l) : 1;
      const std::int32_t a = x_px >> (l + 1U);
      const std::int32_t b = y_px >> (l + 1U);
      std::int32_t i0 = a - n / 2;
      std::int32_t j0 = b - n / 2;
      std::int32_t i1 = i0 + n;
      std::int32_t j1 = j0 + n;
      i0 = i0 < 0 ? 0 : i0;
      j0 = j0 < 0 ? 0 : j0;
      i1 = i1 > band.width ? band.width : i1;
      j1 = j1 > band.height ? band.height : j1;
      if (i1 <= i0 || j1 <= j0) {
        continue;
      }
      std::int32_t sum = 0;
      for (std::int32_t j = j0; j < j1; ++j) {
        const std::int16_t* row =
            plane_.coeffs + static_cast<std::size_t>(band.y0 + j) * plane_.width_px + band.x0;
        sum += window_row_sum(row, i0, i1);
      }
      total_q4 += (sum * 16) / ((i1 - i0) * (j1 - j0));
      ++levels_used;
    }
    out.q4[c] = levels_used > 0 ? total_q4 / levels_used : 0;  // eq. (1), averaged over levels
  }
  return out;
}

bool TextureAnalyser::is_interesting(const Signature& signature) const {
  RN_ASSERT(analysed_);
  for (std::size_t c = 0; c < kChannelCount; ++c) {
    if (signature.q4[c] < ground_.low.q4[c] || signature.q4[c] > ground_.high.q4[c]) {
      return true;
    }
  }
  return false;
}

TextureStatus TextureAnalyser::analyse(WaveletPlane* decomposition) {
  RN_ASSERT(configured_);
  RN_ASSERT(decomposition != nullptr && decomposition->coeffs != nullptr);
  const WaveletPlane& plane = *decomposition;
  analysed_ = false;
  if (plane.levels < config_.levels) {
    return TextureStatus::kLevelsMismatch;
  }
  const PixelRect& g = config_.ground;
  if (g.x1_px > plane.width_px || g.y1_px > plane.height_px) {
    return TextureStatus::kGroundOutside;
  }
  const std::uint16_t w = config_.ground_window_px;
  const std::uint16_t across = static_cast<std::uint16_t>((g.x1_px - g.x0_px) / w);
  const std::uint16_t down = static_cast<std::uint16_t>((g.y1_px - g.y0_px) / w);
  if (across == 0U || down == 0U) {
    return TextureStatus::kNoGroundWindow;
  }
  plane_ = plane;
  for (std::size_t c = 0; c < kChannelCount; ++c) {
    for (std::uint8_t l = 0; l < config_.levels; ++l) {
      const BandRect band = plane_.band(l, static_cast<Channel>(c));
      bands_[c][l] = band;
      for (std::uint16_t j = 0; j < band.height; ++j) {
        running_sums(
            plane_.coeffs + static_cast<std::size_t>(band.y0 + j) * plane_.width_px + band.x0,
            band.width, config_.noise_threshold);
      }
    }
  }
  decomposition->levels = 0;  // no longer a decomposition: the bands hold running sums
  analysed_ = true;           // signature() is valid from here on

  // Windows in raster order, at most kMaxGroundWindows of them.
  Signature samples[config::kMaxGroundWindows];
  std::size_t n = 0;
  for (std::uint16_t r = 0; r < down && n < config::kMaxGroundWindows; ++r) {
    for (std::uint16_t q = 0; q < across && n < config::kMaxGroundWindows; ++q) {
      samples[n++] = signature(static_cast<std::uint16_t>(g.x0_px + q * w + w / 2U),
                               static_cast<std::uint16_t>(g.y0_px + r * w + w / 2U));
    }
  }
  ground_.windows = static_cast<std::uint16_t>(n);
  const std::int64_t count = static_cast<std::int64_t>(n);
  for (std::size_t c = 0; c < kChannelCount; ++c) {
    std::int64_t sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      sum += samples[i].q4[c];
    }
    const std::int64_t mean = sum / count;
    std::uint64_t squares = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::int64_t d = samples[i].q4[c] - mean;
      squares += static_cast<std::uint64_t>(d * d);
    }
    const std::int32_t spread =
        static_cast<std::int32_t>(isqrt(squares / static_cast<std::uint64_t>(count)));
    const std::int32_t floor_spread =
        spread > config_.min_spread_q4 ? spread : config_.min_spread_q4;
    const std::int32_t half =
        static_cast<std::int32_t>(config_.band_k * static_cast<float>(floor_spread) + 0.5F);
    ground_.mean.q4[c] = static_cast<std::int32_t>(mean);
    ground_.spread.q4[c] = spread;
    ground_.low.q4[c] = static_cast<std::int32_t>(mean) - half;
    ground_.high.q4[c] = static_cast<std::int32_t>(mean) + half;
  }
  return TextureStatus::kOk;
}

}  // namespace rovernav::imaging
