// The command codec: each function's argument layout (sizes from command.hpp's field lists),
// encode then decode for every function code, a packet built by hand from the documented layout
// against the codec's, the names, and the key table.
#include "command_test_support.hpp"
#include "fsw/commanding/command.hpp"
#include "fsw/config/navigation_config.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::commanding;
using namespace rovernav::commanding::test;

namespace {

//! Argument bytes counted from command.hpp's field comments (8 per double, 1 per byte or flag,
//! 4 per count), independently of the codec's table.
std::size_t documented_argument_bytes(Function f) {
  switch (f) {
    case Function::kSetGoal:
      return 2 * 8;  // x_m, y_m
    case Function::kAddObstacle:
      return 1 + 5 * 8;  // kind, x_m, y_m, a_m, b_m, tilt_rad
    case Function::kSetMode:
      return 1 + 4;  // mode, max_iterations
    case Function::kSetFilter:
      // q[3], separate, q_turn[3], from_gains, r[3], gains[3], drive and turn slip, veer,
      // gate flag, gate chi2, reference matches
      return 3 * 8 + 1 + 3 * 8 + 1 + 3 * 8 + 3 * 8 + 2 * 8 + 8 + 1 + 8 + 4;
    case Function::kSetRangeMap:
      return 1 + 8;  // level_px, danger_distance_m
    case Function::kSetLandmarks:
      return 4;  // min_sightings
    case Function::kSetPoseMargin:
      return 8;  // sigmas
    case Function::kSetPose:
      return 6 * 8;  // x, y, theta, P0 diagonal
    case Function::kSetWorkspace:
      return 4 * 8;
    case Function::kAddLandmark:
      return 3 * 8;
    case Function::kAddLineLandmark:
      return 5 * 8;
    default:
      return 0;
  }
}

struct Decoder {
  KeyTable keys;
  auth::ReplayWindow replay;
  Decoder() { (void)keys.load(kKeyId, good_key()); }
  DecodeResult decode(const Packet& p, Command& out) {
    return decode_command(p.bytes, p.size, keys, replay, out);
  }
};

}  // namespace

TEST_GROUP(CommandCodec){};

TEST(CommandCodec, EveryFunctionCodeIsCoveredByTheseTests) {
  // GIVEN the test's list of functions WHEN every byte value is asked about
  // THEN exactly the listed codes are known (a new code without tests fails here)
  std::size_t known = 0;
  for (unsigned code = 0; code < 256U; ++code) {
    bool listed = false;
    for (Function f : kAllFunctions) {
      listed = listed || static_cast<unsigned>(f) == code;
    }
    CHECK_EQUAL(listed, function_known(static_cast<std::uint8_t>(code)));
    known += listed ? 1U : 0U;
  }
  LONGS_EQUAL(18, known);
}

TEST(CommandCodec, ArgumentBytesAreTheDocumentedLayouts) {
  for (Function f : kAllFunctions) {
    LONGS_EQUAL_TEXT(documented_argument_bytes(f), argument_bytes(f), function_name(f));
  }
  LONGS_EQUAL(135, argument_bytes(Function::kSetFilter));
  LONGS_EQUAL(0, argument_bytes(static_cast<Function>(0x11)));
}

TEST(CommandCodec, EncodedSizeIsHeadersSecurityFunctionArgumentsMacAndCrc) {
  for (Function f : kAllFunctions) {
    const Packet p = encode(valid_command(f, 5));
    LONGS_EQUAL_TEXT(6 + 6 + 6 + 1 + documented_argument_bytes(f) + 16 + 2, p.size,
                     function_name(f));
  }
}

TEST(CommandCodec, RoundTripOfEveryFunctionCode) {
  for (Function f : kAllFunctions) {
    // GIVEN a valid command of the function, with distinctive arguments
    const Command sent = valid_command(f, 42);
    const Packet p = encode(sent, 1234);
    CHECK_TEXT(p.size > 0U, function_name(f));
    // WHEN a fresh decoder decodes its packet
    Decoder d;
    Command got{};
    const DecodeResult r = d.decode(p, got);
    // THEN it is accepted with every field as sent, and the packet's sequence count
    LONGS_EQUAL_TEXT(static_cast<int>(Reason::kNone), static_cast<int>(r.reason), function_name(f));
    LONGS_EQUAL(static_cast<int>(f), r.function_code);
    LONGS_EQUAL(1234, r.packet_sequence);
    Command expected = sent;
    expected.packet_sequence = 1234;
    const char* difference = first_difference(expected, got);
    CHECK_TEXT(difference == nullptr, difference);
  }
}

