#include "fsw/ccsds/crc16.hpp"
#include "fsw/ccsds/packet.hpp"
#include "fsw/config/link_config.hpp"

#include <cstddef>
#include <cstdint>

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using ccsds::Status;

namespace {

ccsds::PacketSpec spec() {
  ccsds::PacketSpec s;
  s.type = ccsds::PacketType::kTelecommand;
  s.apid = 0x042;
  s.sequence_count = 77;
  s.time = ccsds::CucTime{1234U, 0x8000U};
  return s;
}

}  // namespace

TEST_GROUP(Packet) {
  std::uint8_t data[5] = {0xDE, 0xAD, 0x00, 0xBE, 0xEF};
  std::uint8_t packet[config::kMaxPacketBytes] = {};
  std::size_t written = 0;
  ccsds::ParsedPacket parsed;
};

TEST(Packet, BuildsHeadersDataAndCrc) {
  // GIVEN 5 bytes of user data
  // WHEN a packet is built
  CHECK(ccsds::build_packet(spec(), data, sizeof(data), packet, sizeof(packet), written) ==
        Status::kOk);
  // THEN it is 6 + 6 + 5 + 2 bytes, the length field is 12, the CRC covers all before it
  LONGS_EQUAL(19, written);
  LONGS_EQUAL(0, packet[4]);
  LONGS_EQUAL(12, packet[5]);
  MEMCMP_EQUAL(data, packet + 12, sizeof(data));
  const std::uint16_t crc = ccsds::crc16_ccitt(packet, 17);
  LONGS_EQUAL(crc >> 8, packet[17]);
  LONGS_EQUAL(crc & 0xFF, packet[18]);
}

TEST(Packet, ParsesWhatItBuilds) {
  // GIVEN a built packet
  CHECK(ccsds::build_packet(spec(), data, sizeof(data), packet, sizeof(packet), written) ==
        Status::kOk);
  // WHEN parsed
  CHECK(ccsds::parse_packet(packet, written, parsed) == Status::kOk);
  // THEN the header, time and user data are those sent
  CHECK(parsed.header.type == ccsds::PacketType::kTelecommand);
  CHECK(parsed.header.has_secondary_header);
  LONGS_EQUAL(0x042, parsed.header.apid);
  LONGS_EQUAL(77, parsed.header.sequence_count);
  LONGS_EQUAL(1234, parsed.time.coarse_s);
  LONGS_EQUAL(0x8000, parsed.time.fine_2e16);
  LONGS_EQUAL(sizeof(data), parsed.user_data_bytes);
  MEMCMP_EQUAL(data, parsed.user_data, sizeof(data));
}

TEST(Packet, CarriesEmptyAndLargestUserData) {
  // GIVEN no user data, and the largest user data a packet holds
  CHECK(ccsds::build_packet(spec(), nullptr, 0, packet, sizeof(packet), written) == Status::kOk);
  CHECK(ccsds::parse_packet(packet, written, parsed) == Status::kOk);
  LONGS_EQUAL(0, parsed.user_data_bytes);
  static std::uint8_t big[config::kMaxUserDataBytes + 1] = {};
  // WHEN built THEN the largest fits the packet capacity exactly; one byte more is refused
  CHECK(ccsds::build_packet(spec(), big, config::kMaxUserDataBytes, packet, sizeof(packet),
                            written) == Status::kOk);
  LONGS_EQUAL(config::kMaxPacketBytes, written);
  CHECK(ccsds::parse_packet(packet, written, parsed) == Status::kOk);
  CHECK(ccsds::build_packet(spec(), big, config::kMaxUserDataBytes + 1, packet, sizeof(packet),
                            written) == Status::kTooLong);
  LONGS_EQUAL(0, written);
}

