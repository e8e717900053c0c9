// Every refusal of decode_command gives its Reason (and, for an argument, its index in the
// layout) and changes nothing: the anti-replay window's bytes and the output command are as
// before, and a valid command with the refused packet's anti-replay number is still accepted.
// Ranges are those of fsw/config/link_config.hpp; each is probed at its edge (accepted) and
// one ulp beyond (refused).
#include "command_test_support.hpp"
#include "fsw/commanding/command.hpp"
#include "fsw/config/link_config.hpp"
#include "fsw/config/navigation_config.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::commanding;
using namespace rovernav::commanding::test;

namespace {

constexpr std::uint32_t kLastAccepted = 100;  // the window's state before every decode
constexpr std::uint32_t kNext = 101;          // the number the refused packets carry
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTiny = std::numeric_limits<double>::denorm_min();

double up(double x) {
  return std::nextafter(x, kInf);
}
double down(double x) {
  return std::nextafter(x, -kInf);
}

//! Decodes `p` with the test key loaded and a window that accepted kLastAccepted; checks that it
//! is refused for `reason` and that nothing changed, then that kNext is still fresh.
DecodeResult check_refused(const Packet& p, Reason reason, const char* what = "") {
  KeyTable keys;
  CHECK(keys.load(kKeyId, good_key()));
  auth::ReplayWindow replay;
  CHECK(replay.accept(kKeyId, kLastAccepted) == auth::ReplayStatus::kFresh);
  std::uint8_t window_before[sizeof replay];
  std::memcpy(window_before, &replay, sizeof replay);
  Command out;
  std::memset(&out, 0x5A, sizeof out);
  std::uint8_t out_before[sizeof out];
  std::memcpy(out_before, &out, sizeof out);

  const DecodeResult r = decode_command(p.bytes, p.size, keys, replay, out);

  LONGS_EQUAL_TEXT(static_cast<int>(reason), static_cast<int>(r.reason), what);
  MEMCMP_EQUAL(window_before, &replay, sizeof replay);
  MEMCMP_EQUAL(out_before, &out, sizeof out);
  const Packet fresh = encode(command(Function::kNoOp, kNext));
  Command ok{};
  LONGS_EQUAL_TEXT(
      static_cast<int>(Reason::kNone),
      static_cast<int>(decode_command(fresh.bytes, fresh.size, keys, replay, ok).reason), what);
  return r;
}

//! Decodes `p` as check_refused does and expects acceptance; returns the command.
Command check_accepted(const Packet& p, const char* what = "") {
  KeyTable keys;
  CHECK(keys.load(kKeyId, good_key()));
  auth::ReplayWindow replay;
  CHECK(replay.accept(kKeyId, kLastAccepted) == auth::ReplayStatus::kFresh);
  Command out{};
  LONGS_EQUAL_TEXT(static_cast<int>(Reason::kNone),
                   static_cast<int>(decode_command(p.bytes, p.size, keys, replay, out).reason),
                   what);
  return out;
}

void check_argument_refused(const Packet& p, Reason reason, Function f, int index,
                            const char* what) {
  const DecodeResult r = check_refused(p, reason, what);
  LONGS_EQUAL_TEXT(index, r.argument_index, what);
  LONGS_EQUAL_TEXT(static_cast<int>(f), r.function_code, what);
}

//! One double argument: its function, its index in the layout, and where the command keeps it.
struct DoubleArg {
  Function function;
  std::uint8_t index;
  double* (*field)(Command&);
};

// clang-format off
const DoubleArg kDoubleArgs[] = {
    {Function::kSetGoal, 0, [](Command& c) { return &c.values[0]; }},
    {Function::kSetGoal, 1, [](Command& c) { return &c.values[1]; }},
    // kind is argument 0
    {Function::kAddObstacle, 1, [](Command& c) { return &c.values[0]; }},
    {Function::kAddObstacle, 2, [](Command& c) { return &c.values[1]; }},
    {Function::kAddObstacle, 3, [](Command& c) { return &c.values[2]; }},
    {Function::kAddObstacle, 4, [](Command& c) { return &c.values[3]; }},
    {Function::kAddObstacle, 5, [](Command& c) { return &c.values[4]; }},
    // q[3] 0-2, separate 3, q_turn[3] 4-6, from_gains 7, r 8-10, gains 11-13, drive slip 14,
    // turn slip 15, veer 16, gate flag 17, chi2 18, reference 19
    {Function::kSetFilter, 0, [](Command& c) { return &c.filter.q_per_psi[0]; }},
    {Function::kSetFilter, 1, [](Command& c) { return &c.filter.q_per_psi[1]; }},
    {Function::kSetFilter, 2, [](Command& c) { return &c.filter.q_per_psi[2]; }},
    {Function::kSetFilter, 4, [](Command& c) { return &c.filter.q_turn_per_psi[0]; }},
    {Function::kSetFilter, 5, [](Command& c) { return &c.filter.q_turn_per_psi[1]; }},
    {Function::kSetFilter, 6, [](Command& c) { return &c.filter.q_turn_per_psi[2]; }},
    {Function::kSetFilter, 8, [](Command& c) { return &c.filter.r_diag[0]; }},
    {Function::kSetFilter, 9, [](Command& c) { return &c.filter.r_diag[1]; }},
    {Function::kSetFilter, 10, [](Command& c) { return &c.filter.r_diag[2]; }},
    {Function::kSetFilter, 11, [](Command& c) { return &c.filter.gains[0]; }},
    {Function::kSetFilter, 12, [](Command& c) { return &c.filter.gains[1]; }},
    {Function::kSetFilter, 13, [](Command& c) { return &c.filter.gains[2]; }},
    {Function::kSetFilter, 14, [](Command& c) { return &c.filter.drive_slip; }},
    {Function::kSetFilter, 15, [](Command& c) { return &c.filter.turn_slip; }},
    {Function::kSetFilter, 16, [](Command& c) { return &c.filter.veer_rad_per_m; }},
    {Function::kSetFilter, 18, [](Command& c) { return &c.filter.gate_chi2; }},
    // level is argument 0
    {Function::kSetRangeMap, 1, [](Command& c) { return &c.values[0]; }},
    {Function::kSetPoseMargin, 0, [](Command& c) { return &c.values[0]; }},
    {Function::kSetPose, 0, [](Command& c) { return &c.values[0]; }},
    {Function::kSetPose, 1, [](Command& c) { return &c.values[1]; }},
    {Function::kSetPose, 2, [](Command& c) { return &c.values[2]; }},
    {Function::kSetPose, 3, [](Command& c) { return &c.values[3]; }},
    {Function::kSetPose, 4, [](Command& c) { return &c.values[4]; }},
    {Function::kSetPose, 5, [](Command& c) { return &c.values[5]; }},
    {Function::kSetWorkspace, 0, [](Command& c) { return &c.values[0]; }},
    {Function::kSetWorkspace, 1, [](Command& c) { return &c.values[1]; }},
    {Function::kSetWorkspace, 2, [](Command& c) { return &c.values[2]; }},
    {Function::kSetWorkspace, 3, [](Command& c) { return &c.values[3]; }},
    {Function::kAddLandmark, 0, [](Command& c) { return &c.values[0]; }},
    {Function::kAddLandmark, 1, [](Command& c) { return &c.values[1]; }},
    {Function::kAddLandmark, 2, [](Command& c) { return &c.values[2]; }},
    {Function::kAddLineLandmark, 0, [](Command& c) { return &c.values[0]; }},
    {Function::kAddLineLandmark, 1, [](Command& c) { return &c.values[1]; }},
    {Function::kAddLineLandmark, 2, [](Command& c) { return &c.values[2]; }},
    {Function::kAddLineLandmark, 3, [](Command& c) { return &c.values[3]; }},
    {Function::kAddLineLandmark, 4, [](Command& c) { return &c.values[4]; }},
};
// clang-format on

//! A range edge of one double argument: `edge` is accepted (unless `edge_alone` is false: the
//! other arguments' constraints forbid it) and `beyond` is refused as out of range.
struct Edge {
  DoubleArg arg;
  double edge;
  double beyond;
  bool edge_alone;
  void (*prepare)(Command&);  //!< changes the base command first (null: none)
};

const DoubleArg& arg_of(Function f, std::uint8_t index) {
  for (const DoubleArg& a : kDoubleArgs) {
    if (a.function == f && a.index == index) {
      return a;
    }
  }
  FAIL("no such argument");
  return kDoubleArgs[0];
}

void variances_for_r(Command& c) {
  c.filter.r_from_gains = false;  // R from r_diag: it must be > 0, the gains may be 0
}

Packet with(const Command& c) {
  return encode(c, 7);
}

}  // namespace

