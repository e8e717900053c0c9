#pragma once
// Telemetry output: a static queue of whole space packets and the tick task that frames them
// (COBS) onto the byte link. A full queue makes room by dropping the oldest packet of the least
// important class present (housekeeping first, then range-map chunks, obstacles, navigation
// records); acknowledgements and events are never dropped for another packet, and every drop
// is counted. Events of the system log become packets here, a few per tick.
#include <cstddef>
#include <cstdint>

#include "fsw/ccsds/cobs.hpp"
#include "fsw/ccsds/wire.hpp"
#include "fsw/config/link_config.hpp"
#include "fsw/events/events.hpp"
#include "fsw/sched/scheduler.hpp"
#include "fsw/telemetry/packets.hpp"
#include "hal/serial_link.hpp"

namespace rovernav::telemetry {

//! Packet classes, least important last: the drop order is from the back.
enum class PacketClass : std::uint8_t {
  kAck = 0,
  kEvent = 1,
  kNavigation = 2,
  kObstacle = 3,
  kRangeMap = 4,
  kHousekeeping = 5,
  kCount = 6,
};

//! Event ids.
enum EventId : std::uint16_t {
  //! arg0 PacketClass refused, arg1 total refusals: the queue was full of acks and events.
  kEventTelemetryRefused = events::kTelemetryBase + 1,
};

//! The queue's counters.
struct QueueStats {
  std::uint32_t queued;                                                  //!< packets accepted
  std::uint32_t sent;                                                    //!< packets framed out
  std::uint32_t dropped[static_cast<std::size_t>(PacketClass::kCount)];  //!< by class
  std::uint32_t refused;  //!< new packets refused: nothing droppable was queued
};

//! Whole packets waiting for the link, each built (headers, CRC) when queued.
class TelemetryQueue {
 public:
  TelemetryQueue() = default;
  TelemetryQueue(const TelemetryQueue&) = delete;
  TelemetryQueue& operator=(const TelemetryQueue&) = delete;

  //! Builds the packet of `user[0, size)` on `apid` (with the board time and its APID's next
  //! sequence count) and queues it, dropping a less important one when full. False when it was
  //! refused (counted); safe from tick and background context.
  bool push(PacketClass cls, std::uint16_t apid, const std::uint8_t* user, std::size_t size);
  //! Encodes `packet` (a layout of packets.hpp) and pushes it.
  template <class T>
  bool send(PacketClass cls, std::uint16_t apid, const T& packet) {
    std::uint8_t user[wire_bytes<T>()];
    ccsds::WireWriter out(user, sizeof user);
    encode(packet, out);
    return push(cls, apid, user, out.written());
  }
  //! Moves the oldest packet to `out` (capacity config::kMaxPacketBytes); its size, 0 if none.
  std::size_t pop(std::uint8_t* out);
  //! Free slots now.
  std::size_t free_slots() const;
  //! Empties the queue and restarts every APID's count and the counters (a board restart).
  void clear();
  QueueStats stats() const;

 private:
  struct Slot {
    std::uint8_t bytes[config::kMaxPacketBytes];
    std::uint16_t size;
    PacketClass cls;
  };
  void remove_at(std::size_t position);

  Slot slots_[config::kTelemetryQueueSlots] = {};
  std::size_t order_[config::kTelemetryQueueSlots] = {};  // slot indices, oldest first
  std::size_t count_ = 0;
  std::uint16_t next_sequence_[config::kMaxTelemetryApid - config::kMinTelemetryApid + 1] = {};
  QueueStats stats_{};
};

//! The tick task that turns new events into packets and writes framed packets to the link as
//! fast as it takes them.
class Downlink final : public sched::Task {
 public:
  Downlink() = default;
  Downlink(const Downlink&) = delete;
  Downlink& operator=(const Downlink&) = delete;

  //! The link and the queue; false when one is missing.
  bool connect(hal::SerialLink* link, TelemetryQueue* queue);
  void run(std::uint32_t tick) override;
  //! Events overwritten in the log before they became packets.
  std::uint32_t events_lost() const { return events_lost_; }

 private:
  void packetise_events();

  hal::SerialLink* link_ = nullptr;
  TelemetryQueue* queue_ = nullptr;
  std::uint8_t packet_[config::kMaxPacketBytes] = {};
  std::uint8_t frame_[config::kMaxFrameBytes] = {};
  std::size_t frame_bytes_ = 0;
  std::size_t frame_sent_ = 0;
  std::uint32_t next_event_ = 0;  // the raise count of the next event to packetise
  std::uint32_t events_lost_ = 0;
};

}  // namespace rovernav::telemetry
