#include "tools/ground/ground_station.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

#include "fsw/auth/hmac_sha256.hpp"
#include "fsw/ccsds/crc16.hpp"
#include "fsw/ccsds/wire.hpp"

namespace rovernav::ground {
namespace {

ccsds::CucTime cuc_of(std::uint64_t now_ns) {
  ccsds::CucTime t;
  (void)ccsds::cuc_from_board_ns(now_ns, t);
  return t;
}

template <class T>
bool decode_layout(const ccsds::ParsedPacket& p, T* out) {
  return telemetry::decode_exact(p.user_data, p.user_data_bytes, *out);
}

}  // namespace

GroundStation::GroundStation(hal::SerialLink* link, const std::uint8_t* key, std::uint16_t key_id)
    : link_(link), key_id_(key_id) {
  std::memcpy(key_, key, sizeof key_);
}

std::vector<std::uint8_t> GroundStation::build(commanding::Command command,
                                               std::uint32_t auth_sequence) {
  command.key_id = key_id_;
  command.auth_sequence = auth_sequence;
  std::vector<std::uint8_t> packet(config::kMaxPacketBytes);
  const std::size_t size = commanding::encode_command(command, packet_sequence_, cuc_of(0), key_,
                                                      packet.data(), packet.size());
  packet.resize(size);
  return packet;
}

void GroundStation::resign(std::vector<std::uint8_t>* packet) const {
  std::vector<std::uint8_t>& p = *packet;
  if (p.size() < ccsds::kPacketOverheadBytes + config::kAuthTagBytes) {
    return;
  }
  const std::size_t mac_at = p.size() - config::kPacketCrcBytes - config::kAuthTagBytes;
  auth::hmac_sha256_128(key_, config::kAuthKeyBytes, p.data(), mac_at, p.data() + mac_at);
  const std::uint16_t crc = ccsds::crc16_ccitt(p.data(), p.size() - config::kPacketCrcBytes);
  p[p.size() - 2] = static_cast<std::uint8_t>(crc >> 8U);
  p[p.size() - 1] = static_cast<std::uint8_t>(crc & 0xFFU);
}

int GroundStation::send(commanding::Command command, std::uint64_t now_ns) {
  command.key_id = key_id_;
  command.auth_sequence = auth_sequence_;
  std::uint8_t packet[config::kMaxPacketBytes];
  const std::uint16_t sequence = packet_sequence_;
  const std::size_t size =
      commanding::encode_command(command, sequence, cuc_of(now_ns), key_, packet, sizeof packet);
  if (size == 0U || !send_packet(packet, size, now_ns)) {
    return -1;
  }
  ++auth_sequence_;
  return sequence;
}

bool GroundStation::send_packet(const std::uint8_t* packet, std::size_t size,
                                std::uint64_t now_ns) {
  std::uint8_t frame[config::kMaxFrameBytes];
  std::size_t written = 0;
  if (ccsds::cobs_encode(packet, size, frame, sizeof frame, written) != ccsds::Status::kOk ||
      !send_bytes(frame, written)) {
    return false;
  }
  if (tap_) {
    tap_(Direction::kUplink, now_ns, packet, size);
  }
  packet_sequence_ = ccsds::next_sequence_count(packet_sequence_);
  ++stats_.commands_sent;
  return true;
}

bool GroundStation::send_bytes(const std::uint8_t* bytes, std::size_t size) {
  return link_->write(bytes, size) == size;
}

std::vector<Telemetry> GroundStation::poll(std::uint64_t now_ns) {
  std::vector<Telemetry> out;
  std::uint8_t bytes[4096];
  for (;;) {
    const std::size_t n = link_->read(bytes, sizeof bytes);
    if (n == 0U) {
      break;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const ccsds::CobsDecoder::Feed feed = decoder_.feed(bytes[i]);
      if (feed == ccsds::CobsDecoder::Feed::kBadFrame) {
        ++stats_.frames_bad;
      } else if (feed == ccsds::CobsDecoder::Feed::kFrame) {
        if (tap_) {
          tap_(Direction::kDownlink, now_ns, decoder_.frame(), decoder_.frame_bytes());
        }
        Telemetry t{};
        if (decode(decoder_.frame(), decoder_.frame_bytes(), &t)) {
          out.push_back(t);
        }
      }
    }
  }
  return out;
}

bool GroundStation::decode(const std::uint8_t* packet, std::size_t size, Telemetry* t) {
  ccsds::ParsedPacket p;
  if (ccsds::parse_packet(packet, size, p) != ccsds::Status::kOk) {
    ++stats_.packets_bad;
    return false;
  }
  ++stats_.packets;
  t->apid = p.header.apid;
  t->sequence_count = p.header.sequence_count;
  t->board_time_ns = ccsds::cuc_to_board_ns(p.time);
  if (t->apid <= config::kMaxTelemetryApid) {
    if (seen_[t->apid]) {
      const auto expected = static_cast<std::int32_t>(
          ccsds::next_sequence_count(static_cast<std::uint16_t>(last_sequence_[t->apid])));
      stats_.sequence_gaps += static_cast<std::uint32_t>(
          (static_cast<std::int32_t>(t->sequence_count) - expected + ccsds::kMaxSequenceCount + 1) %
          (ccsds::kMaxSequenceCount + 1));
    }
    seen_[t->apid] = true;
    last_sequence_[t->apid] = t->sequence_count;
  }
  bool ok = false;
  switch (t->apid) {
    case config::kApidAck:
      t->kind = Telemetry::Kind::kAck;
      ok = decode_layout(p, &t->ack);
      break;
    case config::kApidHousekeeping:
      t->kind = Telemetry::Kind::kHousekeeping;
      ok = decode_layout(p, &t->housekeeping);
      break;
    case config::kApidNavigation:
      t->kind = Telemetry::Kind::kNavigation;
      ok = decode_layout(p, &t->navigation);
      break;
    case config::kApidEvent:
      t->kind = Telemetry::Kind::kEvent;
      ok = decode_layout(p, &t->event);
      break;
    case config::kApidObstacle:
      t->kind = Telemetry::Kind::kObstacle;
      ok = decode_layout(p, &t->obstacle);
      break;
    case config::kApidRangeMap: {
      t->kind = Telemetry::Kind::kRangeMap;
      ccsds::WireReader in(p.user_data, p.user_data_bytes);
      ok = telemetry::decode(in, t->range_map.header) &&
           t->range_map.header.count <= config::kRangeMapPointsPerChunk &&
           in.remaining() ==
               t->range_map.header.count * telemetry::wire_bytes<telemetry::RangeMapPoint>();
      for (std::size_t i = 0; ok && i < t->range_map.header.count; ++i) {
        telemetry::RangeMapPoint point{};
        ok = telemetry::decode(in, point);
        t->range_map.points.push_back(point);
      }
      break;
    }
    default:
      ++stats_.unknown_apid;
      return false;
  }
  if (!ok) {
    ++stats_.bad_layout;
  }
  return ok;
}

bool read_key_file(const std::string& path, std::uint8_t* key, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open the key file";
    return false;
  }
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  if (bytes.size() != config::kAuthKeyBytes) {
    *error = path + ": a key is " + std::to_string(config::kAuthKeyBytes) +
             " bytes, this file has " + std::to_string(bytes.size());
    return false;
  }
  std::memcpy(key, bytes.data(), config::kAuthKeyBytes);
  return true;
}

std::string default_test_key_path() {
  return ROVERNAV_TEST_KEY_PATH;
}

}  // namespace rovernav::ground
