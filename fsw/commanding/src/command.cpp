#include "fsw/commanding/command.hpp"

#include <cmath>
#include <cstring>

#include "fsw/auth/hmac_sha256.hpp"
#include "fsw/ccsds/crc16.hpp"
#include "fsw/ccsds/packet.hpp"
#include "fsw/ccsds/wire.hpp"
#include "fsw/config/navigation_config.hpp"

namespace rovernav::commanding {
namespace {

constexpr std::size_t kSecurityHeaderBytes = 6;  // key id u16, anti-replay number u32
constexpr std::size_t kMacBytes = config::kAuthTagBytes;
constexpr std::size_t kFunctionBytes = 1;
constexpr std::size_t kF64 = 8;

struct FunctionInfo {
  Function function;
  const char* name;
  std::size_t argument_bytes;
};

constexpr FunctionInfo kFunctions[] = {
    {Function::kNoOp, "no_op", 0},
    {Function::kSetGoal, "set_goal", 2 * kF64},
    {Function::kAddObstacle, "add_obstacle", 1 + 5 * kF64},
    {Function::kClearObstacles, "clear_obstacles", 0},
    {Function::kListObstacles, "list_obstacles", 0},
    {Function::kSetMode, "set_mode", 1 + 4},
    {Function::kStop, "stop", 0},
    // q[3], separate, q_turn[3], from_gains, r[3], gains[3], slips[3], gate, chi2, reference
    {Function::kSetFilter, "set_filter", 3 * kF64 + 1 + 3 * kF64 + 1 + 9 * kF64 + 1 + kF64 + 4},
    {Function::kSetRangeMap, "set_range_map", 1 + kF64},
    {Function::kSetLandmarks, "set_landmarks", 4},
    {Function::kRequestRangeMap, "request_range_map", 0},
    {Function::kSetPose, "set_pose", 6 * kF64},
    {Function::kSetWorkspace, "set_workspace", 4 * kF64},
    {Function::kAddLandmark, "add_landmark", 3 * kF64},
    {Function::kAddLineLandmark, "add_line_landmark", 5 * kF64},
    {Function::kClearLandmarks, "clear_landmarks", 0},
    {Function::kClearSafeMode, "clear_safe_mode", 0},
    {Function::kSetPoseMargin, "set_pose_margin", kF64},
};

const FunctionInfo* info_of(std::uint8_t code) {
  for (const FunctionInfo& f : kFunctions) {
    if (static_cast<std::uint8_t>(f.function) == code) {
      return &f;
    }
  }
  return nullptr;
}

// Reads the arguments and checks each one's finiteness and range in layout order; the first
// failure sets the result's reason and argument index.
class ArgumentReader {
 public:
  ArgumentReader(const std::uint8_t* bytes, std::size_t size, DecodeResult& result)
      : in_(bytes, size), result_(result) {}

  bool ok() const { return result_.reason == Reason::kNone; }

  double real(double lo, double hi) { return real_in(lo, hi, true); }
  //! lo excluded: a strictly positive quantity.
  double positive(double hi) { return real_in(0.0, hi, false); }
  std::uint8_t byte_in(std::uint8_t lo, std::uint8_t hi) {
    const std::uint8_t v = in_.u8();
    check_range(v >= lo && v <= hi);
    return v;
  }
  bool flag() { return byte_in(0, 1) != 0U; }
  std::uint32_t word_in(std::uint32_t lo, std::uint32_t hi) {
    const std::uint32_t v = in_.u32();
    check_range(v >= lo && v <= hi);
    return v;
  }
  //! A failure found across arguments (e.g. min < max), charged to the last one read.
  void require(bool condition) {
    if (ok() && !condition) {
      result_.reason = Reason::kOutOfRange;
      result_.argument_index = static_cast<std::uint8_t>(index_ - 1U);
    }
  }

 private:
  double real_in(double lo, double hi, bool lo_included) {
    const double v = in_.f64();
    if (ok() && !std::isfinite(v)) {
      result_.reason = Reason::kNotFinite;
      result_.argument_index = index_;
    }
    check_range(std::isfinite(v) && (lo_included ? v >= lo : v > lo) && v <= hi);
    return v;
  }
  void check_range(bool in_range) {
    if (ok() && !in_range) {
      result_.reason = Reason::kOutOfRange;
      result_.argument_index = index_;
    }
    ++index_;
  }