TEST_GROUP(CommandRefusal){};

// --- The packet ---------------------------------------------------------------------------

TEST(CommandRefusal, BadCrc) {
  // GIVEN a valid set_goal WHEN its last CRC byte is flipped THEN bad packet
  Packet p = encode(valid_command(Function::kSetGoal, kNext), 77);
  p.bytes[p.size - 1U] ^= 0x01U;
  const DecodeResult r = check_refused(p, Reason::kBadPacket);
  LONGS_EQUAL(77, r.packet_sequence);  // the header still names the packet for the ack
  LONGS_EQUAL(0, r.function_code);     // nothing past the packet was read
}

TEST(CommandRefusal, ByteChangedWithoutItsCrcIsABadPacketBeforeTheMac) {
  Packet p = encode(valid_command(Function::kSetGoal, kNext));
  p.bytes[kArgumentsAt + 3U] ^= 0x40U;
  check_refused(p, Reason::kBadPacket);
}

TEST(CommandRefusal, TruncatedPacket) {
  const Packet whole = encode(valid_command(Function::kSetGoal, kNext));
  const std::size_t sizes[] = {whole.size - 1U, whole.size - 2U, 14, 13, 6, 5, 1, 0};
  for (std::size_t size : sizes) {
    Packet p = whole;
    p.size = size;
    check_refused(p, Reason::kBadPacket, "truncated");
  }
}

