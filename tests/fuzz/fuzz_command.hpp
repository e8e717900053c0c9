#pragma once
// What the command fuzzer and its seed generator share: the input format, the test keys and the
// anti-replay state every input starts from.
//
// An input is one selector byte and then bytes of the link, fed one at a time to the COBS
// decoder as the ingest feeds them. The selector's low two bits say how much of each decoded
// frame the harness repairs before decode_command sees it, so that the fuzzer reaches every
// check and not only the first ones a random byte fails: 0 nothing, 1 the CRC, 2 the MAC (under
// the key the packet names, when one is loaded) and the CRC, 3 the length field, the MAC and the
// CRC.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "fsw/auth/hmac_sha256.hpp"
#include "fsw/auth/replay_window.hpp"
#include "fsw/auth/sha256.hpp"
#include "fsw/ccsds/crc16.hpp"
#include "fsw/commanding/command.hpp"
#include "fsw/config/link_config.hpp"

namespace rovernav::fuzz {

//! How much of a frame the harness repairs.
enum class Repair : std::uint8_t { kNone = 0, kCrc = 1, kMacCrc = 2, kLengthMacCrc = 3 };

constexpr std::uint16_t kFirstKeyId = 1;      //!< a key and an anti-replay history
constexpr std::uint16_t kSecondKeyId = 2;     //!< a key with no history yet
constexpr std::uint32_t kLastAccepted = 100;  //!< the first key's last number before each input
constexpr std::size_t kMacBytes = config::kAuthTagBytes;
constexpr std::size_t kKeyIdAt = config::kPrimaryHeaderBytes + config::kSecondaryHeaderBytes;

//! A test key (never a flight key): SHA-256 of a label naming the key id.
inline void test_key(std::uint16_t key_id, std::uint8_t* out) {
  char label[] = "rovernav command fuzzer test key 0";
  label[sizeof label - 2U] = static_cast<char>('0' + key_id % 10U);
  auth::sha256(reinterpret_cast<const std::uint8_t*>(label), sizeof label - 1U, out);
}

//! The key table every input is decoded with.
inline void load_keys(commanding::KeyTable& keys) {
  std::uint8_t key[config::kAuthKeyBytes];
  for (std::uint16_t id : {kFirstKeyId, kSecondKeyId}) {
    test_key(id, key);
    (void)keys.load(id, key);
  }
}

//! The anti-replay window every input starts from.
inline auth::ReplayWindow initial_window() {
  auth::ReplayWindow w;
  (void)w.accept(kFirstKeyId, kLastAccepted);
  return w;
}

//! Repairs `packet[0, size)` in place as `mode` says.
inline void repair(std::uint8_t* packet, std::size_t size, Repair mode,
                   const commanding::KeyTable& keys) {
  const auto level = static_cast<unsigned>(mode);
  if (level >= 3U && size >= config::kPrimaryHeaderBytes + 1U &&
      size - config::kPrimaryHeaderBytes - 1U <= 0xFFFFU) {
    const std::size_t length = size - config::kPrimaryHeaderBytes - 1U;
    packet[4] = static_cast<std::uint8_t>(length >> 8U);
    packet[5] = static_cast<std::uint8_t>(length);
  }
  if (level >= 2U && size >= kKeyIdAt + 2U + kMacBytes + config::kPacketCrcBytes) {
    const auto key_id =
        static_cast<std::uint16_t>((packet[kKeyIdAt] << 8U) | packet[kKeyIdAt + 1U]);
    const std::uint8_t* key = keys.key(key_id);
    if (key != nullptr) {
      const std::size_t mac_at = size - config::kPacketCrcBytes - kMacBytes;
      auth::hmac_sha256_128(key, config::kAuthKeyBytes, packet, mac_at, packet + mac_at);
    }
  }
  if (level >= 1U && size >= config::kPacketCrcBytes) {
    const std::uint16_t crc = ccsds::crc16_ccitt(packet, size - config::kPacketCrcBytes);
    packet[size - 2U] = static_cast<std::uint8_t>(crc >> 8U);
    packet[size - 1U] = static_cast<std::uint8_t>(crc);
  }
}

}  // namespace rovernav::fuzz
