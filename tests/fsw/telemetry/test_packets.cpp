// The telemetry layouts: each visits every field of its struct once, with a distinct name, in a
// wire size counted from the struct's declaration; what encode writes is wire_bytes long and
// decodes back; decode_exact refuses any other length; fields go big-endian.
#include "fsw/ccsds/wire.hpp"
#include "fsw/config/link_config.hpp"
#include "fsw/telemetry/packets.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::telemetry;

namespace {

constexpr std::size_t kMaxFields = 64;

//! Records what a layout visits: names, addresses, sizes.
struct Census {
  std::size_t fields = 0;
  std::size_t bytes = 0;
  const char* names[kMaxFields] = {};
  const void* addresses[kMaxFields] = {};
  template <class F>
  void operator()(const char* name, F& field) {
    if (fields < kMaxFields) {
      names[fields] = name;
      addresses[fields] = &field;
    }
    ++fields;
    bytes += sizeof(F);
  }
};

//! Gives field i a value of its type that no other field has and that uses all its bytes.
struct Filler {
  std::size_t i = 0;
  template <class F>
  void operator()(const char* /*name*/, F& field) {
    ++i;
    if constexpr (sizeof(F) == 1) {
      field = static_cast<F>(0x80U | i);
    } else {
      field = static_cast<F>(0x8070605040302010ULL + 0x0101010101010101ULL * i);
    }
  }
  void operator()(const char* /*name*/, double& field) {
    ++i;
    field = -1.0 / 3.0 * static_cast<double>(i);
  }
};

//! Copies every field's bits out in layout order.
struct Bits {
  std::size_t n = 0;
  std::uint64_t bits[kMaxFields] = {};
  template <class F>
  void operator()(const char* /*name*/, F& field) {
    std::uint64_t v = 0;
    std::memcpy(&v, &field, sizeof field);
    bits[n++] = v;
  }
};

//! Checks one layout against the counts taken from its struct's declaration.
template <class T>
void check_layout(std::size_t fields, std::size_t bytes, const char* what) {
  T packet{};
  Census census;
  layout(census, packet);
  // The field count and wire size counted by hand from packets.hpp's struct.
  LONGS_EQUAL_TEXT(fields, census.fields, what);
  LONGS_EQUAL_TEXT(bytes, census.bytes, what);
  LONGS_EQUAL_TEXT(bytes, wire_bytes<T>(), what);
  const auto* begin = reinterpret_cast<const std::uint8_t*>(&packet);
  for (std::size_t i = 0; i < census.fields; ++i) {
    // Every field once, inside the struct, with a name of its own.
    const auto* at = static_cast<const std::uint8_t*>(census.addresses[i]);
    CHECK_TEXT(at >= begin && at < begin + sizeof packet, census.names[i]);
    CHECK_TEXT(census.names[i] != nullptr && census.names[i][0] != '\0', what);
    for (std::size_t k = i + 1U; k < census.fields; ++k) {
      CHECK_TEXT(census.addresses[i] != census.addresses[k], census.names[k]);
      CHECK_TEXT(std::strcmp(census.names[i], census.names[k]) != 0, census.names[k]);
    }
  }
}

//! Encodes a packet with a distinct value in every field, checks its size, decodes it back.
template <class T>
void check_round_trip(const char* what) {
  T sent{};
  Filler filler;
  layout(filler, sent);
  std::uint8_t buffer[config::kMaxUserDataBytes + 8] = {};
  ccsds::WireWriter out(buffer, sizeof buffer);
  encode(sent, out);
  CHECK_FALSE(out.overflow());
  LONGS_EQUAL_TEXT(wire_bytes<T>(), out.written(), what);
  T got{};
  CHECK_TEXT(decode_exact(buffer, out.written(), got), what);
  Bits a;
  Bits b;
  layout(a, sent);
  layout(b, got);
  LONGS_EQUAL(a.n, b.n);
  MEMCMP_EQUAL(a.bits, b.bits, sizeof a.bits);
  // Another length is refused, and nothing is read from it.
  T untouched{};
  CHECK_FALSE(decode_exact(buffer, out.written() - 1U, untouched));
  CHECK_FALSE(decode_exact(buffer, out.written() + 1U, untouched));
  CHECK_FALSE(decode_exact(buffer, 0, untouched));
  Bits zero;
  layout(zero, untouched);
  const Bits none{};
  MEMCMP_EQUAL(none.bits, zero.bits, sizeof zero.bits);
  // A reader that runs short fails the decode.
  ccsds::WireReader in(buffer, out.written() - 1U);
  CHECK_FALSE(decode(in, got));
}

}  // namespace

TEST_GROUP(TelemetryPackets){};