TEST(CommandCodec, RoundTripKeepsEveryFlagOfSetFilter) {
  // GIVEN set_filter with each flag cleared in turn (r from variances: gains may then be 0)
  for (int cleared = 0; cleared < 3; ++cleared) {
    Command sent = valid_command(Function::kSetFilter, 9);
    sent.filter.turn_noise_separate = cleared != 0;
    sent.filter.r_from_gains = cleared != 1;
    sent.filter.gate_enabled = cleared != 2;
    if (!sent.filter.r_from_gains) {
      sent.filter.gains[1] = 0.0;
    }
    Decoder d;
    Command got{};
    LONGS_EQUAL(static_cast<int>(Reason::kNone),
                static_cast<int>(d.decode(encode(sent), got).reason));
    Command expected = sent;
    expected.packet_sequence = 7;
    const char* difference = first_difference(expected, got);
    CHECK_TEXT(difference == nullptr, difference);
  }
}

TEST(CommandCodec, HandBuiltPacketFromTheLayoutDecodesAndMatchesTheEncoder) {
  // GIVEN set_goal (12.5, -7.25) written byte by byte: IEEE 754 binary64 big-endian,
  // 12.5 = 0x4029000000000000 and -7.25 = 0xC01D000000000000
  const std::uint8_t arguments[16] = {0x40, 0x29, 0, 0, 0, 0, 0, 0, 0xC0, 0x1D, 0, 0, 0, 0, 0, 0};
  const Packet hand = hand_built(kKeyId, 0x01020304U, 0x02, arguments, sizeof arguments);
  // WHEN decoded THEN it is set_goal with those values, key id and anti-replay number
  Decoder d;
  Command got{};
  LONGS_EQUAL(static_cast<int>(Reason::kNone), static_cast<int>(d.decode(hand, got).reason));
  CHECK(got.function == Function::kSetGoal);
  DOUBLES_EQUAL(12.5, got.values[0], 0.0);
  DOUBLES_EQUAL(-7.25, got.values[1], 0.0);
  LONGS_EQUAL(kKeyId, got.key_id);
  CHECK(got.auth_sequence == 0x01020304U);
  // AND the codec writes exactly the same bytes for that command
  Command c = command(Function::kSetGoal, 0x01020304U);
  c.values[0] = 12.5;
  c.values[1] = -7.25;
  const Packet coded = encode(c);
  LONGS_EQUAL(hand.size, coded.size);
  MEMCMP_EQUAL(hand.bytes, coded.bytes, hand.size);
  // AND the header says telecommand, secondary header, APID 0x040, unsegmented
  LONGS_EQUAL(0x18, coded.bytes[0]);
  LONGS_EQUAL(0x40, coded.bytes[1]);
  LONGS_EQUAL(0xC0, coded.bytes[2] & 0xC0);
}

TEST(CommandCodec, HandBuiltSetModeReadsItsCountBigEndian) {
  // GIVEN set_mode reactive with max_iterations bytes 00 00 01 02 (= 258)
  const std::uint8_t arguments[5] = {0x01, 0x00, 0x00, 0x01, 0x02};
  Decoder d;
  Command got{};
  LONGS_EQUAL(static_cast<int>(Reason::kNone),
              static_cast<int>(d.decode(hand_built(kKeyId, 1, 0x06, arguments, 5), got).reason));
  LONGS_EQUAL(1, got.mode);
  LONGS_EQUAL(258, got.count);
}

TEST(CommandCodec, AcceptingRecordsTheAntiReplayNumber) {
  // GIVEN a decoder that accepted number 10
  Decoder d;
  Command got{};
  LONGS_EQUAL(static_cast<int>(Reason::kNone),
              static_cast<int>(d.decode(encode(command(Function::kNoOp, 10)), got).reason));
  // THEN 10 is now a replay for that key, and 11 is fresh
  CHECK(d.replay.check(kKeyId, 10) == auth::ReplayStatus::kReplayed);
  CHECK(d.replay.check(kKeyId, 11) == auth::ReplayStatus::kFresh);
}

