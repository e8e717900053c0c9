#include "fsw/ccsds/space_packet.hpp"

namespace rovernav::ccsds {

namespace {
constexpr std::size_t kHeaderBytes = config::kPrimaryHeaderBytes;
static_assert(kHeaderBytes == 6, "CCSDS 133.0-B fixes the primary header at 6 bytes");
}  // namespace

Status encode_primary_header(const PrimaryHeader& header, std::uint8_t* out, std::size_t capacity) {
  if (out == nullptr || capacity < kHeaderBytes) {
    return Status::kBufferTooSmall;
  }
  if (header.apid > kMaxApid || header.sequence_count > kMaxSequenceCount ||
      header.sequence_flags > 0b11U || header.data_field_bytes == 0U ||
      header.data_field_bytes > kMaxDataFieldBytes) {
    return Status::kFieldOutOfRange;
  }
  const std::uint32_t type_bit = header.type == PacketType::kTelecommand ? 1U : 0U;
  const std::uint32_t sec_bit = header.has_secondary_header ? 1U : 0U;
  // Version 0 occupies the top three bits, so it contributes nothing.
  const std::uint32_t word0 = (type_bit << 12) | (sec_bit << 11) | header.apid;
  const std::uint32_t word1 =
      (static_cast<std::uint32_t>(header.sequence_flags) << 14) | header.sequence_count;
  const std::uint32_t word2 = header.data_field_bytes - 1U;
  out[0] = static_cast<std::uint8_t>(word0 >> 8);
  out[1] = static_cast<std::uint8_t>(word0);
  out[2] = static_cast<std::uint8_t>(word1 >> 8);
  out[3] = static_cast<std::uint8_t>(word1);
  out[4] = static_cast<std::uint8_t>(word2 >> 8);
  out[5] = static_cast<std::uint8_t>(word2);
  return Status::kOk;
}

Status decode_primary_header(const std::uint8_t* bytes, std::size_t size, PrimaryHeader& out) {
  if (bytes == nullptr || size < kHeaderBytes) {
    return Status::kTooShort;
  }
  const auto word0 = static_cast<std::uint16_t>((bytes[0] << 8) | bytes[1]);
  const auto word1 = static_cast<std::uint16_t>((bytes[2] << 8) | bytes[3]);
  const auto word2 = static_cast<std::uint16_t>((bytes[4] << 8) | bytes[5]);
  if ((word0 >> 13) != 0U) {
    return Status::kBadVersion;
  }
  const std::uint32_t data_field_bytes = word2 + 1U;
  if (size != kHeaderBytes + data_field_bytes) {
    return Status::kLengthMismatch;
  }
  out.type = ((word0 >> 12) & 1U) != 0U ? PacketType::kTelecommand : PacketType::kTelemetry;
  out.has_secondary_header = ((word0 >> 11) & 1U) != 0U;
  out.apid = static_cast<std::uint16_t>(word0 & kMaxApid);
  out.sequence_flags = static_cast<std::uint8_t>(word1 >> 14);
  out.sequence_count = static_cast<std::uint16_t>(word1 & kMaxSequenceCount);
  out.data_field_bytes = data_field_bytes;
  return Status::kOk;
}

}  // namespace rovernav::ccsds
