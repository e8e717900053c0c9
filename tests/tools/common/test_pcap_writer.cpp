// The pcap writer: libpcap file and record headers, Ethernet/IPv4/UDP framing of space packets
// with valid checksums, and a capture that appears only when closed.
#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "fsw/ccsds/packet.hpp"
#include "fsw/config/link_config.hpp"
#include "tools/common/file_io.hpp"
#include "tools/common/pcap_writer.hpp"

// CppUTest last: its leak detector redefines new for what follows.
#include <CppUTest/TestHarness.h>

using rovernav::tools::internet_checksum;
using rovernav::tools::LinkDirection;
using rovernav::tools::PcapWriter;
namespace tools = rovernav::tools;
namespace ccsds = rovernav::ccsds;

namespace {

bool exists(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0;
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::string contents;
  std::string error;
  CHECK_TEXT(tools::read_file(path, &contents, &error), error.c_str());
  return std::vector<std::uint8_t>(contents.begin(), contents.end());
}

std::uint32_t le32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | (static_cast<std::uint32_t>(b[at + 1]) << 8) |
         (static_cast<std::uint32_t>(b[at + 2]) << 16) |
         (static_cast<std::uint32_t>(b[at + 3]) << 24);
}

std::uint16_t be16(const std::vector<std::uint8_t>& b, std::size_t at) {
  return static_cast<std::uint16_t>((b[at] << 8) | b[at + 1]);
}

// A space packet from the flight builder: `user_data_bytes` of a counting pattern.
std::vector<std::uint8_t> space_packet(ccsds::PacketType type, std::uint16_t apid,
                                       std::size_t user_data_bytes) {
  std::vector<std::uint8_t> data(user_data_bytes);
  for (std::size_t i = 0; i < data.size(); ++i) {
    data[i] = static_cast<std::uint8_t>(i);
  }
  ccsds::PacketSpec spec;
  spec.type = type;
  spec.apid = apid;
  spec.sequence_count = 16383;
  std::vector<std::uint8_t> packet(rovernav::config::kMaxPacketBytes);
  std::size_t written = 0;
  CHECK(ccsds::build_packet(spec, data.data(), data.size(), packet.data(), packet.size(),
                            written) == ccsds::Status::kOk);
  packet.resize(written);
  return packet;
}

// The RFC 768 pseudo-header sum, written out here independently of the writer.
std::uint32_t pseudo_header_sum(const std::vector<std::uint8_t>& frame, std::size_t ip_at) {
  std::uint32_t sum = 0;
  for (std::size_t i = 12; i < 20; i += 2) {
    sum += be16(frame, ip_at + i);  // source then destination address
  }
  return sum + 17U + be16(frame, ip_at + 20 + 4);
}

}  // namespace

TEST_GROUP(PcapWriter) {
  const std::string path = "test_pcap_writer.pcap";
  std::string error;
  void setup() override {
    std::remove(path.c_str());
  }
  void teardown() override {
    std::remove(path.c_str());
  }
};

TEST(PcapWriter, ChecksumMatchesThePublishedIpv4Example) {
  // GIVEN the IPv4 header of the Wikipedia "IPv4 header checksum" example, checksum zeroed
  const std::uint8_t header[20] = {0x45, 0x00, 0x00, 0x73, 0x00, 0x00, 0x40, 0x00, 0x40, 0x11,
                                   0x00, 0x00, 0xc0, 0xa8, 0x00, 0x01, 0xc0, 0xa8, 0x00, 0xc7};
  // WHEN it is summed  THEN the checksum is the published 0xb861
  LONGS_EQUAL(0xb861, internet_checksum(header, sizeof(header)));
  // AND an odd length is padded with a zero byte
  const std::uint8_t odd[3] = {0x12, 0x34, 0x56};
  const std::uint8_t padded[4] = {0x12, 0x34, 0x56, 0x00};
  LONGS_EQUAL(internet_checksum(padded, 4), internet_checksum(odd, 3));
}