TEST(CommandRefusal, WrongLengthField) {
  // GIVEN the length field one more and one less than the bytes, the CRC refitted
  for (int delta : {+1, -1}) {
    Packet p = encode(valid_command(Function::kSetGoal, kNext));
    p.bytes[5] = static_cast<std::uint8_t>(p.bytes[5] + delta);
    refit_crc(p);
    check_refused(p, Reason::kBadPacket, "length field");
  }
}

TEST(CommandRefusal, LengthFieldAndBytesBothOneLonger) {
  // GIVEN a packet one byte longer than its layout, its length field and CRC consistent
  Packet p = encode(valid_command(Function::kNoOp, kNext));
  p.size += 1U;
  p.bytes[5] = static_cast<std::uint8_t>(p.bytes[5] + 1U);
  refit_crc(p);
  // THEN the MAC is read from the wrong place: refused, whatever the layout holds
  check_refused(p, Reason::kBadMac);
  // AND signed anew, the extra byte is an argument no_op does not have
  resign(p);
  check_refused(p, Reason::kBadLength);
}

TEST(CommandRefusal, HeaderFlagsOfAnotherKindOfPacket) {
  const Packet valid = encode(valid_command(Function::kNoOp, kNext));
  Packet p = valid;
  p.bytes[0] |= 0x20U;  // version 1
  refit_crc(p);
  check_refused(p, Reason::kBadPacket, "version");
  p = valid;
  p.bytes[0] &= static_cast<std::uint8_t>(~0x08U);  // no secondary header
  refit_crc(p);
  check_refused(p, Reason::kBadPacket, "secondary header flag");
  p = valid;
  p.bytes[2] &= 0x3FU;  // sequence flags 00: a continuation segment
  refit_crc(p);
  check_refused(p, Reason::kBadPacket, "segmented");
}

TEST(CommandRefusal, WrongApid) {
  const std::uint16_t apids[] = {config::kApidAck, config::kApidCommand + 0x100U, 0x7FF, 0};
  for (std::uint16_t apid : apids) {
    Packet p = encode(valid_command(Function::kSetGoal, kNext));
    p.bytes[0] = static_cast<std::uint8_t>((p.bytes[0] & 0xF8U) | (apid >> 8U));
    p.bytes[1] = static_cast<std::uint8_t>(apid);
    refit_crc(p);
    check_refused(p, Reason::kWrongApid, "apid");
  }
}

