#pragma once
// Capacities of the command and telemetry link: CCSDS space packets (fsw/ccsds), their COBS
// framing on byte links, and command authentication (fsw/auth).
#include <cstddef>
#include <cstdint>

namespace rovernav::config {

// --- Space packets (CCSDS 133.0-B) -----------------------------------------------------------
constexpr std::size_t kMaxPacketBytes = 1024;     //!< bytes; whole packet, bounds every link buffer
constexpr std::size_t kPrimaryHeaderBytes = 6;    //!< bytes; fixed by CCSDS 133.0-B section 4.1.3
constexpr std::size_t kSecondaryHeaderBytes = 6;  //!< bytes; CUC time, 4 coarse + 2 fine
constexpr std::size_t kPacketCrcBytes = 2;  //!< bytes; CRC-16 trailer as PUS packet error control
//! bytes; the user data one packet can carry once its headers and CRC are paid for.
constexpr std::size_t kMaxUserDataBytes =
    kMaxPacketBytes - kPrimaryHeaderBytes - kSecondaryHeaderBytes - kPacketCrcBytes;
static_assert(kMaxPacketBytes <= 65536 + kPrimaryHeaderBytes,
              "the 16-bit packet data length field bounds a packet");
static_assert(kMaxUserDataBytes >= 256, "a packet must carry a useful payload");

// --- COBS framing on byte links ----------------------------------------------------------------
//! bytes; COBS worst case: one code byte per 254 data bytes, one more code, one 0x00 delimiter.
constexpr std::size_t kMaxFrameBytes = kMaxPacketBytes + kMaxPacketBytes / 254 + 2;

// --- Command authentication --------------------------------------------------------------------
constexpr std::size_t kMaxAuthKeyIds = 8;  //!< key ids; anti-replay slots, one per uplink key
constexpr std::size_t kAuthTagBytes = 16;  //!< bytes; HMAC-SHA-256 truncated to 128 bits
static_assert(kAuthTagBytes >= 16, "NIST SP 800-107 advises at least 128 bits of tag");

}  // namespace rovernav::config
