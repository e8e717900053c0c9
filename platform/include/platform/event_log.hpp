#pragma once
// The event log: a fixed ring of timestamped events with severity and id. When full, the oldest
// event is overwritten and counted as lost.
#include <array>
#include <cstddef>
#include <cstdint>

#include "platform/critical_section.hpp"
#include "platform/time.hpp"

namespace rovernav::platform {

//! How bad an event is.
enum class Severity : std::uint8_t { kDebug = 0, kInfo = 1, kWarning = 2, kError = 3, kFatal = 4 };

//! Short upper-case name of a severity ("INFO").
const char* severity_name(Severity severity);

//! One logged event.
struct Event {
  std::uint64_t time_ns;   //!< monotonic time when raised
  std::uint32_t sequence;  //!< raise count since boot, starting at 0
  std::uint16_t id;        //!< component base id + event number (see fsw/events)
  Severity severity;
  std::int32_t arg0;
  std::int32_t arg1;
};

//! Ring buffer of events; safe to raise from tick context and read from background.
template <std::size_t Capacity>
class EventLog {
  static_assert(Capacity > 0, "event log needs room for one event");

 public:
  //! Appends an event stamped with monotonic time, overwriting the oldest when full.
  void raise(std::uint16_t id, Severity severity, std::int32_t arg0 = 0, std::int32_t arg1 = 0) {
    const std::uint64_t now_ns = monotonic_ns();
    CriticalSection lock;
    Event& slot = ring_[head_];
    slot = Event{now_ns, raised_, id, severity, arg0, arg1};
    head_ = (head_ + 1U) % Capacity;
    ++raised_;
    if (count_ < Capacity) {
      ++count_;
    } else {
      ++lost_;
    }
  }

  //! Number of events held (at most Capacity).
  std::size_t size() const { return count_; }
  //! Events overwritten before they were read.
  std::uint32_t lost() const { return lost_; }
  //! Events raised since boot or clear().
  std::uint32_t raised() const { return raised_; }
  static constexpr std::size_t capacity() { return Capacity; }

  //! The i-th held event, oldest first; i < size().
  Event at(std::size_t i) const {
    CriticalSection lock;
    const std::size_t oldest = (head_ + Capacity - count_) % Capacity;
    return ring_[(oldest + i) % Capacity];
  }

  //! Number of held events with this id.
  std::size_t count_of(std::uint16_t id) const {
    std::size_t n = 0;
    for (std::size_t i = 0; i < size(); ++i) {
      n += (at(i).id == id) ? 1U : 0U;
    }
    return n;
  }

  //! Forgets every event and the counters.
  void clear() {
    CriticalSection lock;
    head_ = 0;
    count_ = 0;
    lost_ = 0;
    raised_ = 0;
  }

 private:
  std::array<Event, Capacity> ring_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::uint32_t lost_ = 0;
  std::uint32_t raised_ = 0;
};

}  // namespace rovernav::platform