TEST(CommandRefusal, TelemetryTypeBit) {
  Packet p = encode(valid_command(Function::kSetGoal, kNext));
  p.bytes[0] &= static_cast<std::uint8_t>(~0x10U);
  refit_crc(p);
  check_refused(p, Reason::kNotTelecommand);
}

TEST(CommandRefusal, UserDataShorterThanSecurityHeaderFunctionAndMac) {
  // GIVEN a well-formed telecommand on the command APID with 22 bytes of user data
  std::uint8_t user[22] = {0, 1, 0, 0, 0, kNext, 0x01};
  ccsds::PacketSpec spec;
  spec.type = ccsds::PacketType::kTelecommand;
  spec.apid = config::kApidCommand;
  Packet p{};
  CHECK(ccsds::build_packet(spec, user, sizeof user, p.bytes, sizeof p.bytes, p.size) ==
        ccsds::Status::kOk);
  check_refused(p, Reason::kBadLength);
}

// --- Authentication -------------------------------------------------------------------------

TEST(CommandRefusal, UnknownKeyId) {
  const std::uint16_t ids[] = {0, 3, config::kMaxAuthKeyIds - 1U, config::kMaxAuthKeyIds, 0xFFFF};
  for (std::uint16_t id : ids) {
    Command c = valid_command(Function::kSetGoal, kNext);
    c.key_id = id;
    check_refused(encode(c), Reason::kUnknownKey, "key id");
  }
}

TEST(CommandRefusal, WrongKey) {
  check_refused(encode(valid_command(Function::kSetGoal, kNext), 7, other_key()), Reason::kBadMac);
}

TEST(CommandRefusal, UnsignedCommandWithAZeroMac) {
  Packet p = encode(valid_command(Function::kSetGoal, kNext));
  std::memset(p.bytes + p.size - 2U - kMacBytes, 0, kMacBytes);
  refit_crc(p);
  check_refused(p, Reason::kBadMac);
}

TEST(CommandRefusal, EveryFlippedArgumentByteWithItsCrcRecomputed) {
  // GIVEN set_filter, the longest layout WHEN any one argument bit is flipped and the CRC
  // recomputed THEN the MAC no longer matches
  const Packet valid = encode(valid_command(Function::kSetFilter, kNext));
  for (std::size_t i = kArgumentsAt; i < valid.size - 2U - kMacBytes; ++i) {
    Packet p = valid;
    p.bytes[i] ^= static_cast<std::uint8_t>(1U << (i % 8U));
    refit_crc(p);
    check_refused(p, Reason::kBadMac, "argument byte");
  }
}

TEST(CommandRefusal, FlippedHeaderMacAndNumberBytesWithTheCrcRecomputed) {
  // The MAC covers the primary and secondary headers and the security header too.
  const Packet valid = encode(valid_command(Function::kSetGoal, kNext));
  const std::size_t positions[] = {
      3,                            // packet sequence count
      8,                            // CUC time
      14,                           // anti-replay number
      17,                           // anti-replay number, low byte
      18,                           // function code
      valid.size - 2U - kMacBytes,  // MAC, first byte
      valid.size - 3U,              // MAC, last byte
  };
  for (std::size_t i : positions) {
    Packet p = valid;
    p.bytes[i] ^= 0x04U;
    refit_crc(p);
    check_refused(p, Reason::kBadMac, "covered byte");
  }
}

TEST(CommandRefusal, ReplayedAndOlderNumbers) {
  // GIVEN a window that accepted 100 WHEN 100, 99 or 0 come again THEN replayed
  const std::uint32_t numbers[] = {kLastAccepted, kLastAccepted - 1U, 0};
  for (std::uint32_t n : numbers) {
    check_refused(encode(valid_command(Function::kSetGoal, n)), Reason::kReplayed, "replay");
  }
}