TEST(PcapWriter, FileHeaderIsClassicLibpcapOnEthernet) {
  // GIVEN a capture opened and closed without packets
  PcapWriter writer;
  CHECK_TEXT(writer.open(path, &error), error.c_str());
  CHECK_TEXT(writer.close(&error), error.c_str());
  // THEN the file is the 24-byte header: magic, 2.4, zone 0, sigfigs 0, snaplen, Ethernet
  const std::vector<std::uint8_t> b = read_bytes(path);
  LONGS_EQUAL(tools::kPcapFileHeaderBytes, b.size());
  const std::uint8_t magic[4] = {0xd4, 0xc3, 0xb2, 0xa1};
  MEMCMP_EQUAL(magic, b.data(), 4);
  LONGS_EQUAL(2, b[4] | (b[5] << 8));
  LONGS_EQUAL(4, b[6] | (b[7] << 8));
  LONGS_EQUAL(0, le32(b, 8));
  LONGS_EQUAL(0, le32(b, 12));
  LONGS_EQUAL(65535, le32(b, 16));
  LONGS_EQUAL(1, le32(b, 20));
}

TEST(PcapWriter, RecordHeaderCarriesTimeInMicrosecondsAndTheFrameLength) {
  // GIVEN a 1024-byte telemetry packet at 12.345678999 s
  const std::vector<std::uint8_t> packet =
      space_packet(ccsds::PacketType::kTelemetry, 0x7FE, rovernav::config::kMaxUserDataBytes);
  LONGS_EQUAL(rovernav::config::kMaxPacketBytes, packet.size());
  PcapWriter writer;
  CHECK_TEXT(writer.open(path, &error), error.c_str());
  // WHEN it is written
  CHECK_TEXT(writer.write_packet(LinkDirection::kTelemetry, 12345678999ULL, packet.data(),
                                 packet.size(), &error),
             error.c_str());
  CHECK_TEXT(writer.close(&error), error.c_str());
  // THEN one record follows the file header: 12 s, 345678 us (truncated), 14+20+8+1024 bytes
  const std::vector<std::uint8_t> b = read_bytes(path);
  const std::size_t frame_bytes = 14 + 20 + 8 + packet.size();
  LONGS_EQUAL(24 + 16 + frame_bytes, b.size());
  LONGS_EQUAL(12, le32(b, 24));
  LONGS_EQUAL(345678, le32(b, 28));
  LONGS_EQUAL(frame_bytes, le32(b, 32));
  LONGS_EQUAL(frame_bytes, le32(b, 36));
  // AND the frame ends with the packet unchanged
  MEMCMP_EQUAL(packet.data(), b.data() + 24 + 16 + 42, packet.size());
}

