#pragma once
// Test helpers of the command tests: test keys (byte patterns, never flight keys), command
// packets built by the codec or by hand from the documented layout, and their tampering.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "fsw/auth/hmac_sha256.hpp"
#include "fsw/ccsds/cobs.hpp"
#include "fsw/ccsds/crc16.hpp"
#include "fsw/ccsds/packet.hpp"
#include "fsw/ccsds/wire.hpp"
#include "fsw/commanding/command.hpp"
#include "fsw/config/link_config.hpp"

namespace rovernav::commanding::test {

constexpr std::uint16_t kKeyId = 1;  //!< the key id the tests load
//! Bytes of the command layout around the arguments (command.hpp): key id, anti-replay number,
//! function code before; the MAC after.
constexpr std::size_t kSecurityHeaderBytes = 2 + 4;
constexpr std::size_t kMacBytes = 16;
constexpr std::size_t kArgumentsAt =
    config::kPrimaryHeaderBytes + config::kSecondaryHeaderBytes + kSecurityHeaderBytes + 1;

//! A 32-byte test key: a byte pattern from `seed`.
struct TestKey {
  std::uint8_t bytes[config::kAuthKeyBytes];
  explicit TestKey(std::uint8_t seed) {
    for (std::size_t i = 0; i < sizeof bytes; ++i) {
      bytes[i] = static_cast<std::uint8_t>(seed + 37U * i);
    }
  }
};

inline const std::uint8_t* good_key() {
  static const TestKey key(0x5C);
  return key.bytes;
}

inline const std::uint8_t* other_key() {
  static const TestKey key(0xA3);
  return key.bytes;
}

//! One whole space packet.
struct Packet {
  std::uint8_t bytes[config::kMaxPacketBytes];
  std::size_t size;
};

//! A command of `function` under the test key id with anti-replay number `auth_sequence`.
inline Command command(Function function, std::uint32_t auth_sequence) {
  Command c = make_command(function);
  c.key_id = kKeyId;
  c.auth_sequence = auth_sequence;
  return c;
}

//! The codec's packet of `c` (packet sequence count `sequence`).
inline Packet encode(const Command& c, std::uint16_t sequence = 7,
                     const std::uint8_t* key = good_key()) {
  Packet p{};
  p.size =
      encode_command(c, sequence, ccsds::CucTime{1000U, 0x4000U}, key, p.bytes, sizeof p.bytes);
  return p;
}

//! Recomputes the CRC-16 trailer over the packet's other bytes.
inline void refit_crc(Packet& p) {
  const std::uint16_t crc = ccsds::crc16_ccitt(p.bytes, p.size - 2U);
  p.bytes[p.size - 2U] = static_cast<std::uint8_t>(crc >> 8U);
  p.bytes[p.size - 1U] = static_cast<std::uint8_t>(crc);
}

//! Recomputes the MAC under `key` over every byte before it, then the CRC.
inline void resign(Packet& p, const std::uint8_t* key = good_key()) {
  const std::size_t mac_at = p.size - 2U - kMacBytes;
  auth::hmac_sha256_128(key, config::kAuthKeyBytes, p.bytes, mac_at, p.bytes + mac_at);
  refit_crc(p);
}

//! A command packet built from the layout of command.hpp alone (not the codec): security
//! header, function code, `argument_bytes` raw argument bytes, MAC under `key`, CRC.
inline Packet hand_built(std::uint16_t key_id, std::uint32_t auth_sequence, std::uint8_t code,
                         const std::uint8_t* arguments, std::size_t argument_bytes,
                         const std::uint8_t* key = good_key(), std::uint16_t sequence = 7) {
  std::uint8_t user[config::kMaxUserDataBytes] = {};
  std::size_t n = 0;
  user[n++] = static_cast<std::uint8_t>(key_id >> 8U);
  user[n++] = static_cast<std::uint8_t>(key_id);
  for (int shift = 24; shift >= 0; shift -= 8) {
    user[n++] = static_cast<std::uint8_t>(auth_sequence >> shift);
  }
  user[n++] = code;
  for (std::size_t i = 0; i < argument_bytes; ++i) {
    user[n++] = arguments[i];
  }
  n += kMacBytes;  // zeros until signed
  ccsds::PacketSpec spec;
  spec.type = ccsds::PacketType::kTelecommand;
  spec.apid = config::kApidCommand;
  spec.sequence_count = sequence;
  spec.time = ccsds::CucTime{1000U, 0x4000U};
  Packet p{};
  (void)ccsds::build_packet(spec, user, n, p.bytes, sizeof p.bytes, p.size);
  resign(p, key);
  return p;
}

//! The COBS frame of a packet.
struct Frame {
  std::uint8_t bytes[config::kMaxFrameBytes];
  std::size_t size;
};

inline Frame frame_of(const Packet& p) {
  Frame f{};
  (void)ccsds::cobs_encode(p.bytes, p.size, f.bytes, sizeof f.bytes, f.size);
  return f;
}

//! Bitwise equality of doubles (so that -0.0 differs from 0.0 and NaN is caught).
inline bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

//! The first field in which two commands differ, or null when every field agrees.
inline const char* first_difference(const Command& a, const Command& b) {
  if (a.function != b.function)
    return "function";
  if (a.key_id != b.key_id)
    return "key_id";
  if (a.auth_sequence != b.auth_sequence)
    return "auth_sequence";
  if (a.packet_sequence != b.packet_sequence)
    return "packet_sequence";
  if (a.obstacle_kind != b.obstacle_kind)
    return "obstacle_kind";
  if (a.mode != b.mode)
    return "mode";
  if (a.level_px != b.level_px)
    return "level_px";
  if (a.count != b.count)
    return "count";
  for (int i = 0; i < 6; ++i) {
    if (!same_bits(a.values[i], b.values[i]))
      return "values";
  }
  const FilterArgs& f = a.filter;
  const FilterArgs& g = b.filter;
  for (int i = 0; i < 3; ++i) {
    if (!same_bits(f.q_per_psi[i], g.q_per_psi[i]))
      return "filter.q_per_psi";
    if (!same_bits(f.q_turn_per_psi[i], g.q_turn_per_psi[i]))
      return "filter.q_turn_per_psi";
    if (!same_bits(f.r_diag[i], g.r_diag[i]))
      return "filter.r_diag";
    if (!same_bits(f.gains[i], g.gains[i]))
      return "filter.gains";
  }
  if (f.turn_noise_separate != g.turn_noise_separate)
    return "filter.turn_noise_separate";
  if (f.r_from_gains != g.r_from_gains)
    return "filter.r_from_gains";
  if (!same_bits(f.drive_slip, g.drive_slip))
    return "filter.drive_slip";
  if (!same_bits(f.turn_slip, g.turn_slip))
    return "filter.turn_slip";
  if (!same_bits(f.veer_rad_per_m, g.veer_rad_per_m))
    return "filter.veer_rad_per_m";
  if (f.gate_enabled != g.gate_enabled)
    return "filter.gate_enabled";
  if (!same_bits(f.gate_chi2, g.gate_chi2))
    return "filter.gate_chi2";
  if (f.noise_reference_matches != g.noise_reference_matches) {
    return "filter.noise_reference_matches";
  }
  return nullptr;
}

//! A valid command of every function with distinctive arguments (none at a range edge).
inline Command valid_command(Function function, std::uint32_t auth_sequence) {
  Command c = command(function, auth_sequence);
  double* v = c.values;
  switch (function) {
    case Function::kSetGoal:
      v[0] = 12.5;
      v[1] = -7.25;
      break;
    case Function::kAddObstacle:
      c.obstacle_kind = 1;
      v[0] = -3.5;
      v[1] = 4.75;
      v[2] = 1.25;
      v[3] = 0.5;
      v[4] = 0.3;
      break;
    case Function::kSetMode:
      c.mode = 2;
      c.count = 17;
      break;
    case Function::kSetFilter: {
      FilterArgs& f = c.filter;
      const double q[3] = {0.01, 0.02, 0.003};
      const double qt[3] = {0.004, 0.005, 0.006};
      const double r[3] = {0.1, 0.2, 0.03};
      const double g[3] = {1.5, 2.5, 3.5};
      for (int i = 0; i < 3; ++i) {
        f.q_per_psi[i] = q[i];
        f.q_turn_per_psi[i] = qt[i];
        f.r_diag[i] = r[i];
        f.gains[i] = g[i];
      }
      f.turn_noise_separate = true;
      f.r_from_gains = true;
      f.drive_slip = 0.05;
      f.turn_slip = 0.1;
      f.veer_rad_per_m = -0.01;
      f.gate_enabled = true;
      f.gate_chi2 = 11.34;
      f.noise_reference_matches = 400;
      break;
    }
    case Function::kSetRangeMap:
      c.level_px = 4;
      v[0] = 2.5;
      break;
    case Function::kSetLandmarks:
      c.count = 3;
      break;
    case Function::kSetPoseMargin:
      v[0] = 3.0;
      break;
    case Function::kSetPose:
      v[0] = 1.0;
      v[1] = 2.0;
      v[2] = 0.5;
      v[3] = 0.01;
      v[4] = 0.02;
      v[5] = 0.003;
      break;
    case Function::kSetWorkspace:
      v[0] = -5.0;
      v[1] = -6.0;
      v[2] = 7.0;
      v[3] = 8.0;
      break;
    case Function::kAddLandmark:
      v[0] = 3.0;
      v[1] = 4.0;
      v[2] = 0.25;
      break;
    case Function::kAddLineLandmark:
      v[0] = 0.0;
      v[1] = 0.0;
      v[2] = 5.0;
      v[3] = 0.0;
      v[4] = 0.1;
      break;
    case Function::kNoOp:
    case Function::kClearObstacles:
    case Function::kListObstacles:
    case Function::kStop:
    case Function::kRequestRangeMap:
    case Function::kClearLandmarks:
    case Function::kClearSafeMode:
      break;
  }
  return c;
}

//! Every function code of command.hpp, in code order.
constexpr Function kAllFunctions[] = {
    Function::kNoOp,           Function::kSetGoal,         Function::kAddObstacle,
    Function::kClearObstacles, Function::kListObstacles,   Function::kSetMode,
    Function::kStop,           Function::kSetFilter,       Function::kSetRangeMap,
    Function::kSetLandmarks,   Function::kRequestRangeMap, Function::kSetPose,
    Function::kSetWorkspace,   Function::kAddLandmark,     Function::kAddLineLandmark,
    Function::kClearLandmarks, Function::kClearSafeMode,   Function::kSetPoseMargin,
};

}  // namespace rovernav::commanding::test
