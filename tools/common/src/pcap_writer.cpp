// libpcap capture of the link (POSIX: mkstemp, fsync, rename, as file_io's atomic writes).
#include "tools/common/pcap_writer.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace rovernav::tools {
namespace {

constexpr std::uint32_t kPcapMagic = 0xa1b2c3d4;  // microsecond timestamps
constexpr std::uint16_t kPcapVersionMajor = 2;
constexpr std::uint16_t kPcapVersionMinor = 4;
constexpr std::uint32_t kLinkTypeEthernet = 1;
constexpr std::uint16_t kEtherTypeIpv4 = 0x0800;
constexpr std::uint8_t kIpProtocolUdp = 17;
constexpr std::uint8_t kIpTtl = 64;
constexpr std::uint16_t kIpDontFragment = 0x4000;  // flags field: DF, offset 0
constexpr std::uint64_t kNsPerS = 1000000000ULL;
constexpr std::uint64_t kNsPerUs = 1000ULL;
constexpr std::uint64_t kMaxPcapSeconds = 0xFFFFFFFFULL;  // ts_sec is 32 bits

constexpr std::uint8_t kRoverMac[6] = {0x02, 0x00, 0x00, 0x00, 0x00, 0x0a};
constexpr std::uint8_t kGroundMac[6] = {0x02, 0x00, 0x00, 0x00, 0x00, 0x01};
constexpr std::uint8_t kRoverIpv4[4] = {192, 0, 2, 10};
constexpr std::uint8_t kGroundIpv4[4] = {192, 0, 2, 1};

void put_le16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xFFU));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}

void put_le32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  put_le16(out, static_cast<std::uint16_t>(v & 0xFFFFU));
  put_le16(out, static_cast<std::uint16_t>(v >> 16));
}

void put_be16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v & 0xFFU));
}

void put_bytes(std::vector<std::uint8_t>& out, const std::uint8_t* bytes, std::size_t size) {
  out.insert(out.end(), bytes, bytes + size);
}

void set_be16(std::vector<std::uint8_t>& out, std::size_t at, std::uint16_t v) {
  out[at] = static_cast<std::uint8_t>(v >> 8);
  out[at + 1] = static_cast<std::uint8_t>(v & 0xFFU);
}

// The sum of the 16-bit words of the UDP pseudo-header (RFC 768).
std::uint32_t udp_pseudo_header_sum(const std::uint8_t* src, const std::uint8_t* dst,
                                    std::uint16_t udp_bytes) {
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i < 4; i += 2) {
    sum += (static_cast<std::uint32_t>(src[i]) << 8) | src[i + 1];
    sum += (static_cast<std::uint32_t>(dst[i]) << 8) | dst[i + 1];
  }
  return sum + kIpProtocolUdp + udp_bytes;
}

// Appends the Ethernet, IPv4 and UDP headers and the payload of one datagram to `out`.
void append_frame(LinkDirection dir, std::uint16_t ip_identification, const std::uint8_t* packet,
                  std::size_t bytes, std::vector<std::uint8_t>& out) {
  const bool down = dir == LinkDirection::kTelemetry;
  const std::uint8_t* src_ip = down ? kRoverIpv4 : kGroundIpv4;
  const std::uint8_t* dst_ip = down ? kGroundIpv4 : kRoverIpv4;
  put_bytes(out, down ? kGroundMac : kRoverMac, 6);
  put_bytes(out, down ? kRoverMac : kGroundMac, 6);
  put_be16(out, kEtherTypeIpv4);

  const std::size_t ip_at = out.size();
  const auto udp_bytes = static_cast<std::uint16_t>(kUdpHeaderBytes + bytes);
  out.push_back(0x45);  // version 4, 5 words of header
  out.push_back(0x00);  // DSCP/ECN
  put_be16(out, static_cast<std::uint16_t>(kIpv4HeaderBytes + udp_bytes));
  put_be16(out, ip_identification);
  put_be16(out, kIpDontFragment);
  out.push_back(kIpTtl);
  out.push_back(kIpProtocolUdp);
  put_be16(out, 0);  // header checksum, filled below
  put_bytes(out, src_ip, 4);
  put_bytes(out, dst_ip, 4);
  set_be16(out, ip_at + 10, internet_checksum(out.data() + ip_at, kIpv4HeaderBytes));

  const std::size_t udp_at = out.size();
  put_be16(out, pcap_udp_port(dir));
  put_be16(out, pcap_udp_port(dir));
  put_be16(out, udp_bytes);
  put_be16(out, 0);  // checksum, filled below
  put_bytes(out, packet, bytes);
  const std::uint16_t sum = internet_checksum(out.data() + udp_at, udp_bytes,
                                              udp_pseudo_header_sum(src_ip, dst_ip, udp_bytes));
  set_be16(out, udp_at + 6, sum == 0 ? 0xFFFF : sum);  // 0 would mean "no checksum"
}

}  // namespace

