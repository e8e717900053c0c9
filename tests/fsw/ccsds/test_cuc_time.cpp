#include "fsw/ccsds/cuc_time.hpp"

#include <cstdint>

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using ccsds::Status;

namespace {
constexpr std::uint64_t kNsPerS = 1'000'000'000ULL;
constexpr std::uint64_t kFineStepNs = 15'259;  // ceil(1e9 / 65536)
}  // namespace

TEST_GROUP(CucTime){};

TEST(CucTime, SplitsSecondsAndFraction) {
  // GIVEN 12.5 s of board time
  ccsds::CucTime time;
  // WHEN converted THEN 12 coarse seconds and half of 65536
  CHECK(ccsds::cuc_from_board_ns(12 * kNsPerS + kNsPerS / 2, time) == Status::kOk);
  LONGS_EQUAL(12, time.coarse_s);
  LONGS_EQUAL(32768, time.fine_2e16);
  UNSIGNED_LONGS_EQUAL(12 * kNsPerS + kNsPerS / 2, ccsds::cuc_to_board_ns(time));
}

TEST(CucTime, EncodesBigEndianSixBytes) {
  // GIVEN coarse 0x01020304 and fine 0xA0B0
  const ccsds::CucTime time{0x01020304U, 0xA0B0U};
  std::uint8_t out[6] = {};
  // WHEN encoded THEN the bytes are in network order, and decode back
  CHECK(ccsds::encode_cuc(time, out, sizeof(out)) == Status::kOk);
  const std::uint8_t expected[6] = {0x01, 0x02, 0x03, 0x04, 0xA0, 0xB0};
  MEMCMP_EQUAL(expected, out, sizeof(out));
  ccsds::CucTime back;
  CHECK(ccsds::decode_cuc(out, sizeof(out), back) == Status::kOk);
  LONGS_EQUAL(time.coarse_s, back.coarse_s);
  LONGS_EQUAL(time.fine_2e16, back.fine_2e16);
  CHECK(ccsds::encode_cuc(time, out, 5) == Status::kBufferTooSmall);
  CHECK(ccsds::decode_cuc(out, 5, back) == Status::kTooShort);
}

TEST(CucTime, RoundTripsWithinOneFineStep) {
  // GIVEN board times spread over a day at odd nanosecond offsets
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const std::uint64_t ns = i * 86'413'000'007ULL + i * i * 7919ULL;
    // WHEN converted to CUC, to bytes, back and to nanoseconds
    ccsds::CucTime time;
    CHECK(ccsds::cuc_from_board_ns(ns, time) == Status::kOk);
    std::uint8_t bytes[6] = {};
    CHECK(ccsds::encode_cuc(time, bytes, sizeof(bytes)) == Status::kOk);
    ccsds::CucTime back;
    CHECK(ccsds::decode_cuc(bytes, sizeof(bytes), back) == Status::kOk);
    const std::uint64_t back_ns = ccsds::cuc_to_board_ns(back);
    // THEN the time never moves later and loses less than 1/65536 s
    CHECK(back_ns <= ns);
    CHECK(ns - back_ns < kFineStepNs);
    // AND the CUC value is a fixed point of the round trip
    ccsds::CucTime again;
    CHECK(ccsds::cuc_from_board_ns(back_ns, again) == Status::kOk);
    LONGS_EQUAL(time.coarse_s, again.coarse_s);
    LONGS_EQUAL(time.fine_2e16, again.fine_2e16);
  }
}

TEST(CucTime, RefusesTimesBeyondThirtyTwoBitSeconds) {
  // GIVEN the last representable second and the one after it
  ccsds::CucTime time;
  // WHEN converted THEN the first fits and the second is refused
  CHECK(ccsds::cuc_from_board_ns(0xFFFF'FFFFULL * kNsPerS + kNsPerS - 1U, time) == Status::kOk);
  UNSIGNED_LONGS_EQUAL(0xFFFF'FFFFU, time.coarse_s);
  LONGS_EQUAL(65535, time.fine_2e16);
  CHECK(ccsds::cuc_from_board_ns(0x1'0000'0000ULL * kNsPerS, time) == Status::kTimeOutOfRange);
}
