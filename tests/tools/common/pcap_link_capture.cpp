// Writes captures of made-up link traffic for check_pcap_capture.cmake: space packets from
// fsw/ccsds build_packet through the pcap writer, each with the CSV listing of what was sent.
//   pcap_link_capture OUT_PREFIX
// writes OUT_PREFIX.pcap/.csv (good traffic), OUT_PREFIX_truncated.pcap/.csv (one packet one
// byte short of its length field), OUT_PREFIX_short.pcap/.csv (one packet without user data,
// shorter than tshark's ccsds dissector accepts) and OUT_PREFIX_badsum.pcap/.csv (the first
// packet's IPv4 checksum and the second's UDP checksum flipped after writing).
#include <cinttypes>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "fsw/ccsds/packet.hpp"
#include "fsw/config/link_config.hpp"
#include "tools/common/file_io.hpp"
#include "tools/common/pcap_writer.hpp"

namespace {

using rovernav::tools::LinkDirection;
namespace ccsds = rovernav::ccsds;
namespace config = rovernav::config;

//! One packet to send: which way, APID, count and user-data size.
struct Send {
  LinkDirection dir;
  std::uint16_t apid;
  std::uint16_t sequence_count;
  std::size_t user_data_bytes;
};

// Several APIDs both ways, a 16383 -> 0 wrap each way, sizes from tshark's 2-byte minimum
// through odd sizes to a full kMaxPacketBytes packet.
const std::vector<Send> kGoodTraffic = {
    {LinkDirection::kTelemetry, 0x010, 16381, 40},
    {LinkDirection::kTelecommand, 0x040, 0, 2},
    {LinkDirection::kTelemetry, 0x010, 16382, 40},
    {LinkDirection::kTelemetry, 0x011, 0, 2},
    {LinkDirection::kTelemetry, 0x010, 16383, 40},
    {LinkDirection::kTelecommand, 0x040, 1, 3},
    {LinkDirection::kTelemetry, 0x010, 0, 40},
    {LinkDirection::kTelemetry, 0x011, 1, 200},
    {LinkDirection::kTelecommand, 0x001, 16383, 17},
    {LinkDirection::kTelemetry, 0x7FE, 5, 17},
    {LinkDirection::kTelecommand, 0x001, 0, 64},
    {LinkDirection::kTelemetry, 0x011, 2, config::kMaxUserDataBytes},
    {LinkDirection::kTelecommand, 0x040, 2, config::kMaxUserDataBytes},
    {LinkDirection::kTelemetry, 0x010, 1, 41},
    {LinkDirection::kTelecommand, 0x7FE, 9, 255},
};

// Board time of packet i: sub-microsecond parts exercise the writer's truncation.
std::uint64_t board_time_ns(std::size_t i) {
  return 1000000000ULL + i * 12345678ULL + 999ULL;
}

// Builds one packet of `send` at `time_ns` into `out`; false when the builder refuses.
bool make_packet(const Send& send, std::uint64_t time_ns, std::vector<std::uint8_t>* out) {
  ccsds::PacketSpec spec;
  spec.type = send.dir == LinkDirection::kTelemetry ? ccsds::PacketType::kTelemetry
                                                    : ccsds::PacketType::kTelecommand;
  spec.apid = send.apid;
  spec.sequence_count = send.sequence_count;
  if (ccsds::cuc_from_board_ns(time_ns, spec.time) != ccsds::Status::kOk) {
    return false;
  }
  std::vector<std::uint8_t> user_data(send.user_data_bytes);
  for (std::size_t b = 0; b < user_data.size(); ++b) {
    user_data[b] = static_cast<std::uint8_t>(b * 37U + send.apid);
  }
  out->assign(config::kMaxPacketBytes, 0);
  std::size_t written = 0;
  const ccsds::Status status = ccsds::build_packet(spec, user_data.data(), user_data.size(),
                                                   out->data(), out->size(), written);
  out->resize(written);
  return status == ccsds::Status::kOk;
}

// Writes `traffic` as prefix.pcap and its listing as prefix.csv; `cut_bytes_of` (an index, or
// traffic.size() for none) is written one byte short, the listing keeping its full size.
bool write_capture(const std::string& prefix, const std::vector<Send>& traffic,
                   std::size_t cut_bytes_of) {
  rovernav::tools::PcapWriter writer;
  std::string error;
  std::string csv = "board_time_s,direction,apid,sequence_count,packet_bytes\n";
  bool ok = writer.open(prefix + ".pcap", &error);
  for (std::size_t i = 0; ok && i < traffic.size(); ++i) {
    const Send& send = traffic[i];
    const std::uint64_t time_ns = board_time_ns(i);
    std::vector<std::uint8_t> packet;
    if (!make_packet(send, time_ns, &packet)) {
      std::fprintf(stderr, "pcap_link_capture: build_packet refused packet %zu\n", i);
      return false;
    }
    const std::size_t wire_bytes = i == cut_bytes_of ? packet.size() - 1 : packet.size();
    ok = writer.write_packet(send.dir, time_ns, packet.data(), wire_bytes, &error);
    char line[128];
    std::snprintf(line, sizeof(line), "%" PRIu64 ".%09" PRIu64 ",%s,%u,%u,%zu\n",
                  time_ns / std::uint64_t{1000000000}, time_ns % std::uint64_t{1000000000},
                  send.dir == LinkDirection::kTelemetry ? "tm" : "tc",
                  static_cast<unsigned>(send.apid), static_cast<unsigned>(send.sequence_count),
                  packet.size());
    csv += line;
  }
  ok = ok && writer.close(&error);
  ok = ok && rovernav::tools::write_file_atomically(prefix + ".csv", csv, &error);
  if (!ok) {
    std::fprintf(stderr, "pcap_link_capture: %s\n", error.c_str());
  }
  return ok;
}

// Flips every bit of the byte at `offset` of the file at `path`.
bool flip_byte(const std::string& path, long offset) {
  std::FILE* f = std::fopen(path.c_str(), "r+b");
  if (f == nullptr) {
    return false;
  }
  bool ok = std::fseek(f, offset, SEEK_SET) == 0;
  const int byte = ok ? std::fgetc(f) : EOF;
  ok = byte != EOF && std::fseek(f, offset, SEEK_SET) == 0 &&
       std::fputc(static_cast<std::uint8_t>(~byte), f) != EOF;
  return (std::fclose(f) == 0) && ok;
}

// Writes the two-packet capture prefix.pcap and corrupts the first packet's IPv4 checksum and
// the second's UDP checksum.
bool write_bad_checksums(const std::string& prefix) {
  namespace tools = rovernav::tools;
  const std::vector<Send> traffic(kGoodTraffic.begin(), kGoodTraffic.begin() + 2);
  std::vector<std::uint8_t> first;
  if (!write_capture(prefix, traffic, traffic.size()) ||
      !make_packet(traffic[0], board_time_ns(0), &first)) {
    return false;
  }
  const long first_frame =
      static_cast<long>(tools::kPcapFileHeaderBytes + tools::kPcapRecordHeaderBytes);
  const long ip_checksum = first_frame + static_cast<long>(tools::kEthernetHeaderBytes) + 10;
  const long second_frame =
      first_frame + static_cast<long>(tools::kPcapFrameOverheadBytes + first.size() +
                                      tools::kPcapRecordHeaderBytes);
  const long udp_checksum =
      second_frame + static_cast<long>(tools::kEthernetHeaderBytes + tools::kIpv4HeaderBytes) + 6;
  return flip_byte(prefix + ".pcap", ip_checksum) && flip_byte(prefix + ".pcap", udp_checksum);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: pcap_link_capture OUT_PREFIX\n");
    return 2;
  }
  const std::string prefix = argv[1];
  const std::vector<Send> truncated(kGoodTraffic.begin(), kGoodTraffic.begin() + 4);
  std::vector<Send> short_traffic(kGoodTraffic.begin(), kGoodTraffic.begin() + 4);
  short_traffic[2].user_data_bytes = 0;
  const bool ok = write_capture(prefix, kGoodTraffic, kGoodTraffic.size()) &&
                  write_capture(prefix + "_truncated", truncated, 2) &&
                  write_capture(prefix + "_short", short_traffic, short_traffic.size()) &&
                  write_bad_checksums(prefix + "_badsum");
  return ok ? 0 : 1;
}
