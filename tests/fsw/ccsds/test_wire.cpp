// The big-endian field writer and reader (CCSDS 133.0-B-2 section 1.6: the most significant byte
// first), against byte values known independently: 0x01020304 is 01 02 03 04, and IEEE 754
// binary64 1.0 is 3FF0000000000000, -2.0 is C000000000000000, binary32 1.0 is 3F800000.
#include "fsw/ccsds/wire.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using ccsds::WireReader;
using ccsds::WireWriter;

TEST_GROUP(Wire){};

TEST(Wire, WritesEachWidthMostSignificantByteFirst) {
  std::uint8_t out[64] = {};
  WireWriter w(out, sizeof out);
  w.u8(0xA5);
  w.u16(0x0102);
  w.u32(0x01020304U);
  w.u64(0x0102030405060708ULL);
  w.i16(-2);
  w.i32(-2);
  w.f32(1.0F);
  w.f64(1.0);
  w.f64(-2.0);
  const std::uint8_t expected[] = {
      0xA5,                                            // u8
      0x01, 0x02,                                      // u16
      0x01, 0x02, 0x03, 0x04,                          // u32
      0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08,  // u64
      0xFF, 0xFE,                                      // i16 -2, two's complement
      0xFF, 0xFF, 0xFF, 0xFE,                          // i32 -2
      0x3F, 0x80, 0x00, 0x00,                          // f32 1.0
      0x3F, 0xF0, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // f64 1.0
      0xC0, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // f64 -2.0
  };
  LONGS_EQUAL(sizeof expected, w.written());
  CHECK_FALSE(w.overflow());
  MEMCMP_EQUAL(expected, out, sizeof expected);
}

TEST(Wire, ReadsWhatItWrites) {
  std::uint8_t buffer[64] = {};
  WireWriter w(buffer, sizeof buffer);
  w.u8(0xFE);
  w.u16(0xBEEF);
  w.u32(0xDEADBEEFU);
  w.u64(0xFEDCBA9876543210ULL);
  w.i16(-32768);
  w.i32(-123456789);
  w.f32(-0.15625F);
  w.f64(-0.0);
  const std::uint8_t raw[3] = {0x00, 0x7F, 0x00};
  w.bytes(raw, sizeof raw);
  WireReader r(buffer, w.written());
  LONGS_EQUAL(0xFE, r.u8());
  LONGS_EQUAL(0xBEEF, r.u16());
  CHECK(r.u32() == 0xDEADBEEFU);
  CHECK(r.u64() == 0xFEDCBA9876543210ULL);
  LONGS_EQUAL(-32768, r.i16());
  LONGS_EQUAL(-123456789, r.i32());
  DOUBLES_EQUAL(-0.15625, r.f32(), 0.0);
  const double zero = r.f64();
  CHECK(zero == 0.0 && std::signbit(zero));
  std::uint8_t back[3] = {1, 1, 1};
  r.bytes(back, sizeof back);
  MEMCMP_EQUAL(raw, back, sizeof raw);
  LONGS_EQUAL(0, r.remaining());
  CHECK_FALSE(r.short_read());
}

TEST(Wire, ReadsKnownBigEndianBytes) {
  const std::uint8_t in[] = {0x01, 0x02, 0x03, 0x04, 0x3F, 0xF0, 0, 0, 0, 0, 0, 0};
  WireReader r(in, sizeof in);
  CHECK(r.u32() == 0x01020304U);
  DOUBLES_EQUAL(1.0, r.f64(), 0.0);
}

TEST(Wire, AWriteThatDoesNotFitSetsTheStickyFlagAndWritesNothingMore) {
  std::uint8_t out[6] = {0, 0, 0, 0, 0, 0x77};
  WireWriter w(out, 5);
  w.u32(0x01020304U);
  w.u16(0xAAAA);  // 2 bytes, 1 left: refused
  CHECK(w.overflow());
  w.u8(0xBB);  // would fit, but the writer is already overflowed
  LONGS_EQUAL(4, w.written());
  LONGS_EQUAL(0, out[4]);
  LONGS_EQUAL(0x77, out[5]);
  const std::uint8_t raw[2] = {1, 2};
  WireWriter b(out, 1);
  b.bytes(raw, sizeof raw);
  CHECK(b.overflow());
  LONGS_EQUAL(0, b.written());
}

TEST(Wire, AReadPastTheEndReadsZeroAndSetsTheStickyFlag) {
  const std::uint8_t in[] = {0x12, 0x34, 0x56};
  WireReader r(in, sizeof in);
  LONGS_EQUAL(0x1234, r.u16());
  LONGS_EQUAL(0, r.u16());  // one byte left: refused
  CHECK(r.short_read());
  LONGS_EQUAL(0, r.u8());  // the byte is there, but the reader is already short
  LONGS_EQUAL(0, r.remaining());
  LONGS_EQUAL(2, r.consumed());
  std::uint8_t out[4] = {9, 9, 9, 9};
  r.bytes(out, sizeof out);
  const std::uint8_t zeros[4] = {};
  MEMCMP_EQUAL(zeros, out, sizeof out);
}
