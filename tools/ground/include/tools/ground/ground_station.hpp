#pragma once
// The ground's end of the command and telemetry link: it builds authenticated command packets
// (fsw/commanding's codec), frames them with COBS onto a byte link, and takes the telemetry
// frames coming back apart into the packet layouts of fsw/telemetry. Every space packet that
// crosses, either way, is offered to a tap (the pcap capture, a link log).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fsw/ccsds/cobs.hpp"
#include "fsw/ccsds/packet.hpp"
#include "fsw/commanding/command.hpp"
#include "fsw/config/link_config.hpp"
#include "fsw/telemetry/packets.hpp"
#include "hal/serial_link.hpp"

namespace rovernav::ground {

//! A range-map chunk: its header and points.
struct RangeMapChunk {
  telemetry::RangeMapChunkHeader header;
  std::vector<telemetry::RangeMapPoint> points;
};

//! One telemetry packet as received; `kind` says which member holds it.
struct Telemetry {
  enum class Kind : std::uint8_t { kAck, kHousekeeping, kNavigation, kEvent, kObstacle, kRangeMap };
  Kind kind;
  std::uint16_t apid;
  std::uint16_t sequence_count;
  std::uint64_t board_time_ns;  //!< from the CUC secondary header
  telemetry::Ack ack;
  telemetry::Housekeeping housekeeping;
  telemetry::NavigationRecord navigation;
  telemetry::EventPacket event;
  telemetry::ObstaclePacket obstacle;
  RangeMapChunk range_map;
};

//! Which way a packet went.
enum class Direction : std::uint8_t { kUplink, kDownlink };

//! Called with every whole space packet that crosses the link (`now_ns` is the ground's clock).
using WireTap = std::function<void(Direction direction, std::uint64_t now_ns,
                                   const std::uint8_t* packet, std::size_t size)>;

//! Counters of what came down.
struct GroundStats {
  std::uint32_t commands_sent;
  std::uint32_t packets;
  std::uint32_t frames_bad;     //!< COBS refused
  std::uint32_t packets_bad;    //!< the packet codec refused (CRC, length, ...)
  std::uint32_t unknown_apid;   //!< parsed, but no layout of ours
  std::uint32_t bad_layout;     //!< a known APID with the wrong user-data length
  std::uint32_t sequence_gaps;  //!< packets missing by the per-APID sequence counts
};

class GroundStation {
 public:
  //! `link` is the ground's end; `key` (config::kAuthKeyBytes) signs commands under `key_id`.
  GroundStation(hal::SerialLink* link, const std::uint8_t* key, std::uint16_t key_id);

  void set_tap(WireTap tap) { tap_ = std::move(tap); }

  //! Signs, frames and sends `command` (its key id and anti-replay number are the station's);
  //! returns the packet's sequence count, or -1 when it did not fit the link.
  int send(commanding::Command command, std::uint64_t now_ns);
  //! Frames and sends a whole packet as given (tests of the flight side's refusals).
  bool send_packet(const std::uint8_t* packet, std::size_t size, std::uint64_t now_ns);
  //! Sends raw bytes, unframed (garbage on the link).
  bool send_bytes(const std::uint8_t* bytes, std::size_t size);
  //! The packet send() would build now for `command` under anti-replay number
  //! `auth_sequence`, without sending it (for tampering and replays).
  std::vector<std::uint8_t> build(commanding::Command command, std::uint32_t auth_sequence);
  //! Recomputes a tampered command packet's MAC and CRC with the station's key, so that only
  //! the tampering is wrong with it.
  void resign(std::vector<std::uint8_t>* packet) const;
  //! Counts a command number as used (after sending a built packet).
  void consume_auth_sequence() { ++auth_sequence_; }

  //! Reads every waiting byte and decodes the frames they complete, oldest first.
  std::vector<Telemetry> poll(std::uint64_t now_ns);

  const GroundStats& stats() const { return stats_; }
  std::uint32_t next_auth_sequence() const { return auth_sequence_; }

 private:
  bool decode(const std::uint8_t* packet, std::size_t size, Telemetry* out);

  hal::SerialLink* link_;
  std::uint8_t key_[config::kAuthKeyBytes];
  std::uint16_t key_id_;
  std::uint16_t packet_sequence_ = 0;
  std::uint32_t auth_sequence_ = 1;
  ccsds::CobsDecoder decoder_;
  WireTap tap_;
  GroundStats stats_{};
  std::int32_t last_sequence_[config::kMaxTelemetryApid + 1] = {};
  bool seen_[config::kMaxTelemetryApid + 1] = {};
};

//! Reads a key file of exactly config::kAuthKeyBytes bytes; false with "<path>: <problem>".
bool read_key_file(const std::string& path, std::uint8_t* key, std::string* error);

//! The test key's file, generated at build (outside the source tree; never a flight key).
std::string default_test_key_path();

}  // namespace rovernav::ground
