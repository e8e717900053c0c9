#include "fsw/ccsds/cuc_time.hpp"

namespace rovernav::ccsds {

namespace {
constexpr std::uint64_t kNsPerS = 1'000'000'000ULL;
constexpr std::uint64_t kFinePerS = 65536ULL;
constexpr std::uint64_t kMaxCoarseS = 0xFFFF'FFFFULL;
}  // namespace

Status cuc_from_board_ns(std::uint64_t board_ns, CucTime& out) {
  const std::uint64_t coarse_s = board_ns / kNsPerS;
  if (coarse_s > kMaxCoarseS) {
    return Status::kTimeOutOfRange;
  }
  // The remainder is below 1e9, so remainder * 65536 < 6.6e13: no overflow.
  const std::uint64_t fine = ((board_ns % kNsPerS) * kFinePerS) / kNsPerS;
  out.coarse_s = static_cast<std::uint32_t>(coarse_s);
  out.fine_2e16 = static_cast<std::uint16_t>(fine);
  return Status::kOk;
}

std::uint64_t cuc_to_board_ns(const CucTime& time) {
  // Rounding up makes cuc_from_board_ns(cuc_to_board_ns(t)) == t for every t.
  const std::uint64_t fine_ns = (time.fine_2e16 * kNsPerS + kFinePerS - 1U) / kFinePerS;
  return time.coarse_s * kNsPerS + fine_ns;
}

Status encode_cuc(const CucTime& time, std::uint8_t* out, std::size_t capacity) {
  if (out == nullptr || capacity < kCucBytes) {
    return Status::kBufferTooSmall;
  }
  out[0] = static_cast<std::uint8_t>(time.coarse_s >> 24);
  out[1] = static_cast<std::uint8_t>(time.coarse_s >> 16);
  out[2] = static_cast<std::uint8_t>(time.coarse_s >> 8);
  out[3] = static_cast<std::uint8_t>(time.coarse_s);
  out[4] = static_cast<std::uint8_t>(time.fine_2e16 >> 8);
  out[5] = static_cast<std::uint8_t>(time.fine_2e16);
  return Status::kOk;
}

Status decode_cuc(const std::uint8_t* bytes, std::size_t size, CucTime& out) {
  if (bytes == nullptr || size < kCucBytes) {
    return Status::kTooShort;
  }
  out.coarse_s = (static_cast<std::uint32_t>(bytes[0]) << 24) |
                 (static_cast<std::uint32_t>(bytes[1]) << 16) |
                 (static_cast<std::uint32_t>(bytes[2]) << 8) | bytes[3];
  out.fine_2e16 = static_cast<std::uint16_t>((bytes[4] << 8) | bytes[5]);
  return Status::kOk;
}

}  // namespace rovernav::ccsds