  ccsds::WireReader in_;
  DecodeResult& result_;
  std::uint8_t index_ = 0;
};

bool level_known(std::uint8_t level_px) {
  return level_px == 1U || level_px == 2U || level_px == 4U || level_px == 8U || level_px == 16U;
}

void read_arguments(ArgumentReader& in, Command& c) {
  constexpr double kXy = config::kMaxCommandCoordinateM;
  constexpr double kAngle = config::kMaxCommandAngleRad;
  constexpr double kAxis = config::kMaxCommandSemiAxisM;
  switch (c.function) {
    case Function::kSetGoal:
      c.values[0] = in.real(-kXy, kXy);
      c.values[1] = in.real(-kXy, kXy);
      break;
    case Function::kAddObstacle:
      c.obstacle_kind = in.byte_in(0, 1);
      c.values[0] = in.real(-kXy, kXy);
      c.values[1] = in.real(-kXy, kXy);
      c.values[2] = in.positive(kAxis);
      c.values[3] = in.positive(kAxis);
      c.values[4] = in.real(-kAngle, kAngle);
      break;
    case Function::kSetMode:
      c.mode = in.byte_in(0, 2);
      c.count = in.word_in(1, config::kMaxNavigationIterations);
      break;
    case Function::kSetFilter: {
      FilterArgs& f = c.filter;
      for (double& q : f.q_per_psi) {
        q = in.real(0.0, config::kMaxCommandProcessNoise);
      }
      f.turn_noise_separate = in.flag();
      for (double& q : f.q_turn_per_psi) {
        q = in.real(0.0, config::kMaxCommandProcessNoise);
      }
      f.r_from_gains = in.flag();
      for (double& r : f.r_diag) {
        r = f.r_from_gains ? in.real(0.0, config::kMaxCommandMeasurementVariance)
                           : in.positive(config::kMaxCommandMeasurementVariance);
      }
      for (double& g : f.gains) {
        g = f.r_from_gains ? in.positive(config::kMaxCommandGain)
                           : in.real(0.0, config::kMaxCommandGain);
      }
      f.drive_slip = in.real(0.0, 1.0);
      in.require(f.drive_slip < 1.0);
      f.turn_slip = in.real(0.0, 1.0);
      in.require(f.turn_slip < 1.0);
      f.veer_rad_per_m = in.real(-config::kMaxCommandVeerRadPerM, config::kMaxCommandVeerRadPerM);
      f.gate_enabled = in.flag();
      f.gate_chi2 = in.positive(config::kMaxCommandGateChi2);
      f.noise_reference_matches = in.word_in(0, config::kMaxCommandNoiseReferenceMatches);
      break;
    }
    case Function::kSetRangeMap:
      c.level_px = in.byte_in(1, 16);
      in.require(level_known(c.level_px));
      c.values[0] = in.positive(config::kMaxCommandDangerDistanceM);
      break;
    case Function::kSetLandmarks:
      c.count = in.word_in(1, config::kMaxCommandMinSightings);
      break;
    case Function::kSetPoseMargin:
      c.values[0] = in.real(0.0, config::kMaxCommandPoseMarginSigmas);
      break;
    case Function::kSetPose:
      c.values[0] = in.real(-kXy, kXy);
      c.values[1] = in.real(-kXy, kXy);
      c.values[2] = in.real(-kAngle, kAngle);
      c.values[3] = in.real(0.0, config::kMaxCommandVarianceM2);
      c.values[4] = in.real(0.0, config::kMaxCommandVarianceM2);
      c.values[5] = in.real(0.0, config::kMaxCommandVarianceRad2);
      break;
    case Function::kSetWorkspace:
      c.values[0] = in.real(-kXy, kXy);
      c.values[1] = in.real(-kXy, kXy);
      c.values[2] = in.real(-kXy, kXy);
      in.require(c.values[2] > c.values[0]);
      c.values[3] = in.real(-kXy, kXy);
      in.require(c.values[3] > c.values[1]);
      break;
    case Function::kAddLandmark:
      c.values[0] = in.real(-kXy, kXy);
      c.values[1] = in.real(-kXy, kXy);
      c.values[2] = in.positive(kAxis);
      break;
    case Function::kAddLineLandmark:
      for (int i = 0; i < 4; ++i) {
        c.values[i] = in.real(-kXy, kXy);
      }
      c.values[4] = in.real(0.0, kAxis);
      in.require(c.values[0] != c.values[2] || c.values[1] != c.values[3]);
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
}

void write_arguments(const Command& c, ccsds::WireWriter& out) {
  switch (c.function) {
    case Function::kSetGoal:
      out.f64(c.values[0]);
      out.f64(c.values[1]);
      break;
    case Function::kAddObstacle:
      out.u8(c.obstacle_kind);
      for (int i = 0; i < 5; ++i) {
        out.f64(c.values[i]);
      }
      break;
    case Function::kSetMode:
      out.u8(c.mode);
      out.u32(c.count);
      break;
    case Function::kSetFilter: {
      const FilterArgs& f = c.filter;
      for (double q : f.q_per_psi) {
        out.f64(q);
      }
      out.u8(f.turn_noise_separate ? 1U : 0U);
      for (double q : f.q_turn_per_psi) {
        out.f64(q);
      }
      out.u8(f.r_from_gains ? 1U : 0U);
      for (double r : f.r_diag) {
        out.f64(r);
      }
      for (double g : f.gains) {
        out.f64(g);
      }
      out.f64(f.drive_slip);
      out.f64(f.turn_slip);
      out.f64(f.veer_rad_per_m);
      out.u8(f.gate_enabled ? 1U : 0U);
      out.f64(f.gate_chi2);
      out.u32(f.noise_reference_matches);
      break;
    }
    case Function::kSetRangeMap:
      out.u8(c.level_px);
      out.f64(c.values[0]);
      break;
    case Function::kSetLandmarks:
      out.u32(c.count);
      break;
    case Function::kSetPoseMargin:
      out.f64(c.values[0]);
      break;
    case Function::kSetPose:
      for (int i = 0; i < 6; ++i) {
        out.f64(c.values[i]);
      }
      break;
    case Function::kSetWorkspace:
      for (int i = 0; i < 4; ++i) {
        out.f64(c.values[i]);
      }
      break;
    case Function::kAddLandmark:
      for (int i = 0; i < 3; ++i) {
        out.f64(c.values[i]);
      }
      break;
    case Function::kAddLineLandmark:
      for (int i = 0; i < 5; ++i) {
        out.f64(c.values[i]);
      }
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
}

}  // namespace

const char* function_name(Function function) {
  const FunctionInfo* f = info_of(static_cast<std::uint8_t>(function));
  return f == nullptr ? "?" : f->name;
}

bool parse_function_name(const char* name, Function* function) {
  for (const FunctionInfo& f : kFunctions) {
    if (std::strcmp(f.name, name) == 0) {
      *function = f.function;
      return true;
    }
  }
  return false;
}

const char* reason_name(Reason reason) {
  switch (reason) {
    case Reason::kNone:
      return "none";
    case Reason::kBadPacket:
      return "bad_packet";
    case Reason::kWrongApid:
      return "wrong_apid";
    case Reason::kNotTelecommand:
      return "not_telecommand";
    case Reason::kUnknownKey:
      return "unknown_key";
    case Reason::kBadMac:
      return "bad_mac";
    case Reason::kReplayed:
      return "replayed";
    case Reason::kUnknownFunction:
      return "unknown_function";
    case Reason::kBadLength:
      return "bad_length";
    case Reason::kNotFinite:
      return "not_finite";
    case Reason::kOutOfRange:
      return "out_of_range";
    case Reason::kWrongMode:
      return "wrong_mode";
    case Reason::kQueueFull:
      return "queue_full";
    case Reason::kRefused:
      return "refused";
    case Reason::kCount:
      break;
  }
  return "?";
}

std::size_t argument_bytes(Function function) {
  const FunctionInfo* f = info_of(static_cast<std::uint8_t>(function));
  return f == nullptr ? 0U : f->argument_bytes;
}

bool function_known(std::uint8_t code) {
  return info_of(code) != nullptr;
}

bool KeyTable::load(std::uint16_t key_id, const std::uint8_t* key) {
  if (key_id >= config::kMaxAuthKeyIds || key == nullptr) {
    return false;
  }
  std::memcpy(keys_[key_id], key, config::kAuthKeyBytes);
  loaded_[key_id] = true;
  return true;
}

void KeyTable::clear() {
  std::memset(keys_, 0, sizeof keys_);
  std::memset(loaded_, 0, sizeof loaded_);
}

const std::uint8_t* KeyTable::key(std::uint16_t key_id) const {
  return (key_id < config::kMaxAuthKeyIds && loaded_[key_id]) ? keys_[key_id] : nullptr;
}

DecodeResult decode_command(const std::uint8_t* bytes, std::size_t size, const KeyTable& keys,
                            auth::ReplayWindow& replay, Command& command) {
  DecodeResult result;
  if (size >= config::kPrimaryHeaderBytes) {
    // The sequence count as sent, even in a packet refused for its length (the acknowledgement's
    // reference).
    result.packet_sequence = static_cast<std::uint16_t>(((bytes[2] & 0x3FU) << 8U) | bytes[3]);
  }
  ccsds::ParsedPacket packet;
  if (ccsds::parse_packet(bytes, size, packet) != ccsds::Status::kOk) {
    result.reason = Reason::kBadPacket;
    return result;
  }
  if (packet.header.apid != config::kApidCommand) {
    result.reason = Reason::kWrongApid;
    return result;
  }
  if (packet.header.type != ccsds::PacketType::kTelecommand) {
    result.reason = Reason::kNotTelecommand;
    return result;
  }
  if (packet.user_data_bytes < kSecurityHeaderBytes + kFunctionBytes + kMacBytes) {
    result.reason = Reason::kBadLength;
    return result;
  }
  ccsds::WireReader security(packet.user_data, kSecurityHeaderBytes);
  const std::uint16_t key_id = security.u16();
  const std::uint32_t auth_sequence = security.u32();
  result.key_id = key_id;
  result.auth_sequence = auth_sequence;
  const std::uint8_t* key = keys.key(key_id);
  if (key == nullptr) {
    result.reason = Reason::kUnknownKey;
    return result;
  }
  // The MAC covers every byte before it: headers, security header, function and arguments.
  const std::uint8_t* mac = packet.user_data + packet.user_data_bytes - kMacBytes;
  std::uint8_t expected[kMacBytes];
  auth::hmac_sha256_128(key, config::kAuthKeyBytes, bytes, static_cast<std::size_t>(mac - bytes),
                        expected);
  if (!auth::tags_equal(expected, mac, kMacBytes)) {
    result.reason = Reason::kBadMac;
    return result;
  }
  if (replay.check(key_id, auth_sequence) != auth::ReplayStatus::kFresh) {
    result.reason = Reason::kReplayed;
    return result;
  }
  const std::uint8_t code = packet.user_data[kSecurityHeaderBytes];
  result.function_code = code;
  const FunctionInfo* info = info_of(code);
  if (info == nullptr) {
    result.reason = Reason::kUnknownFunction;
    return result;
  }
  const std::uint8_t* arguments = packet.user_data + kSecurityHeaderBytes + kFunctionBytes;
  const std::size_t argument_size = static_cast<std::size_t>(mac - arguments);
  if (argument_size != info->argument_bytes) {
    result.reason = Reason::kBadLength;
    return result;
  }
  Command decoded = make_command(info->function);
  decoded.key_id = key_id;
  decoded.auth_sequence = auth_sequence;
  decoded.packet_sequence = packet.header.sequence_count;
  ArgumentReader in(arguments, argument_size, result);
  read_arguments(in, decoded);
  if (!in.ok()) {
    return result;
  }
  replay.accept(key_id, auth_sequence);
  command = decoded;
  return result;
}

std::size_t encode_command(const Command& command, std::uint16_t packet_sequence,
                           const ccsds::CucTime& time, const std::uint8_t* key, std::uint8_t* out,
                           std::size_t capacity) {
  if (key == nullptr) {
    return 0;
  }
  std::uint8_t user[config::kMaxUserDataBytes];
  ccsds::WireWriter w(user, sizeof user);
  w.u16(command.key_id);
  w.u32(command.auth_sequence);
  w.u8(static_cast<std::uint8_t>(command.function));
  write_arguments(command, w);
  const std::uint8_t zero_mac[kMacBytes] = {};
  w.bytes(zero_mac, kMacBytes);
  if (w.overflow()) {
    return 0;
  }
  ccsds::PacketSpec spec;
  spec.type = ccsds::PacketType::kTelecommand;
  spec.apid = config::kApidCommand;
  spec.sequence_count = packet_sequence;
  spec.time = time;
  std::size_t written = 0;
  if (ccsds::build_packet(spec, user, w.written(), out, capacity, written) != ccsds::Status::kOk) {
    return 0;
  }
  // The MAC over everything before it, then the CRC again over the packet with its MAC.
  const std::size_t mac_at = written - config::kPacketCrcBytes - kMacBytes;
  auth::hmac_sha256_128(key, config::kAuthKeyBytes, out, mac_at, out + mac_at);
  const std::uint16_t crc = ccsds::crc16_ccitt(out, written - config::kPacketCrcBytes);
  out[written - 2] = static_cast<std::uint8_t>(crc >> 8U);
  out[written - 1] = static_cast<std::uint8_t>(crc & 0xFFU);
  return written;
}

Command make_command(Function function) {
  Command c{};
  c.function = function;
  return c;
}

}  // namespace rovernav::commanding
