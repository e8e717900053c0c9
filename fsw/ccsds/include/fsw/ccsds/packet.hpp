#pragma once
// A whole space packet over caller buffers: primary header, CUC secondary header, user data and
// the CRC-16 trailer (PUS packet error control) over every byte before it.
#include <cstddef>
#include <cstdint>

#include "fsw/ccsds/cuc_time.hpp"
#include "fsw/ccsds/space_packet.hpp"
#include "fsw/ccsds/status.hpp"
#include "fsw/config/link_config.hpp"

namespace rovernav::ccsds {

//! Header bytes and trailer bytes every packet carries around its user data.
constexpr std::size_t kPacketOverheadBytes =
    config::kPrimaryHeaderBytes + config::kSecondaryHeaderBytes + config::kPacketCrcBytes;
static_assert(config::kSecondaryHeaderBytes == kCucBytes, "the secondary header is the CUC time");

//! What the builder needs besides the user data.
struct PacketSpec {
  PacketType type = PacketType::kTelemetry;  //!< telemetry or telecommand
  std::uint16_t apid = 0;                    //!< <= kMaxApid
  std::uint16_t sequence_count = 0;          //!< <= kMaxSequenceCount
  CucTime time;                              //!< secondary header
};

//! A parsed packet; `user_data` points into the parser's input buffer.
struct ParsedPacket {
  PrimaryHeader header;                     //!< decoded primary header
  CucTime time;                             //!< decoded secondary header
  const std::uint8_t* user_data = nullptr;  //!< first user-data byte, inside the input
  std::size_t user_data_bytes = 0;          //!< bytes of user data (may be 0)
};

//! Total bytes of a packet carrying `user_data_bytes`.
constexpr std::size_t packet_bytes(std::size_t user_data_bytes) {
  return kPacketOverheadBytes + user_data_bytes;
}

//! Builds an unsegmented packet into `out`; sets `written` (0 on refusal).
Status build_packet(const PacketSpec& spec, const std::uint8_t* user_data,
                    std::size_t user_data_bytes, std::uint8_t* out, std::size_t capacity,
                    std::size_t& written);

//! Parses one whole packet `bytes[0, size)`: lengths, version, flags, then the CRC.
Status parse_packet(const std::uint8_t* bytes, std::size_t size, ParsedPacket& out);

}  // namespace rovernav::ccsds