TEST(PcapWriter, EachDirectionHasItsAddressesPortsAndValidChecksums) {
  // GIVEN a telemetry packet with an odd size and a telecommand, both written
  const std::vector<std::uint8_t> tm = space_packet(ccsds::PacketType::kTelemetry, 0x010, 17);
  const std::vector<std::uint8_t> tc = space_packet(ccsds::PacketType::kTelecommand, 0x040, 4);
  PcapWriter writer;
  CHECK_TEXT(writer.open(path, &error), error.c_str());
  CHECK(writer.write_packet(LinkDirection::kTelemetry, 1000, tm.data(), tm.size(), &error));
  CHECK(writer.write_packet(LinkDirection::kTelecommand, 2000, tc.data(), tc.size(), &error));
  LONGS_EQUAL(2, writer.packets_written());
  CHECK_TEXT(writer.close(&error), error.c_str());
  const std::vector<std::uint8_t> b = read_bytes(path);
  struct Expect {
    std::size_t frame_at;
    std::size_t payload_bytes;
    std::uint8_t src_host, dst_host;
    std::uint16_t port;
    std::uint16_t ip_identification;
  };
  const Expect expected[2] = {{24 + 16, tm.size(), 10, 1, 50000, 0},
                              {24 + 16 + 42 + tm.size() + 16, tc.size(), 1, 10, 50001, 1}};
  for (const Expect& e : expected) {
    const std::size_t ip = e.frame_at + 14;
    const std::size_t udp = ip + 20;
    // THEN the MACs are the locally administered pair, the EtherType IPv4
    LONGS_EQUAL(0x02, b[e.frame_at]);
    LONGS_EQUAL(e.dst_host, b[e.frame_at + 5]);
    LONGS_EQUAL(e.src_host, b[e.frame_at + 11]);
    LONGS_EQUAL(0x0800, be16(b, e.frame_at + 12));
    // AND IPv4: version 4, no options, total length, id, DF, TTL 64, UDP, 192.0.2.x addresses
    LONGS_EQUAL(0x45, b[ip]);
    LONGS_EQUAL(20 + 8 + e.payload_bytes, be16(b, ip + 2));
    LONGS_EQUAL(e.ip_identification, be16(b, ip + 4));
    LONGS_EQUAL(0x4000, be16(b, ip + 6));
    LONGS_EQUAL(64, b[ip + 8]);
    LONGS_EQUAL(17, b[ip + 9]);
    const std::uint8_t src[4] = {192, 0, 2, e.src_host};
    const std::uint8_t dst[4] = {192, 0, 2, e.dst_host};
    MEMCMP_EQUAL(src, b.data() + ip + 12, 4);
    MEMCMP_EQUAL(dst, b.data() + ip + 16, 4);
    // AND the header checksum verifies: the sum over the header, checksum included, is 0xFFFF
    LONGS_EQUAL(0, internet_checksum(b.data() + ip, 20));
    CHECK(be16(b, ip + 10) != 0);
    // AND UDP: the direction's port both ways, length, a non-zero checksum that verifies
    LONGS_EQUAL(e.port, be16(b, udp));
    LONGS_EQUAL(e.port, be16(b, udp + 2));
    LONGS_EQUAL(8 + e.payload_bytes, be16(b, udp + 4));
    CHECK(be16(b, udp + 6) != 0);
    LONGS_EQUAL(0,
                internet_checksum(b.data() + udp, 8 + e.payload_bytes, pseudo_header_sum(b, ip)));
  }
}

TEST(PcapWriter, TheCaptureAppearsOnlyOnClose) {
  // GIVEN an older file at the path
  std::string error_old;
  CHECK(tools::write_file_atomically(path, "old", &error_old));
  const std::vector<std::uint8_t> packet = space_packet(ccsds::PacketType::kTelemetry, 1, 8);
  PcapWriter writer;
  CHECK_TEXT(writer.open(path, &error), error.c_str());
  const std::string partial = writer.partial_path();
  CHECK(partial.rfind(path + ".partial", 0) == 0);
  // WHEN packets are written  THEN they go to the temporary file; the old file is untouched
  CHECK(writer.write_packet(LinkDirection::kTelemetry, 0, packet.data(), packet.size(), &error));
  CHECK(exists(partial));
  LONGS_EQUAL(3, read_bytes(path).size());
  // WHEN it is closed  THEN the capture replaces the old file and the temporary file is gone
  CHECK_TEXT(writer.close(&error), error.c_str());
  CHECK_FALSE(exists(partial));
  LONGS_EQUAL(24 + 16 + 42 + packet.size(), read_bytes(path).size());
  CHECK_FALSE(writer.is_open());
}

