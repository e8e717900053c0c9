#pragma once
// A capture of the command/telemetry link that Wireshark's `ccsds` dissector decodes: a classic
// libpcap file (magic 0xa1b2c3d4 written little-endian, version 2.4, snaplen 65535, link type
// Ethernet) where each space packet is the payload of one Ethernet/IPv4/UDP datagram.
//   telemetry (rover -> ground): 192.0.2.10:50000 -> 192.0.2.1:50000
//   commands  (ground -> rover): 192.0.2.1:50001  -> 192.0.2.10:50001
// The addresses are RFC 5737 documentation addresses and the MACs locally administered
// (rover 02:00:00:00:00:0a, ground 02:00:00:00:00:01): the link is not an IP network, the
// headers only carry the direction. Decode with (one command line)
//   tshark -r FILE -d udp.port==50000,ccsds -d udp.port==50001,ccsds
//          -o ccsds.global_pref_checkword:no
// (the dissector assumes the ISS secondary header and would read a checkword flag from our CUC
// time; it also reports packets under 16 bytes as malformed for the same reason).
// The file appears at its path only after a successful close(); until then it is written to a
// temporary file beside it, which any failure or a destructor without close() removes.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace rovernav::tools {

//! Which way a packet travels (as the CCSDS packet type: telemetry down, telecommands up).
enum class LinkDirection : std::uint8_t {
  kTelemetry,    //!< rover -> ground, UDP port 50000
  kTelecommand,  //!< ground -> rover, UDP port 50001
};

constexpr std::uint16_t kPcapTelemetryUdpPort = 50000;    //!< UDP port of telemetry
constexpr std::uint16_t kPcapTelecommandUdpPort = 50001;  //!< UDP port of telecommands
constexpr std::uint32_t kPcapSnaplenBytes = 65535;        //!< the file header's snapshot length
constexpr std::size_t kPcapFileHeaderBytes = 24;          //!< libpcap global header
constexpr std::size_t kPcapRecordHeaderBytes = 16;        //!< libpcap per-packet header
constexpr std::size_t kEthernetHeaderBytes = 14;          //!< two MACs and the EtherType
constexpr std::size_t kIpv4HeaderBytes = 20;              //!< IPv4 without options
constexpr std::size_t kUdpHeaderBytes = 8;                //!< ports, length, checksum
//! Bytes in front of each space packet in a record's frame.
constexpr std::size_t kPcapFrameOverheadBytes =
    kEthernetHeaderBytes + kIpv4HeaderBytes + kUdpHeaderBytes;
//! The largest payload the IPv4 total-length field and the snaplen both allow.
constexpr std::size_t kPcapMaxPayloadBytes = 65535 - kIpv4HeaderBytes - kUdpHeaderBytes;

//! The UDP destination (and source) port of a direction.
constexpr std::uint16_t pcap_udp_port(LinkDirection dir) {
  return dir == LinkDirection::kTelemetry ? kPcapTelemetryUdpPort : kPcapTelecommandUdpPort;
}

//! The RFC 1071 ones'-complement checksum of bytes[0, size) folded onto `initial_sum`.
std::uint16_t internet_checksum(const std::uint8_t* bytes, std::size_t size,
                                std::uint32_t initial_sum = 0);

//! Writes one capture file; not copyable, one file per object.
class PcapWriter {
 public:
  PcapWriter() = default;
  ~PcapWriter();
  PcapWriter(const PcapWriter&) = delete;
  PcapWriter& operator=(const PcapWriter&) = delete;

  //! Starts a capture for `path` in a temporary file beside it and writes the file header;
  //! false with *error = "<path>: <problem>" (also when already open).
  bool open(const std::string& path, std::string* error);

  //! Appends `packet[0, bytes)` as one datagram stamped `time_ns` (truncated to microseconds,
  //! below 2^32 s); on failure the capture is abandoned and its temporary file removed.
  bool write_packet(LinkDirection dir, std::uint64_t time_ns, const std::uint8_t* packet,
                    std::size_t bytes, std::string* error);

  //! Flushes, syncs and renames the capture to its path; on failure nothing is left behind.
  bool close(std::string* error);

  //! True between a successful open() and close() or a failure.
  bool is_open() const { return file_ != nullptr; }

  //! The temporary file being written (empty when not open).
  const std::string& partial_path() const { return partial_path_; }

  //! Records written since open().
  std::size_t packets_written() const { return packets_written_; }

 private:
  bool fail(const std::string& problem, std::string* error);
  void abandon();

  std::FILE* file_ = nullptr;
  std::string path_;
  std::string partial_path_;
  std::vector<std::uint8_t> record_;  // one record, reused so each packet is one fwrite
  std::uint16_t ip_identification_ = 0;
  std::size_t packets_written_ = 0;
};

}  // namespace rovernav::tools