TEST(TelemetryPackets, EachLayoutVisitsEveryFieldOnceInItsWireSize) {
  // Counted from the structs: Ack 2+2+4+1+1+1+1; Housekeeping a u64, 4 u8, 2 u32, 12 doubles,
  // 31 u32, 2 u8; NavigationRecord a u64, a u32, 9 doubles, 4 u8, 6 doubles, 3 u32, 2 doubles, a
  // u32, 2 doubles, 4 u8, 4 u64; EventPacket 4+8+2+1+4+4; ObstaclePacket 4 u8, 5 doubles; the chunk
  // header 4+2+2+1+1; a range point 3 i16, 2 u16, an i16, 2 u16, a u8.
  check_layout<Ack>(7, 12, "ack");
  check_layout<Housekeeping>(52, 8 + 4 + 8 + 12 * 8 + 31 * 4 + 2, "housekeeping");
  check_layout<NavigationRecord>(37, 8 + 4 + 72 + 4 + 48 + 12 + 16 + 4 + 16 + 4 + 32, "navigation");
  check_layout<EventPacket>(6, 23, "event");
  check_layout<ObstaclePacket>(9, 44, "obstacle");
  check_layout<RangeMapChunkHeader>(5, 10, "chunk header");
  check_layout<RangeMapPoint>(9, 17, "range point");
}

TEST(TelemetryPackets, EveryLayoutFitsAPacketAndAChunkFillsOne) {
  CHECK(wire_bytes<Housekeeping>() <= config::kMaxUserDataBytes);
  CHECK(wire_bytes<NavigationRecord>() <= config::kMaxUserDataBytes);
  LONGS_EQUAL(10 + config::kRangeMapPointsPerChunk * 17, kRangeMapChunkBytes);
  CHECK(kRangeMapChunkBytes <= config::kMaxUserDataBytes);
  // One more point would not fit.
  CHECK(kRangeMapChunkBytes + 17U > config::kMaxUserDataBytes);
}

TEST(TelemetryPackets, EncodeDecodeRoundTrip) {
  check_round_trip<Ack>("ack");
  check_round_trip<Housekeeping>("housekeeping");
  check_round_trip<NavigationRecord>("navigation");
  check_round_trip<EventPacket>("event");
  check_round_trip<ObstaclePacket>("obstacle");
  check_round_trip<RangeMapChunkHeader>("chunk header");
  check_round_trip<RangeMapPoint>("range point");
}

TEST(TelemetryPackets, AckBytesAreBigEndianInLayoutOrder) {
  const Ack ack{0x0102, 0x0304, 0x05060708U, 0x09, 0x0A, 0x0B, 0x0C};
  std::uint8_t out[12] = {};
  ccsds::WireWriter w(out, sizeof out);
  encode(ack, w);
  const std::uint8_t expected[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  MEMCMP_EQUAL(expected, out, sizeof out);
}

TEST(TelemetryPackets, EventBytesAreBigEndianWithSignedArguments) {
  const EventPacket e{0x01020304U, 0x05060708090A0B0CULL, 0x0D0E, 0x0F, -2, 0x10111213};
  std::uint8_t out[23] = {};
  ccsds::WireWriter w(out, sizeof out);
  encode(e, w);
  const std::uint8_t expected[23] = {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08,
                                     0x09, 0x0A, 0x0B, 0x0C, 0x0D, 0x0E, 0x0F, 0xFF,
                                     0xFF, 0xFF, 0xFE, 0x10, 0x11, 0x12, 0x13};
  MEMCMP_EQUAL(expected, out, sizeof out);
}

TEST(TelemetryPackets, ObstacleDoublesAreIeeeBinary64BigEndian) {
  const ObstaclePacket o{1, 2, 1, 0, 1.0, -2.0, 0.5, 0.25, 0.0};
  std::uint8_t out[44] = {};
  ccsds::WireWriter w(out, sizeof out);
  encode(o, w);
  const std::uint8_t head[4] = {1, 2, 1, 0};
  const std::uint8_t one[8] = {0x3F, 0xF0, 0, 0, 0, 0, 0, 0};
  const std::uint8_t minus_two[8] = {0xC0, 0x00, 0, 0, 0, 0, 0, 0};
  const std::uint8_t half[8] = {0x3F, 0xE0, 0, 0, 0, 0, 0, 0};
  MEMCMP_EQUAL(head, out, 4);
  MEMCMP_EQUAL(one, out + 4, 8);
  MEMCMP_EQUAL(minus_two, out + 12, 8);
  MEMCMP_EQUAL(half, out + 20, 8);
}

TEST(TelemetryPackets, RangePointFixedPointFieldsAreTwosComplementBigEndian) {
  const RangeMapPoint p{-1, 0x1234, -32768, 0xABCD, 1, -2, 255, 256, 16};
  std::uint8_t out[17] = {};
  ccsds::WireWriter w(out, sizeof out);
  encode(p, w);
  const std::uint8_t expected[17] = {0xFF, 0xFF, 0x12, 0x34, 0x80, 0x00, 0xAB, 0xCD, 0x00,
                                     0x01, 0xFF, 0xFE, 0x00, 0xFF, 0x01, 0x00, 0x10};
  MEMCMP_EQUAL(expected, out, sizeof out);
}
