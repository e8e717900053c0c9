#include "fsw/telemetry/downlink.hpp"

#include <cstring>

#include "fsw/ccsds/packet.hpp"
#include "platform/critical_section.hpp"
#include "platform/time.hpp"

namespace rovernav::telemetry {
namespace {
constexpr auto kFirstDroppable = static_cast<std::size_t>(PacketClass::kNavigation);
}  // namespace

const char* ack_outcome_name(AckOutcome outcome) {
  switch (outcome) {
    case AckOutcome::kAccepted:
      return "accepted";
    case AckOutcome::kRejected:
      return "rejected";
    case AckOutcome::kCompleted:
      return "completed";
    case AckOutcome::kFailed:
      return "failed";
  }
  return "?";
}

bool TelemetryQueue::push(PacketClass cls, std::uint16_t apid, const std::uint8_t* user,
                          std::size_t size) {
  if (apid < config::kMinTelemetryApid || apid > config::kMaxTelemetryApid) {
    return false;
  }
  ccsds::CucTime time;
  (void)ccsds::cuc_from_board_ns(platform::monotonic_ns(), time);
  bool refused = false;
  std::uint32_t refusals = 0;
  {
    const platform::CriticalSection lock;
    if (count_ == config::kTelemetryQueueSlots) {
      // Room from the least important class queued, oldest first, but never from a class more
      // important than the new packet's, nor from acknowledgements and events.
      const std::size_t lowest = static_cast<std::size_t>(cls) > kFirstDroppable
                                     ? static_cast<std::size_t>(cls)
                                     : kFirstDroppable;
      std::size_t victim = count_;
      for (std::size_t c = static_cast<std::size_t>(PacketClass::kCount); c-- > lowest;) {
        for (std::size_t i = 0; i < count_ && victim == count_; ++i) {
          victim = static_cast<std::size_t>(slots_[order_[i]].cls) == c ? i : count_;
        }
        if (victim != count_) {
          break;
        }
      }
      if (victim == count_) {
        refused = true;
        // An event waits in the log and is retried next tick (its loss, if the log overwrites it,
        // is counted there): only other packets count as refused, and raise the event.
        if (cls != PacketClass::kEvent) {
          ++stats_.refused;
        }
        refusals = stats_.refused;
      } else {
        ++stats_.dropped[static_cast<std::size_t>(slots_[order_[victim]].cls)];
        remove_at(victim);
      }
    }
    if (!refused) {
      // The free slot is the one no order_ entry names.
      std::size_t free_slot = 0;
      for (; free_slot < config::kTelemetryQueueSlots; ++free_slot) {
        bool used = false;
        for (std::size_t i = 0; i < count_; ++i) {
          used = used || order_[i] == free_slot;
        }
        if (!used) {
          break;
        }
      }
      Slot& slot = slots_[free_slot];
      std::uint16_t& sequence = next_sequence_[apid - config::kMinTelemetryApid];
      ccsds::PacketSpec spec;
      spec.type = ccsds::PacketType::kTelemetry;
      spec.apid = apid;
      spec.sequence_count = sequence;
      spec.time = time;
      std::size_t written = 0;
      if (ccsds::build_packet(spec, user, size, slot.bytes, sizeof slot.bytes, written) !=
          ccsds::Status::kOk) {
        return false;  // an oversized layout: a programming error the packet tests catch
      }
      sequence = ccsds::next_sequence_count(sequence);
      slot.size = static_cast<std::uint16_t>(written);
      slot.cls = cls;
      order_[count_++] = free_slot;
      ++stats_.queued;
    }
  }
  if (refused && cls != PacketClass::kEvent) {
    events::raise(kEventTelemetryRefused, platform::Severity::kWarning,
                  static_cast<std::int32_t>(cls), static_cast<std::int32_t>(refusals));
  }
  return !refused;
}

std::size_t TelemetryQueue::pop(std::uint8_t* out) {
  const platform::CriticalSection lock;
  if (count_ == 0U) {
    return 0;
  }
  const Slot& slot = slots_[order_[0]];
  const std::size_t size = slot.size;
  std::memcpy(out, slot.bytes, size);
  remove_at(0);
  ++stats_.sent;
  return size;
}

void TelemetryQueue::clear() {
  const platform::CriticalSection lock;
  count_ = 0;
  for (std::uint16_t& s : next_sequence_) {
    s = 0;
  }
  stats_ = QueueStats{};
}

std::size_t TelemetryQueue::free_slots() const {
  const platform::CriticalSection lock;
  return config::kTelemetryQueueSlots - count_;
}

QueueStats TelemetryQueue::stats() const {
  const platform::CriticalSection lock;
  return stats_;
}

void TelemetryQueue::remove_at(std::size_t position) {
  for (std::size_t i = position; i + 1U < count_; ++i) {
    order_[i] = order_[i + 1U];
  }
  --count_;
}

bool Downlink::connect(hal::SerialLink* link, TelemetryQueue* queue) {
  const bool ok = link != nullptr && queue != nullptr;
  link_ = ok ? link : nullptr;
  queue_ = ok ? queue : nullptr;
  frame_bytes_ = 0;
  frame_sent_ = 0;
  events_lost_ = 0;
  next_event_ = events::log().raised();
  return ok;
}

void Downlink::packetise_events() {
  const events::SystemEventLog& log = events::log();
  const std::uint32_t raised = log.raised();
  const auto held = static_cast<std::uint32_t>(log.size());
  const std::uint32_t oldest = raised - held;
  if (next_event_ < oldest || next_event_ > raised) {  // overwritten, or the log was cleared
    events_lost_ += (next_event_ < oldest) ? oldest - next_event_ : 0U;
    next_event_ = oldest;
  }
  for (std::size_t n = 0; n < config::kEventPacketsPerTick && next_event_ < raised; ++n) {
    const platform::Event e = log.at(next_event_ - oldest);
    EventPacket p{e.sequence, e.time_ns, e.id, static_cast<std::uint8_t>(e.severity),
                  e.arg0,     e.arg1};
    if (!queue_->send(PacketClass::kEvent, config::kApidEvent, p)) {
      return;  // the queue is full of acks and events: this one waits for the next tick
    }
    ++next_event_;
  }
}

void Downlink::run(std::uint32_t /*tick*/) {
  if (link_ == nullptr) {
    return;
  }
  packetise_events();
  // Frames go out whole and in order, as many as the link takes this tick.
  for (;;) {
    if (frame_sent_ == frame_bytes_) {
      const std::size_t size = queue_->pop(packet_);
      if (size == 0U) {
        return;
      }
      std::size_t written = 0;
      if (ccsds::cobs_encode(packet_, size, frame_, sizeof frame_, written) != ccsds::Status::kOk) {
        frame_bytes_ = 0;
        frame_sent_ = 0;
        continue;
      }
      frame_bytes_ = written;
      frame_sent_ = 0;
    }
    const std::size_t sent = link_->write(frame_ + frame_sent_, frame_bytes_ - frame_sent_);
    frame_sent_ += sent;
    if (frame_sent_ < frame_bytes_) {
      return;  // the link is full; the rest of this frame goes next tick
    }
  }
}

}  // namespace rovernav::telemetry