TEST(CommandRefusal, ChecksComeInTheDocumentedOrder) {
  // A wrong APID is found before a wrong key.
  Packet p = encode(valid_command(Function::kSetGoal, kNext), 7, other_key());
  p.bytes[1] = static_cast<std::uint8_t>(config::kApidAck);
  refit_crc(p);
  check_refused(p, Reason::kWrongApid, "apid before mac");
  // A bad MAC is found before a replayed number.
  check_refused(encode(valid_command(Function::kSetGoal, 3), 7, other_key()), Reason::kBadMac,
                "mac before replay");
  // A replayed number is found before an unknown function.
  check_refused(hand_built(kKeyId, kLastAccepted, 0x7F, nullptr, 0), Reason::kReplayed,
                "replay before function");
  // An unknown function before a bad length; a bad length before the arguments' values.
  const std::uint8_t nan_bytes[8] = {0x7F, 0xF8, 0, 0, 0, 0, 0, 0};
  check_refused(hand_built(kKeyId, kNext, 0x7F, nan_bytes, 8), Reason::kUnknownFunction,
                "function before length");
  check_refused(hand_built(kKeyId, kNext, 0x02, nan_bytes, 8), Reason::kBadLength,
                "length before values");
}

// --- Function code and argument length ------------------------------------------------------

TEST(CommandRefusal, UnknownFunctionCodeWithAValidMac) {
  const std::uint8_t codes[] = {0x00, 0x13, 0x14, 0x7F, 0x80, 0xFF};
  for (std::uint8_t code : codes) {
    const DecodeResult r =
        check_refused(hand_built(kKeyId, kNext, code, nullptr, 0), Reason::kUnknownFunction);
    LONGS_EQUAL(code, r.function_code);
  }
}

TEST(CommandRefusal, ArgumentBytesTooFewOrTooMany) {
  std::uint8_t arguments[config::kMaxUserDataBytes] = {};
  for (Function f : kAllFunctions) {
    const std::size_t n = argument_bytes(f);
    const auto code = static_cast<std::uint8_t>(f);
    // The exact count of zero bytes is a well-formed layout (checked below for its values).
    if (n > 0U) {
      const DecodeResult r = check_refused(hand_built(kKeyId, kNext, code, arguments, n - 1U),
                                           Reason::kBadLength, function_name(f));
      LONGS_EQUAL(code, r.function_code);
      check_refused(hand_built(kKeyId, kNext, code, arguments, 0), Reason::kBadLength,
                    function_name(f));
    }
    check_refused(hand_built(kKeyId, kNext, code, arguments, n + 1U), Reason::kBadLength,
                  function_name(f));
    check_refused(hand_built(kKeyId, kNext, code, arguments, n + 8U), Reason::kBadLength,
                  function_name(f));
  }
}

// --- Argument values ------------------------------------------------------------------------

TEST(CommandRefusal, NotFiniteInEachDoubleArgument) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), kInf, -kInf,
                        -std::numeric_limits<double>::quiet_NaN()};
  for (const DoubleArg& a : kDoubleArgs) {
    for (double v : bad) {
      Command c = valid_command(a.function, kNext);
      *a.field(c) = v;
      check_argument_refused(with(c), Reason::kNotFinite, a.function, a.index,
                             function_name(a.function));
    }
  }
}

TEST(CommandRefusal, SignallingNanBitsAreNotFiniteToo) {
  // 0x7FF0000000000001: a signalling NaN, written as raw bytes
  const std::uint8_t arguments[16] = {0x7F, 0xF0, 0, 0, 0, 0, 0, 0x01, 0, 0, 0, 0, 0, 0, 0, 0};
  const DecodeResult r =
      check_refused(hand_built(kKeyId, kNext, 0x02, arguments, 16), Reason::kNotFinite);
  LONGS_EQUAL(0, r.argument_index);
}