std::uint16_t internet_checksum(const std::uint8_t* bytes, std::size_t size,
                                std::uint32_t initial_sum) {
  std::uint64_t sum = initial_sum;
  for (std::size_t i = 0; i + 1 < size; i += 2) {
    sum += (static_cast<std::uint32_t>(bytes[i]) << 8) | bytes[i + 1];
  }
  if (size % 2 != 0) {
    sum += static_cast<std::uint32_t>(bytes[size - 1]) << 8;  // padded with a zero byte
  }
  for (int fold = 0; fold < 4 && (sum >> 16) != 0; ++fold) {
    sum = (sum & 0xFFFFU) + (sum >> 16);
  }
  return static_cast<std::uint16_t>(~sum & 0xFFFFU);
}

PcapWriter::~PcapWriter() {
  abandon();
}

bool PcapWriter::open(const std::string& path, std::string* error) {
  if (is_open()) {
    *error = path + ": a capture is already open (" + path_ + ")";
    return false;
  }
  std::string pattern = path + ".partial-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    *error = path + ": cannot create a temporary file beside it: " + std::strerror(errno);
    return false;
  }
  const mode_t mask = ::umask(0);
  ::umask(mask);
  std::FILE* file = ::fchmod(fd, 0666 & ~mask) == 0 ? ::fdopen(fd, "wb") : nullptr;
  path_ = path;
  partial_path_ = name.data();
  if (file == nullptr) {
    const int saved_errno = errno;
    ::close(fd);
    ::unlink(partial_path_.c_str());
    partial_path_.clear();
    *error = path + ": cannot open a temporary file beside it: " + std::strerror(saved_errno);
    return false;
  }
  file_ = file;
  packets_written_ = 0;
  ip_identification_ = 0;
  record_.clear();
  put_le32(record_, kPcapMagic);
  put_le16(record_, kPcapVersionMajor);
  put_le16(record_, kPcapVersionMinor);
  put_le32(record_, 0);  // thiszone: timestamps are UTC
  put_le32(record_, 0);  // sigfigs
  put_le32(record_, kPcapSnaplenBytes);
  put_le32(record_, kLinkTypeEthernet);
  if (std::fwrite(record_.data(), 1, record_.size(), file_) != record_.size()) {
    return fail(std::string("cannot write: ") + std::strerror(errno), error);
  }
  return true;
}

bool PcapWriter::write_packet(LinkDirection dir, std::uint64_t time_ns, const std::uint8_t* packet,
                              std::size_t bytes, std::string* error) {
  if (!is_open()) {
    *error = "pcap: write_packet without an open capture";
    return false;
  }
  const std::string index = "packet " + std::to_string(packets_written_);
  if (packet == nullptr && bytes > 0) {
    return fail(index + ": no bytes given", error);
  }
  if (bytes > kPcapMaxPayloadBytes) {
    return fail(index + ": " + std::to_string(bytes) + " bytes, more than a UDP datagram holds",
                error);
  }
  if (time_ns / kNsPerS > kMaxPcapSeconds) {
    return fail(index + ": time " + std::to_string(time_ns) + " ns beyond 2^32 s", error);
  }
  const auto frame_bytes = static_cast<std::uint32_t>(kPcapFrameOverheadBytes + bytes);
  record_.clear();
  put_le32(record_, static_cast<std::uint32_t>(time_ns / kNsPerS));
  put_le32(record_, static_cast<std::uint32_t>((time_ns % kNsPerS) / kNsPerUs));
  put_le32(record_, frame_bytes);  // captured: whole frame (below the snaplen)
  put_le32(record_, frame_bytes);  // on the wire
  append_frame(dir, ip_identification_, packet, bytes, record_);
  if (std::fwrite(record_.data(), 1, record_.size(), file_) != record_.size()) {
    return fail(index + ": cannot write: " + std::strerror(errno), error);
  }
  ++ip_identification_;
  ++packets_written_;
  return true;
}

bool PcapWriter::close(std::string* error) {
  if (!is_open()) {
    *error = "pcap: close without an open capture";
    return false;
  }
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) {
    return fail(std::string("cannot write: ") + std::strerror(errno), error);
  }
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0 || ::rename(partial_path_.c_str(), path_.c_str()) != 0) {
    return fail(std::string("cannot write: ") + std::strerror(errno), error);
  }
  partial_path_.clear();
  return true;
}

bool PcapWriter::fail(const std::string& problem, std::string* error) {
  *error = path_ + ": " + problem;
  abandon();
  return false;
}

void PcapWriter::abandon() {
  if (file_ != nullptr) {
    std::fclose(file_);
    file_ = nullptr;
  }
  if (!partial_path_.empty()) {
    ::unlink(partial_path_.c_str());
    partial_path_.clear();
  }
}

}  // namespace rovernav::tools
