#include "fsw/ccsds/packet.hpp"

#include "fsw/ccsds/crc16.hpp"

namespace rovernav::ccsds {

namespace {
constexpr std::size_t kSecondaryOffset = config::kPrimaryHeaderBytes;
constexpr std::size_t kUserOffset = kSecondaryOffset + config::kSecondaryHeaderBytes;
}  // namespace

Status build_packet(const PacketSpec& spec, const std::uint8_t* user_data,
                    std::size_t user_data_bytes, std::uint8_t* out, std::size_t capacity,
                    std::size_t& written) {
  written = 0;
  if (user_data_bytes > config::kMaxUserDataBytes) {
    return Status::kTooLong;
  }
  if (user_data == nullptr && user_data_bytes != 0U) {
    return Status::kFieldOutOfRange;
  }
  const std::size_t total = packet_bytes(user_data_bytes);
  if (out == nullptr || capacity < total) {
    return Status::kBufferTooSmall;
  }
  PrimaryHeader header;
  header.type = spec.type;
  header.has_secondary_header = true;
  header.apid = spec.apid;
  header.sequence_flags = kSequenceUnsegmented;
  header.sequence_count = spec.sequence_count;
  header.data_field_bytes = static_cast<std::uint32_t>(total - config::kPrimaryHeaderBytes);
  const Status header_status = encode_primary_header(header, out, capacity);
  if (header_status != Status::kOk) {
    return header_status;
  }
  const Status time_status =
      encode_cuc(spec.time, out + kSecondaryOffset, capacity - kSecondaryOffset);
  if (time_status != Status::kOk) {
    return time_status;
  }
  for (std::size_t i = 0; i < user_data_bytes; ++i) {
    out[kUserOffset + i] = user_data[i];
  }
  const std::size_t crc_offset = kUserOffset + user_data_bytes;
  const std::uint16_t crc = crc16_ccitt(out, crc_offset);
  out[crc_offset] = static_cast<std::uint8_t>(crc >> 8);
  out[crc_offset + 1] = static_cast<std::uint8_t>(crc);
  written = total;
  return Status::kOk;
}

Status parse_packet(const std::uint8_t* bytes, std::size_t size, ParsedPacket& out) {
  if (size > config::kMaxPacketBytes) {
    return Status::kTooLong;
  }
  PrimaryHeader header;
  const Status header_status = decode_primary_header(bytes, size, header);
  if (header_status != Status::kOk) {
    return header_status;
  }
  if (size < kPacketOverheadBytes) {
    return Status::kTooShort;
  }
  if (!header.has_secondary_header) {
    return Status::kNoSecondaryHeader;
  }
  if (header.sequence_flags != kSequenceUnsegmented) {
    return Status::kSegmented;
  }
  const std::size_t crc_offset = size - config::kPacketCrcBytes;
  const auto received =
      static_cast<std::uint16_t>((bytes[crc_offset] << 8) | bytes[crc_offset + 1]);
  if (crc16_ccitt(bytes, crc_offset) != received) {
    return Status::kBadCrc;
  }
  CucTime time;
  const Status time_status =
      decode_cuc(bytes + kSecondaryOffset, config::kSecondaryHeaderBytes, time);
  if (time_status != Status::kOk) {
    return time_status;
  }
  out.header = header;
  out.time = time;
  out.user_data = bytes + kUserOffset;
  out.user_data_bytes = crc_offset - kUserOffset;
  return Status::kOk;
}

}  // namespace rovernav::ccsds