TEST(CommandRefusal, TheFirstBadArgumentIsTheReason) {
  Command c = valid_command(Function::kSetGoal, kNext);
  c.values[0] = 2000.0;
  c.values[1] = std::numeric_limits<double>::quiet_NaN();
  check_argument_refused(with(c), Reason::kOutOfRange, Function::kSetGoal, 0, "range first");
  c.values[0] = std::numeric_limits<double>::quiet_NaN();
  c.values[1] = 2000.0;
  check_argument_refused(with(c), Reason::kNotFinite, Function::kSetGoal, 0, "nan first");
}

TEST(CommandRefusal, DoubleRangeEdges) {
  constexpr double kXy = config::kMaxCommandCoordinateM;
  constexpr double kAngle = config::kMaxCommandAngleRad;
  constexpr double kAxis = config::kMaxCommandSemiAxisM;
  constexpr double kQ = config::kMaxCommandProcessNoise;
  constexpr double kR = config::kMaxCommandMeasurementVariance;
  constexpr double kGain = config::kMaxCommandGain;
  constexpr double kVeer = config::kMaxCommandVeerRadPerM;
  constexpr double kChi2 = config::kMaxCommandGateChi2;
  constexpr double kDanger = config::kMaxCommandDangerDistanceM;
  constexpr double kVarM2 = config::kMaxCommandVarianceM2;
  constexpr double kVarRad2 = config::kMaxCommandVarianceRad2;
  using F = Function;
  std::vector<Edge> edges;
  const auto coordinate = [&](F f, std::uint8_t i, bool low_alone, bool high_alone) {
    edges.push_back({arg_of(f, i), -kXy, down(-kXy), low_alone, nullptr});
    edges.push_back({arg_of(f, i), kXy, up(kXy), high_alone, nullptr});
  };
  const auto closed = [&](F f, std::uint8_t i, double lo, double hi) {
    edges.push_back({arg_of(f, i), lo, down(lo), true, nullptr});
    edges.push_back({arg_of(f, i), hi, up(hi), true, nullptr});
  };
  const auto positive = [&](F f, std::uint8_t i, double hi) {
    edges.push_back({arg_of(f, i), kTiny, 0.0, true, nullptr});
    edges.push_back({arg_of(f, i), kTiny, -1.0, true, nullptr});
    edges.push_back({arg_of(f, i), hi, up(hi), true, nullptr});
  };
  const auto below_one = [&](F f, std::uint8_t i) {  // a slip: [0, 1)
    edges.push_back({arg_of(f, i), 0.0, down(0.0), true, nullptr});
    edges.push_back({arg_of(f, i), down(1.0), 1.0, true, nullptr});
  };
  coordinate(F::kSetGoal, 0, true, true);
  coordinate(F::kSetGoal, 1, true, true);
  coordinate(F::kAddObstacle, 1, true, true);
  coordinate(F::kAddObstacle, 2, true, true);
  positive(F::kAddObstacle, 3, kAxis);
  positive(F::kAddObstacle, 4, kAxis);
  closed(F::kAddObstacle, 5, -kAngle, kAngle);
  for (std::uint8_t i : {0, 1, 2, 4, 5, 6}) {
    closed(F::kSetFilter, i, 0.0, kQ);
  }
  for (std::uint8_t i : {8, 9, 10}) {
    closed(F::kSetFilter, i, 0.0, kR);  // R from gains: r_diag may be 0
  }
  for (std::uint8_t i : {11, 12, 13}) {
    positive(F::kSetFilter, i, kGain);  // R from gains: each gain > 0
  }
  below_one(F::kSetFilter, 14);
  below_one(F::kSetFilter, 15);
  closed(F::kSetFilter, 16, -kVeer, kVeer);
  positive(F::kSetFilter, 18, kChi2);
  // R from r_diag: each variance > 0, and the gains may be 0.
  edges.push_back({arg_of(F::kSetFilter, 8), kTiny, 0.0, true, variances_for_r});
  edges.push_back({arg_of(F::kSetFilter, 9), kR, up(kR), true, variances_for_r});
  edges.push_back({arg_of(F::kSetFilter, 10), kTiny, 0.0, true, variances_for_r});
  edges.push_back({arg_of(F::kSetFilter, 11), 0.0, down(0.0), true, variances_for_r});
  edges.push_back({arg_of(F::kSetFilter, 13), kGain, up(kGain), true, variances_for_r});
  positive(F::kSetRangeMap, 1, kDanger);
  closed(F::kSetPoseMargin, 0, 0.0, config::kMaxCommandPoseMarginSigmas);
  coordinate(F::kSetPose, 0, true, true);
  coordinate(F::kSetPose, 1, true, true);
  closed(F::kSetPose, 2, -kAngle, kAngle);
  closed(F::kSetPose, 3, 0.0, kVarM2);
  closed(F::kSetPose, 4, 0.0, kVarM2);
  closed(F::kSetPose, 5, 0.0, kVarRad2);
  // A minimum at the top of its range leaves no room for its maximum, and the reverse.
  coordinate(F::kSetWorkspace, 0, true, false);
  coordinate(F::kSetWorkspace, 1, true, false);
  coordinate(F::kSetWorkspace, 2, false, true);
  coordinate(F::kSetWorkspace, 3, false, true);
  coordinate(F::kAddLandmark, 0, true, true);
  coordinate(F::kAddLandmark, 1, true, true);
  positive(F::kAddLandmark, 2, kAxis);
  for (std::uint8_t i : {0, 1, 2, 3}) {
    coordinate(F::kAddLineLandmark, i, true, true);
  }
  closed(F::kAddLineLandmark, 4, 0.0, kAxis);  // a line's radius may be 0
  std::size_t probed = 0;
  for (const Edge& e : edges) {
    {
      const char* name = function_name(e.arg.function);
      Command c = valid_command(e.arg.function, kNext);
      if (e.prepare != nullptr) {
        e.prepare(c);
      }
      if (e.edge_alone) {
        // WHEN the argument is exactly at its edge THEN accepted, the value kept exactly
        *e.arg.field(c) = e.edge;
        Command got = check_accepted(with(c), name);
        CHECK_TEXT(same_bits(e.edge, *e.arg.field(got)), name);
      }
      // WHEN it is just beyond THEN out of range, charged to that argument
      *e.arg.field(c) = e.beyond;
      check_argument_refused(with(c), Reason::kOutOfRange, e.arg.function, e.arg.index, name);
      ++probed;
    }
  }
  CHECK(probed > 90U);
}