TEST(PcapWriter, AnAbandonedCaptureLeavesNothing) {
  const std::vector<std::uint8_t> packet = space_packet(ccsds::PacketType::kTelemetry, 1, 8);
  std::string partial;
  {
    // GIVEN a capture with a packet, destroyed without close()
    PcapWriter writer;
    CHECK_TEXT(writer.open(path, &error), error.c_str());
    partial = writer.partial_path();
    CHECK(writer.write_packet(LinkDirection::kTelemetry, 0, packet.data(), packet.size(), &error));
  }
  // THEN neither the capture nor its temporary file exists
  CHECK_FALSE(exists(path));
  CHECK_FALSE(exists(partial));
}

TEST(PcapWriter, AFailedWriteAbandonsTheCaptureAndNamesThePacket) {
  // GIVEN an open capture with one packet
  const std::vector<std::uint8_t> packet = space_packet(ccsds::PacketType::kTelemetry, 1, 8);
  PcapWriter writer;
  CHECK_TEXT(writer.open(path, &error), error.c_str());
  const std::string partial = writer.partial_path();
  CHECK(writer.write_packet(LinkDirection::kTelemetry, 0, packet.data(), packet.size(), &error));
  // WHEN the next packet's time is past the 32-bit seconds of a record
  const std::uint64_t too_late_ns = (std::uint64_t{1} << 32) * 1000000000ULL;
  CHECK_FALSE(writer.write_packet(LinkDirection::kTelemetry, too_late_ns, packet.data(),
                                  packet.size(), &error));
  // THEN the error names the file and packet 1, and nothing is left behind
  STRCMP_CONTAINS("test_pcap_writer.pcap: packet 1: time", error.c_str());
  CHECK_FALSE(writer.is_open());
  CHECK_FALSE(exists(partial));
  CHECK_FALSE(exists(path));
  CHECK_FALSE(writer.close(&error));
  // AND a datagram too large for UDP is refused the same way
  CHECK_TEXT(writer.open(path, &error), error.c_str());
  std::vector<std::uint8_t> huge(tools::kPcapMaxPayloadBytes + 1);
  CHECK_FALSE(
      writer.write_packet(LinkDirection::kTelecommand, 0, huge.data(), huge.size(), &error));
  STRCMP_CONTAINS("more than a UDP datagram holds", error.c_str());
  CHECK_FALSE(exists(path));
}

TEST(PcapWriter, AnUnwritableDirectoryIsAnErrorThatNamesThePath) {
  // GIVEN a path in a directory that does not exist
  PcapWriter writer;
  const std::string bad = "no_such_directory/x.pcap";
  // WHEN it is opened  THEN it fails naming the path, and nothing is open
  CHECK_FALSE(writer.open(bad, &error));
  STRCMP_CONTAINS("no_such_directory/x.pcap: cannot create", error.c_str());
  CHECK_FALSE(writer.is_open());
  CHECK_FALSE(writer.write_packet(LinkDirection::kTelemetry, 0, nullptr, 0, &error));
  CHECK_FALSE(exists(bad));
  // AND so is a path under a regular file
  CHECK(tools::write_file_atomically(path, "x", &error));
  CHECK_FALSE(writer.open(path + "/x.pcap", &error));
  STRCMP_CONTAINS("test_pcap_writer.pcap/x.pcap: cannot create", error.c_str());
}

TEST(PcapWriter, ACloseThatCannotRenameLeavesNothing) {
  // GIVEN a capture whose path is a directory (the temporary file beside it can be made)
  const std::string dir = "test_pcap_writer_dir.pcap";
  CHECK(::mkdir(dir.c_str(), 0755) == 0);
  PcapWriter writer;
  CHECK_TEXT(writer.open(dir, &error), error.c_str());
  const std::string partial = writer.partial_path();
  CHECK(exists(partial));
  // WHEN it is closed  THEN the rename fails naming the path, and the temporary file is gone
  CHECK_FALSE(writer.close(&error));
  STRCMP_CONTAINS("test_pcap_writer_dir.pcap: cannot write", error.c_str());
  CHECK_FALSE(exists(partial));
  CHECK(::rmdir(dir.c_str()) == 0);
}
