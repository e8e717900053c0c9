#pragma once
// CCSDS 133.0-B-2 space packet primary header (section 4.1.3): 6 bytes, big-endian.
//   bits 0-2 version (0), 3 type, 4 secondary-header flag, 5-15 APID,
//   16-17 sequence flags, 18-31 sequence count, 32-47 packet data length (data field bytes - 1).
#include <cstddef>
#include <cstdint>

#include "fsw/ccsds/status.hpp"
#include "fsw/config/link_config.hpp"

namespace rovernav::ccsds {

//! The packet type bit: telemetry goes down, telecommands come up.
enum class PacketType : std::uint8_t {
  kTelemetry = 0,    //!< type bit 0
  kTelecommand = 1,  //!< type bit 1
};

constexpr std::uint16_t kMaxApid = 0x07FF;           //!< 11-bit APID (0x7FF is the idle APID)
constexpr std::uint16_t kMaxSequenceCount = 0x3FFF;  //!< 14-bit count, wraps to 0
constexpr std::uint8_t kSequenceUnsegmented = 0b11;  //!< sequence flags of a standalone packet
constexpr std::uint32_t kMaxDataFieldBytes = 65536;  //!< a 16-bit length field + 1

//! The decoded fields of a primary header (the version is always 0 and not stored).
struct PrimaryHeader {
  PacketType type = PacketType::kTelemetry;            //!< telemetry or telecommand
  bool has_secondary_header = true;                    //!< secondary-header flag
  std::uint16_t apid = 0;                              //!< application process id, <= kMaxApid
  std::uint8_t sequence_flags = kSequenceUnsegmented;  //!< 2 bits; 0b11 unsegmented
  std::uint16_t sequence_count = 0;                    //!< <= kMaxSequenceCount
  std::uint32_t data_field_bytes = 1;                  //!< bytes after the header, 1..65536
};

//! The count that follows `count` in one APID's sequence (wraps 16383 -> 0).
constexpr std::uint16_t next_sequence_count(std::uint16_t count) {
  return static_cast<std::uint16_t>((count + 1U) & kMaxSequenceCount);
}

//! Writes the 6 header bytes to `out`; refuses fields beyond their width or a short buffer.
Status encode_primary_header(const PrimaryHeader& header, std::uint8_t* out, std::size_t capacity);

//! Decodes the header of the whole packet `bytes[0, size)`; checks version and total length.
Status decode_primary_header(const std::uint8_t* bytes, std::size_t size, PrimaryHeader& out);

}  // namespace rovernav::ccsds