TEST(Packet, BuilderRefusesSmallBuffersAndBadFields) {
  // GIVEN a buffer one byte short, then an APID beyond 11 bits
  // WHEN built THEN each is refused and nothing is reported written
  CHECK(ccsds::build_packet(spec(), data, sizeof(data), packet, 18, written) ==
        Status::kBufferTooSmall);
  LONGS_EQUAL(0, written);
  ccsds::PacketSpec bad = spec();
  bad.apid = 0x800;
  CHECK(ccsds::build_packet(bad, data, sizeof(data), packet, sizeof(packet), written) ==
        Status::kFieldOutOfRange);
  CHECK(ccsds::build_packet(spec(), nullptr, 3, packet, sizeof(packet), written) ==
        Status::kFieldOutOfRange);
}

TEST(Packet, ParserRefusesEverySingleBitFlip) {
  // GIVEN a built packet
  CHECK(ccsds::build_packet(spec(), data, sizeof(data), packet, sizeof(packet), written) ==
        Status::kOk);
  // WHEN each bit of it is flipped in turn
  std::size_t accepted = 0;
  for (std::size_t bit = 0; bit < written * 8U; ++bit) {
    packet[bit / 8U] ^= static_cast<std::uint8_t>(1U << (bit % 8U));
    accepted += ccsds::parse_packet(packet, written, parsed) == Status::kOk ? 1U : 0U;
    packet[bit / 8U] ^= static_cast<std::uint8_t>(1U << (bit % 8U));
  }
  // THEN no corrupted packet is accepted
  LONGS_EQUAL(0, accepted);
}

TEST(Packet, ParserReportsWhyItRefused) {
  CHECK(ccsds::build_packet(spec(), data, sizeof(data), packet, sizeof(packet), written) ==
        Status::kOk);
  // GIVEN a packet cut short by one byte THEN the length field disagrees
  CHECK(ccsds::parse_packet(packet, written - 1, parsed) == Status::kLengthMismatch);
  // GIVEN fewer bytes than a primary header THEN too short
  CHECK(ccsds::parse_packet(packet, 4, parsed) == Status::kTooShort);
  // GIVEN more bytes than any packet may have THEN too long
  CHECK(ccsds::parse_packet(packet, config::kMaxPacketBytes + 1, parsed) == Status::kTooLong);
  // GIVEN a consistent header whose data field cannot hold the time and CRC THEN too short
  ccsds::PrimaryHeader tiny;
  tiny.data_field_bytes = 4;
  std::uint8_t small[10] = {};
  CHECK(ccsds::encode_primary_header(tiny, small, sizeof(small)) == Status::kOk);
  CHECK(ccsds::parse_packet(small, sizeof(small), parsed) == Status::kTooShort);
  // GIVEN a bad CRC THEN bad CRC
  packet[written - 1] ^= 0x01U;
  CHECK(ccsds::parse_packet(packet, written, parsed) == Status::kBadCrc);
  packet[written - 1] ^= 0x01U;
  // GIVEN the version bits set THEN bad version
  packet[0] ^= 0x40U;
  CHECK(ccsds::parse_packet(packet, written, parsed) == Status::kBadVersion);
}

TEST(Packet, ParserRefusesSegmentsAndMissingSecondaryHeaders) {
  // GIVEN consistent packets with a valid CRC but a segmented or header-less primary header
  CHECK(ccsds::build_packet(spec(), data, sizeof(data), packet, sizeof(packet), written) ==
        Status::kOk);
  const auto reseal = [this]() {
    const std::uint16_t crc = ccsds::crc16_ccitt(packet, written - 2);
    packet[written - 2] = static_cast<std::uint8_t>(crc >> 8);
    packet[written - 1] = static_cast<std::uint8_t>(crc);
  };
  packet[2] = static_cast<std::uint8_t>(packet[2] & 0x7FU);  // flags 0b01: first segment
  reseal();
  // WHEN parsed THEN refused for what they are
  CHECK(ccsds::parse_packet(packet, written, parsed) == Status::kSegmented);
  packet[2] = static_cast<std::uint8_t>(packet[2] | 0x80U);
  packet[0] = static_cast<std::uint8_t>(packet[0] & ~0x08U);  // secondary-header flag clear
  reseal();
  CHECK(ccsds::parse_packet(packet, written, parsed) == Status::kNoSecondaryHeader);
}
