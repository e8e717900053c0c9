#include "fsw/ccsds/cobs.hpp"
#include "fsw/config/link_config.hpp"

#include <cstddef>
#include <cstdint>

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using ccsds::CobsDecoder;
using ccsds::Status;

namespace {

//! Feeds `size` bytes; returns the number of kFrame results and copies the last frame out.
std::size_t feed_all(CobsDecoder& decoder, const std::uint8_t* bytes, std::size_t size,
                     std::uint8_t* last, std::size_t& last_bytes) {
  std::size_t frames = 0;
  for (std::size_t i = 0; i < size; ++i) {
    if (decoder.feed(bytes[i]) == CobsDecoder::Feed::kFrame) {
      ++frames;
      last_bytes = decoder.frame_bytes();
      for (std::size_t k = 0; k < last_bytes; ++k) {
        last[k] = decoder.frame()[k];
      }
    }
  }
  return frames;
}

void check_vector(const std::uint8_t* in, std::size_t in_bytes, const std::uint8_t* expected,
                  std::size_t expected_bytes) {
  std::uint8_t out[config::kMaxFrameBytes] = {};
  std::size_t written = 0;
  CHECK(ccsds::cobs_encode(in, in_bytes, out, sizeof(out), written) == Status::kOk);
  LONGS_EQUAL(expected_bytes, written);
  MEMCMP_EQUAL(expected, out, expected_bytes);
  static CobsDecoder decoder;
  std::uint8_t back[config::kMaxPacketBytes] = {};
  std::size_t back_bytes = 0;
  LONGS_EQUAL(1, feed_all(decoder, out, written, back, back_bytes));
  LONGS_EQUAL(in_bytes, back_bytes);
  MEMCMP_EQUAL(in, back, in_bytes);
}

}  // namespace

TEST_GROUP(Cobs){};

TEST(Cobs, EncodesThePublishedExamples) {
  // GIVEN the examples of Cheshire and Baker's scheme (as listed with the algorithm)
  // WHEN encoded THEN the bytes match, and decoding gives the input back
  const std::uint8_t a[] = {0x00};
  const std::uint8_t ea[] = {0x01, 0x01, 0x00};
  check_vector(a, sizeof(a), ea, sizeof(ea));
  const std::uint8_t b[] = {0x00, 0x00};
  const std::uint8_t eb[] = {0x01, 0x01, 0x01, 0x00};
  check_vector(b, sizeof(b), eb, sizeof(eb));
  const std::uint8_t c[] = {0x11, 0x22, 0x00, 0x33};
  const std::uint8_t ec[] = {0x03, 0x11, 0x22, 0x02, 0x33, 0x00};
  check_vector(c, sizeof(c), ec, sizeof(ec));
  const std::uint8_t d[] = {0x11, 0x00, 0x00, 0x00};
  const std::uint8_t ed[] = {0x02, 0x11, 0x01, 0x01, 0x01, 0x00};
  check_vector(d, sizeof(d), ed, sizeof(ed));
  const std::uint8_t e[] = {0x11, 0x22, 0x33, 0x44};
  const std::uint8_t ee[] = {0x05, 0x11, 0x22, 0x33, 0x44, 0x00};
  check_vector(e, sizeof(e), ee, sizeof(ee));
  check_vector(nullptr, 0, ea + 1, 2);  // the empty frame is 01 00
}

TEST(Cobs, SplitsRunsOf254NonZeroBytes) {
  // GIVEN 01..FE (254 bytes) and 01..FF (255 bytes)
  std::uint8_t in[255];
  std::uint8_t expected[258];
  for (std::size_t i = 0; i < 255; ++i) {
    in[i] = static_cast<std::uint8_t>(i + 1U);
  }
  // WHEN encoded THEN one full block; then a full block and a block of one
  expected[0] = 0xFF;
  for (std::size_t i = 0; i < 254; ++i) {
    expected[i + 1] = in[i];
  }
  expected[255] = 0x00;
  check_vector(in, 254, expected, 256);
  expected[255] = 0x02;
  expected[256] = 0xFF;
  expected[257] = 0x00;
  check_vector(in, 255, expected, 258);
}

TEST(Cobs, RoundTripsThePacketCapacityWithinTheFrameBound) {
  // GIVEN a packet-sized buffer of every byte value, zeros included
  static std::uint8_t in[config::kMaxPacketBytes];
  for (std::size_t i = 0; i < sizeof(in); ++i) {
    in[i] = static_cast<std::uint8_t>((i * 7U) % 256U);
  }
  std::uint8_t out[config::kMaxFrameBytes];
  std::size_t written = 0;
  // WHEN encoded THEN no zero but the delimiter, within the bound, and it decodes back
  CHECK(ccsds::cobs_encode(in, sizeof(in), out, sizeof(out), written) == Status::kOk);
  CHECK(written <= config::kMaxFrameBytes);
  for (std::size_t i = 0; i + 1 < written; ++i) {
    CHECK(out[i] != 0U);
  }
  LONGS_EQUAL(0, out[written - 1]);
  static CobsDecoder decoder;
  static std::uint8_t back[config::kMaxPacketBytes];
  std::size_t back_bytes = 0;
  LONGS_EQUAL(1, feed_all(decoder, out, written, back, back_bytes));
  LONGS_EQUAL(sizeof(in), back_bytes);
  MEMCMP_EQUAL(in, back, sizeof(in));
}

