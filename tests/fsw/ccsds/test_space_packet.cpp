#include "fsw/ccsds/space_packet.hpp"

#include <cstdint>

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using ccsds::Status;

namespace {

ccsds::PrimaryHeader telecommand() {
  ccsds::PrimaryHeader header;
  header.type = ccsds::PacketType::kTelecommand;
  header.has_secondary_header = true;
  header.apid = 0x123;
  header.sequence_flags = ccsds::kSequenceUnsegmented;
  header.sequence_count = 0x2ABC;
  header.data_field_bytes = 10;
  return header;
}

}  // namespace

TEST_GROUP(SpacePacket){};

TEST(SpacePacket, EncodesBigEndianFields) {
  // GIVEN a telecommand header, APID 0x123, count 0x2ABC, 10 data-field bytes
  std::uint8_t out[6] = {};
  // WHEN it is encoded
  LONGS_EQUAL(static_cast<int>(Status::kOk),
              static_cast<int>(ccsds::encode_primary_header(telecommand(), out, sizeof(out))));
  // THEN version 0, type 1, flag 1, APID; flags 0b11, count; length 10 - 1
  LONGS_EQUAL(0x19, out[0]);
  LONGS_EQUAL(0x23, out[1]);
  LONGS_EQUAL(0xEA, out[2]);
  LONGS_EQUAL(0xBC, out[3]);
  LONGS_EQUAL(0x00, out[4]);
  LONGS_EQUAL(0x09, out[5]);
}

TEST(SpacePacket, DecodesWhatItEncodes) {
  // GIVEN an encoded telemetry header with the largest APID and count, followed by its data field
  ccsds::PrimaryHeader sent = telecommand();
  sent.type = ccsds::PacketType::kTelemetry;
  sent.has_secondary_header = false;
  sent.apid = ccsds::kMaxApid;
  sent.sequence_count = ccsds::kMaxSequenceCount;
  sent.data_field_bytes = 3;
  std::uint8_t packet[9] = {};
  CHECK(ccsds::encode_primary_header(sent, packet, sizeof(packet)) == Status::kOk);
  // WHEN the whole packet is decoded
  ccsds::PrimaryHeader got;
  got.has_secondary_header = true;
  CHECK(ccsds::decode_primary_header(packet, sizeof(packet), got) == Status::kOk);
  // THEN every field comes back
  CHECK(got.type == ccsds::PacketType::kTelemetry);
  CHECK_FALSE(got.has_secondary_header);
  LONGS_EQUAL(ccsds::kMaxApid, got.apid);
  LONGS_EQUAL(ccsds::kSequenceUnsegmented, got.sequence_flags);
  LONGS_EQUAL(ccsds::kMaxSequenceCount, got.sequence_count);
  LONGS_EQUAL(3, got.data_field_bytes);
}

TEST(SpacePacket, RefusesFieldsBeyondTheirWidth) {
  // GIVEN headers each with one field too wide, and a buffer too small
  std::uint8_t out[6] = {};
  ccsds::PrimaryHeader apid = telecommand();
  apid.apid = ccsds::kMaxApid + 1U;
  ccsds::PrimaryHeader count = telecommand();
  count.sequence_count = ccsds::kMaxSequenceCount + 1U;
  ccsds::PrimaryHeader flags = telecommand();
  flags.sequence_flags = 4;
  ccsds::PrimaryHeader empty = telecommand();
  empty.data_field_bytes = 0;
  ccsds::PrimaryHeader huge = telecommand();
  huge.data_field_bytes = ccsds::kMaxDataFieldBytes + 1U;
  // WHEN each is encoded THEN each is refused
  CHECK(ccsds::encode_primary_header(apid, out, 6) == Status::kFieldOutOfRange);
  CHECK(ccsds::encode_primary_header(count, out, 6) == Status::kFieldOutOfRange);
  CHECK(ccsds::encode_primary_header(flags, out, 6) == Status::kFieldOutOfRange);
  CHECK(ccsds::encode_primary_header(empty, out, 6) == Status::kFieldOutOfRange);
  CHECK(ccsds::encode_primary_header(huge, out, 6) == Status::kFieldOutOfRange);
  CHECK(ccsds::encode_primary_header(telecommand(), out, 5) == Status::kBufferTooSmall);
}

TEST(SpacePacket, DecodeReportsShortBadVersionAndLengthMismatch) {
  // GIVEN a valid 16-byte packet (10 data-field bytes)
  std::uint8_t packet[16] = {};
  CHECK(ccsds::encode_primary_header(telecommand(), packet, sizeof(packet)) == Status::kOk);
  ccsds::PrimaryHeader got;
  // WHEN it is cut short, one byte long or short of its length field, or of version 1
  // THEN each is refused with its reason
  CHECK(ccsds::decode_primary_header(packet, 5, got) == Status::kTooShort);
  CHECK(ccsds::decode_primary_header(nullptr, 16, got) == Status::kTooShort);
  CHECK(ccsds::decode_primary_header(packet, 15, got) == Status::kLengthMismatch);
  std::uint8_t longer[17] = {};
  CHECK(ccsds::encode_primary_header(telecommand(), longer, sizeof(longer)) == Status::kOk);
  CHECK(ccsds::decode_primary_header(longer, 17, got) == Status::kLengthMismatch);
  packet[0] = static_cast<std::uint8_t>(packet[0] | 0x20U);
  CHECK(ccsds::decode_primary_header(packet, 16, got) == Status::kBadVersion);
}

TEST(SpacePacket, SequenceCountWrapsAtFourteenBits) {
  // GIVEN the last 14-bit count WHEN incremented THEN it wraps to 0; elsewhere it adds one
  LONGS_EQUAL(0, ccsds::next_sequence_count(ccsds::kMaxSequenceCount));
  LONGS_EQUAL(1, ccsds::next_sequence_count(0));
  LONGS_EQUAL(0x3FFF, ccsds::next_sequence_count(0x3FFE));
}