TEST(CommandRefusal, ByteAndCountRangeEdges) {
  struct IntEdge {
    Function function;
    std::uint8_t index;
    void (*set)(Command&, std::uint32_t);
    std::uint32_t accepted[4];
    std::uint32_t refused[4];
  };
  const std::uint32_t kMaxIter = config::kMaxNavigationIterations;
  const std::uint32_t kSightings = config::kMaxCommandMinSightings;
  const std::uint32_t kMatches = config::kMaxCommandNoiseReferenceMatches;
  const IntEdge edges[] = {
      {Function::kAddObstacle,
       0,
       [](Command& c, std::uint32_t v) { c.obstacle_kind = static_cast<std::uint8_t>(v); },
       {0, 1, 1, 0},
       {2, 3, 0x80, 0xFF}},
      {Function::kSetMode,
       0,
       [](Command& c, std::uint32_t v) { c.mode = static_cast<std::uint8_t>(v); },
       {0, 1, 2, 2},
       {3, 4, 0x80, 0xFF}},
      {Function::kSetMode,
       1,
       [](Command& c, std::uint32_t v) { c.count = v; },
       {1, 2, kMaxIter - 1U, kMaxIter},
       {0, kMaxIter + 1U, 0x80000000U, 0xFFFFFFFFU}},
      {Function::kSetLandmarks,
       0,
       [](Command& c, std::uint32_t v) { c.count = v; },
       {1, 2, kSightings - 1U, kSightings},
       {0, kSightings + 1U, 0x80000000U, 0xFFFFFFFFU}},
      {Function::kSetFilter,
       19,
       [](Command& c, std::uint32_t v) { c.filter.noise_reference_matches = v; },
       {0, 1, kMatches - 1U, kMatches},
       {kMatches + 1U, kMatches + 2U, 0x80000000U, 0xFFFFFFFFU}},
  };
  for (const IntEdge& e : edges) {
    const char* name = function_name(e.function);
    for (std::uint32_t v : e.accepted) {
      Command c = valid_command(e.function, kNext);
      e.set(c, v);
      (void)check_accepted(with(c), name);
    }
    for (std::uint32_t v : e.refused) {
      Command c = valid_command(e.function, kNext);
      e.set(c, v);
      check_argument_refused(with(c), Reason::kOutOfRange, e.function, e.index, name);
    }
  }
}