TEST(CommandCodec, EncodeRefusesANullKeyAndASmallBuffer) {
  const Command c = valid_command(Function::kSetFilter, 1);
  std::uint8_t out[config::kMaxPacketBytes];
  LONGS_EQUAL(0, encode_command(c, 0, ccsds::CucTime{}, nullptr, out, sizeof out));
  const std::size_t needed = 6 + 6 + 6 + 1 + 135 + 16 + 2;
  LONGS_EQUAL(0, encode_command(c, 0, ccsds::CucTime{}, good_key(), out, needed - 1));
  LONGS_EQUAL(needed, encode_command(c, 0, ccsds::CucTime{}, good_key(), out, needed));
}

TEST(CommandCodec, FunctionNamesParseBackAndAreDistinct) {
  for (Function f : kAllFunctions) {
    Function parsed = Function::kNoOp;
    CHECK_TEXT(parse_function_name(function_name(f), &parsed), function_name(f));
    CHECK(parsed == f);
    for (Function g : kAllFunctions) {
      CHECK(f == g || std::strcmp(function_name(f), function_name(g)) != 0);
    }
  }
  STRCMP_EQUAL("?", function_name(static_cast<Function>(0)));
  Function unchanged = Function::kStop;
  CHECK_FALSE(parse_function_name("fly", &unchanged));
  CHECK(unchanged == Function::kStop);
}

TEST(CommandCodec, ReasonNamesAreDistinct) {
  const int count = static_cast<int>(Reason::kCount);
  for (int a = 0; a < count; ++a) {
    CHECK(reason_name(static_cast<Reason>(a))[0] != '\0');
    CHECK(std::strcmp("?", reason_name(static_cast<Reason>(a))) != 0);
    for (int b = a + 1; b < count; ++b) {
      CHECK(std::strcmp(reason_name(static_cast<Reason>(a)), reason_name(static_cast<Reason>(b))) !=
            0);
    }
  }
}

TEST(CommandCodec, KeyTableLoadsForgetsAndRefusesBadIds) {
  KeyTable keys;
  POINTERS_EQUAL(nullptr, keys.key(0));
  CHECK(keys.load(0, good_key()));
  CHECK(keys.load(config::kMaxAuthKeyIds - 1U, other_key()));
  CHECK_FALSE(keys.load(config::kMaxAuthKeyIds, good_key()));
  CHECK_FALSE(keys.load(2, nullptr));
  MEMCMP_EQUAL(good_key(), keys.key(0), config::kAuthKeyBytes);
  MEMCMP_EQUAL(other_key(), keys.key(config::kMaxAuthKeyIds - 1U), config::kAuthKeyBytes);
  POINTERS_EQUAL(nullptr, keys.key(2));
  POINTERS_EQUAL(nullptr, keys.key(0xFFFF));
  keys.clear();
  POINTERS_EQUAL(nullptr, keys.key(0));
  POINTERS_EQUAL(nullptr, keys.key(config::kMaxAuthKeyIds - 1U));
}

TEST(CommandCodec, EachKeyIdVerifiesWithItsOwnKey) {
  // GIVEN two key ids with different keys
  KeyTable keys;
  CHECK(keys.load(1, good_key()));
  CHECK(keys.load(2, other_key()));
  auth::ReplayWindow replay;
  Command got{};
  Command c = command(Function::kNoOp, 5);
  c.key_id = 2;
  // WHEN a command names key 2 THEN it verifies under key 2's key only
  Packet p = encode(c, 7, other_key());
  LONGS_EQUAL(static_cast<int>(Reason::kNone),
              static_cast<int>(decode_command(p.bytes, p.size, keys, replay, got).reason));
  c.auth_sequence = 6;
  p = encode(c, 7, good_key());
  LONGS_EQUAL(static_cast<int>(Reason::kBadMac),
              static_cast<int>(decode_command(p.bytes, p.size, keys, replay, got).reason));
  // AND the anti-replay numbers of the key ids are separate
  c.key_id = 1;
  c.auth_sequence = 5;
  p = encode(c, 7, good_key());
  LONGS_EQUAL(static_cast<int>(Reason::kNone),
              static_cast<int>(decode_command(p.bytes, p.size, keys, replay, got).reason));
}