TEST(Cobs, EncoderRefusesSmallBuffersAndOverlongInput) {
  // GIVEN a 4-byte input and a 5-byte buffer (the bound is 6)
  const std::uint8_t in[] = {1, 2, 3, 4};
  std::uint8_t out[config::kMaxFrameBytes + 8];
  std::size_t written = 9;
  // WHEN encoded THEN refused, nothing written; likewise input beyond a packet
  CHECK(ccsds::cobs_encode(in, sizeof(in), out, 5, written) == Status::kBufferTooSmall);
  LONGS_EQUAL(0, written);
  static std::uint8_t big[config::kMaxPacketBytes + 1] = {};
  CHECK(ccsds::cobs_encode(big, sizeof(big), out, sizeof(out), written) == Status::kTooLong);
}

TEST(Cobs, ResynchronisesAfterALostByte) {
  // GIVEN three framed messages, the middle one with its last byte lost on the link
  const std::uint8_t m1[] = {0x10, 0x00, 0x20};
  const std::uint8_t m2[] = {0x30, 0x40, 0x50};
  const std::uint8_t m3[] = {0x60, 0x00, 0x00, 0x70};
  std::uint8_t stream[64];
  std::size_t n = 0;
  std::size_t written = 0;
  CHECK(ccsds::cobs_encode(m1, sizeof(m1), stream + n, sizeof(stream) - n, written) == Status::kOk);
  n += written;
  CHECK(ccsds::cobs_encode(m2, sizeof(m2), stream + n, sizeof(stream) - n, written) == Status::kOk);
  stream[n + written - 2] = stream[n + written - 1];  // drop 0x50, keep the delimiter
  n += written - 1;
  CHECK(ccsds::cobs_encode(m3, sizeof(m3), stream + n, sizeof(stream) - n, written) == Status::kOk);
  n += written;
  // WHEN the stream is fed byte by byte
  CobsDecoder decoder;
  CobsDecoder::Feed results[64];
  for (std::size_t i = 0; i < n; ++i) {
    results[i] = decoder.feed(stream[i]);
  }
  // THEN the first and third decode, the second is counted bad, and the third is intact
  LONGS_EQUAL(2, decoder.frames());
  LONGS_EQUAL(1, decoder.bad_frames());
  CHECK(results[n - 1] == CobsDecoder::Feed::kFrame);
  LONGS_EQUAL(sizeof(m3), decoder.frame_bytes());
  MEMCMP_EQUAL(m3, decoder.frame(), sizeof(m3));
}

TEST(Cobs, ResynchronisesAfterGarbageAndIgnoresIdleDelimiters) {
  // GIVEN a receiver that starts mid-frame: garbage, a delimiter, idle delimiters, a frame
  const std::uint8_t message[] = {0xCA, 0xFE, 0x00, 0x01};
  std::uint8_t stream[32] = {0x05, 0x33, 0x00, 0x00, 0x00};
  std::size_t written = 0;
  CHECK(ccsds::cobs_encode(message, sizeof(message), stream + 5, sizeof(stream) - 5, written) ==
        Status::kOk);
  // WHEN fed
  CobsDecoder decoder;
  std::uint8_t last[config::kMaxPacketBytes];
  std::size_t last_bytes = 0;
  const std::size_t frames = feed_all(decoder, stream, 5 + written, last, last_bytes);
  // THEN the truncated garbage is one bad frame, the idle zeros nothing, the frame intact
  LONGS_EQUAL(1, frames);
  LONGS_EQUAL(1, decoder.bad_frames());
  LONGS_EQUAL(sizeof(message), last_bytes);
  MEMCMP_EQUAL(message, last, sizeof(message));
}

TEST(Cobs, CountsAnOverlongFrameAsBadAndRecovers) {
  // GIVEN more non-zero bytes than a packet holds before any delimiter (a lost delimiter)
  CobsDecoder decoder;
  std::size_t bad = 0;
  for (std::size_t i = 0; i < config::kMaxPacketBytes + 300U; ++i) {
    const std::uint8_t byte = (i % 255U) == 0U ? 0xFFU : 0x41U;
    bad += decoder.feed(byte) == CobsDecoder::Feed::kBadFrame ? 1U : 0U;
  }
  // WHEN the delimiter finally arrives THEN one bad frame, and the next frame decodes
  CHECK(decoder.feed(0x00) == CobsDecoder::Feed::kBadFrame);
  LONGS_EQUAL(0, bad);
  LONGS_EQUAL(1, decoder.bad_frames());
  const std::uint8_t frame[] = {0x02, 0x7E, 0x00};
  CHECK(decoder.feed(frame[0]) == CobsDecoder::Feed::kPending);
  CHECK(decoder.feed(frame[1]) == CobsDecoder::Feed::kPending);
  CHECK(decoder.feed(frame[2]) == CobsDecoder::Feed::kFrame);
  LONGS_EQUAL(1, decoder.frame_bytes());
  LONGS_EQUAL(0x7E, decoder.frame()[0]);
}
