// The packed window and its passes over candidate windows (dual 16-bit multiply-accumulates).
#include "fsw/stereo/ncc.hpp"

#include "dsp.hpp"

namespace rovernav::stereo {

namespace {
constexpr int kSide = 2 * kWindowRadiusPx + 1;
}  // namespace

PackedWindow pack_window(const imaging::GreyView& image, int x, int y) {
  PackedWindow packed{};
  for (int j = 0; j < kSide; ++j) {
    const std::uint8_t* r =
        &image.pixels[static_cast<std::size_t>(y - kWindowRadiusPx + j) * image.width_px +
                      static_cast<std::size_t>(x - kWindowRadiusPx)];
    const auto pair = [](std::uint32_t lo, std::uint32_t hi) { return lo | (hi << 16U); };
    packed.lanes[j][0] = pair(r[0], r[2]);
    packed.lanes[j][1] = pair(r[1], r[3]);
    packed.lanes[j][2] = pair(r[4], r[6]);
    packed.lanes[j][3] = pair(r[5], 0U);  // pixel 7 is the next window's
    packed.lanes[j][4] = pair(0U, r[1]);  // pixel 0 lies left of the next window
    packed.lanes[j][5] = pair(r[3], r[5]);
  }
  return packed;
}

CandidatePass packed_pass_single(const PackedWindow& ref, const std::uint8_t* top_left,
                                 int stride_px) {
  std::uint32_t cross = 0;
  std::uint32_t sum6 = 0;
  std::uint32_t sq6 = 0;
  const std::uint8_t* row = top_left;
  for (int j = 0; j < kSide; ++j) {
    const std::uint32_t* w = ref.lanes[j];
    const std::uint32_t a = dsp::load_word(row);
    cross = dsp::dual_mac(dsp::even_bytes(a), w[0], cross);
    cross = dsp::dual_mac(dsp::odd_bytes(a), w[1], cross);
    const std::uint32_t b = dsp::load_word(row + 3) >> 8U;  // p4..p6: p7 may lie off the image
    const std::uint32_t p46 = dsp::even_bytes(b);
    cross = dsp::dual_mac(p46, w[2], cross);
    cross = dsp::dual_mac(dsp::odd_bytes(b), w[3], cross);
    sum6 += p46 >> 16U;
    sq6 = dsp::mac_high(p46, p46, sq6);
    row += stride_px;
  }
  return CandidatePass{{cross, 0U}, {WindowSums{sum6, sq6}, WindowSums{0U, 0U}}};
}

CandidatePass packed_pass_pair(const PackedWindow& ref, const std::uint8_t* top_left,
                               int stride_px) {
  std::uint32_t first = 0;
  std::uint32_t second = 0;
  std::uint32_t sums67 = 0;  // columns 6 and 7 as two halfwords: 7 * 255 < 2^16
  std::uint32_t sq6 = 0;
  std::uint32_t sq7 = 0;
  const std::uint8_t* row = top_left;
  for (int j = 0; j < kSide; ++j) {
    const std::uint32_t* w = ref.lanes[j];
    const std::uint32_t a = dsp::load_word(row);
    const std::uint32_t p02 = dsp::even_bytes(a);
    first = dsp::dual_mac(p02, w[0], first);
    second = dsp::dual_mac(p02, w[4], second);
    const std::uint32_t p13 = dsp::odd_bytes(a);
    first = dsp::dual_mac(p13, w[1], first);
    second = dsp::dual_mac(p13, w[0], second);
    const std::uint32_t b = dsp::load_word(row + 4);
    const std::uint32_t p46 = dsp::even_bytes(b);
    first = dsp::dual_mac(p46, w[2], first);
    second = dsp::dual_mac(p46, w[5], second);
    sq6 = dsp::mac_high(p46, p46, sq6);
    const std::uint32_t p57 = dsp::odd_bytes(b);
    first = dsp::dual_mac(p57, w[3], first);
    second = dsp::dual_mac(p57, w[2], second);
    sq7 = dsp::mac_high(p57, p57, sq7);
    sums67 += dsp::high_halves(p46, p57);
    row += stride_px;
  }
  return CandidatePass{{first, second},
                       {WindowSums{sums67 & 0xFFFFU, sq6}, WindowSums{sums67 >> 16U, sq7}}};
}

}  // namespace rovernav::stereo