TEST(CommandRefusal, SetFilterFlagBytesOtherThanZeroAndOne) {
  // The flags' byte offsets in set_filter's arguments, from its layout: separate after q[3],
  // from_gains after q_turn[3], the gate flag after r, gains, the slips and veer.
  struct Flag {
    std::size_t offset;
    std::uint8_t index;
  };
  const Flag flags[] = {{24, 3}, {24 + 1 + 24, 7}, {24 + 1 + 24 + 1 + 24 + 24 + 24, 17}};
  for (const Flag& flag : flags) {
    for (std::uint8_t v : {std::uint8_t{2}, std::uint8_t{0x80}, std::uint8_t{0xFF}}) {
      Packet p = encode(valid_command(Function::kSetFilter, kNext));
      CHECK(p.bytes[kArgumentsAt + flag.offset] == 1U);  // the flag is where the layout says
      p.bytes[kArgumentsAt + flag.offset] = v;
      resign(p);
      check_argument_refused(p, Reason::kOutOfRange, Function::kSetFilter, flag.index, "flag");
    }
  }
}

TEST(CommandRefusal, SetModeBadModeByte) {
  for (std::uint8_t mode : {std::uint8_t{3}, std::uint8_t{0xFF}}) {
    Command c = valid_command(Function::kSetMode, kNext);
    c.mode = mode;
    check_argument_refused(with(c), Reason::kOutOfRange, Function::kSetMode, 0, "mode");
  }
}

TEST(CommandRefusal, SetRangeMapLevelsOtherThanPowersOfTwoToSixteen) {
  for (unsigned level = 0; level < 256U; ++level) {
    Command c = valid_command(Function::kSetRangeMap, kNext);
    c.level_px = static_cast<std::uint8_t>(level);
    const bool valid = level == 1U || level == 2U || level == 4U || level == 8U || level == 16U;
    if (valid) {
      LONGS_EQUAL(level, check_accepted(with(c), "level").level_px);
    } else {
      check_argument_refused(with(c), Reason::kOutOfRange, Function::kSetRangeMap, 0, "level");
    }
  }
}

TEST(CommandRefusal, WorkspaceMinimumNotBelowMaximum) {
  struct Case {
    double v[4];
    std::uint8_t index;  // the argument that completes the violated pair
  };
  const Case cases[] = {
      {{1.0, -6.0, 1.0, 8.0}, 2},   // x_min == x_max
      {{2.0, -6.0, 1.0, 8.0}, 2},   // x_min > x_max
      {{-5.0, 3.0, 7.0, 3.0}, 3},   // y_min == y_max
      {{-5.0, 4.0, 7.0, -4.0}, 3},  // y_min > y_max
      {{-0.0, -6.0, 0.0, 8.0}, 2},  // -0 == +0
  };
  for (const Case& k : cases) {
    Command c = valid_command(Function::kSetWorkspace, kNext);
    std::memcpy(c.values, k.v, sizeof k.v);
    check_argument_refused(with(c), Reason::kOutOfRange, Function::kSetWorkspace, k.index,
                           "workspace");
  }
  // The smallest workspace that is not empty is accepted.
  Command c = valid_command(Function::kSetWorkspace, kNext);
  c.values[2] = up(c.values[0]);
  c.values[3] = up(c.values[1]);
  (void)check_accepted(with(c), "thin workspace");
}

TEST(CommandRefusal, LineLandmarkWithBothEndsTheSame) {
  Command c = valid_command(Function::kAddLineLandmark, kNext);
  c.values[2] = c.values[0];
  c.values[3] = c.values[1];
  check_argument_refused(with(c), Reason::kOutOfRange, Function::kAddLineLandmark, 4, "line");
}
