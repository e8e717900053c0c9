// The telemetry queue's drop policy against a model of its rule (a full queue drops the oldest
// packet of the least important class present, never of a class above the new packet's, never
// an acknowledgement or an event; otherwise the new packet is refused and counted), per-APID
// sequence counts that wrap 16383 -> 0, and the packets it builds.
// The project headers come first: CppUTest's leak-detector macros must not see the standard ones.
#include "fsw/ccsds/packet.hpp"
#include "fsw/ccsds/space_packet.hpp"
#include "fsw/config/link_config.hpp"
#include "fsw/events/events.hpp"
#include "fsw/telemetry/downlink.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

#include <CppUTest/TestHarness.h>

using namespace rovernav;
using telemetry::PacketClass;

namespace {

constexpr std::size_t kSlots = config::kTelemetryQueueSlots;

std::uint16_t apid_of(PacketClass cls) {
  switch (cls) {
    case PacketClass::kAck:
      return config::kApidAck;
    case PacketClass::kEvent:
      return config::kApidEvent;
    case PacketClass::kNavigation:
      return config::kApidNavigation;
    case PacketClass::kObstacle:
      return config::kApidObstacle;
    case PacketClass::kRangeMap:
      return config::kApidRangeMap;
    case PacketClass::kHousekeeping:
    case PacketClass::kCount:
      break;
  }
  return config::kApidHousekeeping;
}

//! Importance from packets.hpp's rule: acks and events are kept; then navigation records,
//! obstacles, range-map chunks, and housekeeping, the first to go.
int droppable_rank(PacketClass cls) {
  switch (cls) {
    case PacketClass::kHousekeeping:
      return 4;
    case PacketClass::kRangeMap:
      return 3;
    case PacketClass::kObstacle:
      return 2;
    case PacketClass::kNavigation:
      return 1;
    default:
      return 0;  // never dropped
  }
}

struct Item {
  PacketClass cls;
  std::uint8_t tag;
};

//! The documented policy, written independently of the queue.
struct Model {
  std::vector<Item> items;
  std::uint32_t dropped[static_cast<std::size_t>(PacketClass::kCount)] = {};
  std::uint32_t refused = 0;
  bool push(Item item) {
    if (items.size() == kSlots) {
      const int floor = droppable_rank(item.cls) > 0 ? droppable_rank(item.cls) : 1;
      int best_rank = 0;
      std::size_t best = items.size();
      for (std::size_t i = 0; i < items.size(); ++i) {
        const int rank = droppable_rank(items[i].cls);
        // the least important (highest rank) class, its oldest packet (first found)
        if (rank >= floor && rank > best_rank) {
          best_rank = rank;
          best = i;
        }
      }
      if (best == items.size()) {
        // an event waits in the system log for the next tick: not a refusal
        refused += item.cls == PacketClass::kEvent ? 0U : 1U;
        return false;
      }
      ++dropped[static_cast<std::size_t>(items[best].cls)];
      items.erase(items.begin() + static_cast<std::ptrdiff_t>(best));
    }
    items.push_back(item);
    return true;
  }
};

telemetry::TelemetryQueue g_queue;

bool push(PacketClass cls, std::uint8_t tag) {
  return g_queue.push(cls, apid_of(cls), &tag, 1);
}

struct Popped {
  std::uint16_t apid;
  std::uint16_t sequence;
  std::uint8_t tag;
};

//! Pops everything; each is a valid telemetry packet of one user-data byte.
std::vector<Popped> pop_all() {
  std::vector<Popped> out;
  std::uint8_t packet[config::kMaxPacketBytes];
  for (std::size_t size = g_queue.pop(packet); size > 0U; size = g_queue.pop(packet)) {
    ccsds::ParsedPacket p;
    CHECK(ccsds::parse_packet(packet, size, p) == ccsds::Status::kOk);
    CHECK(p.header.type == ccsds::PacketType::kTelemetry);
    LONGS_EQUAL(1, p.user_data_bytes);
    out.push_back({p.header.apid, p.header.sequence_count, p.user_data[0]});
  }
  return out;
}

void check_same(const Model& model, const std::vector<Popped>& got) {
  LONGS_EQUAL(model.items.size(), got.size());
  for (std::size_t i = 0; i < got.size() && i < model.items.size(); ++i) {
    LONGS_EQUAL(model.items[i].tag, got[i].tag);
    LONGS_EQUAL(apid_of(model.items[i].cls), got[i].apid);
  }
  const telemetry::QueueStats stats = g_queue.stats();
  for (std::size_t c = 0; c < static_cast<std::size_t>(PacketClass::kCount); ++c) {
    LONGS_EQUAL(model.dropped[c], stats.dropped[c]);
  }
  LONGS_EQUAL(model.refused, stats.refused);
}

//! 12 packets: housekeeping, range map, obstacle, navigation, three times over; tags 1..12.
void fill_mixed(Model& model) {
  const PacketClass order[4] = {PacketClass::kHousekeeping, PacketClass::kRangeMap,
                                PacketClass::kObstacle, PacketClass::kNavigation};
  for (std::uint8_t tag = 1; tag <= kSlots; ++tag) {
    const PacketClass cls = order[(tag - 1U) % 4U];
    CHECK(push(cls, tag));
    CHECK(model.push({cls, tag}));
  }
}

}  // namespace

TEST_GROUP(TelemetryQueue){void setup() override{g_queue.clear();
events::log().clear();
}
}
;

TEST(TelemetryQueue, AFullQueueDropsHousekeepingThenRangeMapObstacleAndNavigation) {
  static_assert(kSlots == 12, "the fill below is three rounds of four classes");
  for (std::size_t acks = 1; acks <= kSlots; ++acks) {
    // GIVEN a full queue of mixed packets
    g_queue.clear();
    Model model;
    fill_mixed(model);
    // WHEN `acks` acknowledgements are pushed
    for (std::size_t k = 0; k < acks; ++k) {
      const auto tag = static_cast<std::uint8_t>(100U + k);
      CHECK(push(PacketClass::kAck, tag));
      CHECK(model.push({PacketClass::kAck, tag}));
    }
    // THEN the queue dropped what the rule drops, in order, and counted it by class
    check_same(model, pop_all());
  }
  // The twelfth drop was the last navigation record: all three housekeeping went first.
  LONGS_EQUAL(3, g_queue.stats().dropped[static_cast<std::size_t>(PacketClass::kHousekeeping)]);
  LONGS_EQUAL(3, g_queue.stats().dropped[static_cast<std::size_t>(PacketClass::kNavigation)]);
}

TEST(TelemetryQueue, AQueueFullOfAcksAndEventsRefusesTheNewPacketAndCountsIt) {
  // GIVEN a queue of acknowledgements and events only
  for (std::uint8_t tag = 0; tag < kSlots; ++tag) {
    CHECK(push(tag % 2U == 0U ? PacketClass::kAck : PacketClass::kEvent, tag));
  }
  // WHEN one more of each class but events arrives THEN each is refused, counted, and raised
  const PacketClass classes[] = {PacketClass::kAck, PacketClass::kNavigation,
                                 PacketClass::kObstacle, PacketClass::kRangeMap,
                                 PacketClass::kHousekeeping};
  std::uint32_t refused = 0;
  for (PacketClass cls : classes) {
    CHECK_FALSE(push(cls, 0xEE));
    LONGS_EQUAL(++refused, g_queue.stats().refused);
    const platform::Event e = events::log().at(events::log().size() - 1U);
    LONGS_EQUAL(telemetry::kEventTelemetryRefused, e.id);
    LONGS_EQUAL(static_cast<int>(cls), e.arg0);
    LONGS_EQUAL(refused, e.arg1);
  }
  // AND an event packet is turned away without a refusal or an event of its own (it waits in
  // the log, which counts its loss if it is overwritten)
  const std::size_t events_before = events::log().size();
  CHECK_FALSE(push(PacketClass::kEvent, 0xEE));
  LONGS_EQUAL(refused, g_queue.stats().refused);
  LONGS_EQUAL(events_before, events::log().size());
  // AND nothing was dropped: the acks and events are all there, in order
  const std::vector<Popped> got = pop_all();
  LONGS_EQUAL(kSlots, got.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    LONGS_EQUAL(i, got[i].tag);
  }
  for (std::uint32_t d : g_queue.stats().dropped) {
    LONGS_EQUAL(0, d);
  }
}

TEST(TelemetryQueue, ANewPacketNeverDropsAMoreImportantOne) {
  // GIVEN a queue full of navigation records
  Model model;
  for (std::uint8_t tag = 1; tag <= kSlots; ++tag) {
    CHECK(push(PacketClass::kNavigation, tag));
    CHECK(model.push({PacketClass::kNavigation, tag}));
  }
  // WHEN housekeeping, a range-map chunk or an obstacle arrives THEN it is refused
  for (PacketClass cls :
       {PacketClass::kHousekeeping, PacketClass::kRangeMap, PacketClass::kObstacle}) {
    CHECK_FALSE(push(cls, 50));
    CHECK_FALSE(model.push({cls, 50}));
  }
  // WHEN another navigation record or an event arrives THEN the oldest record makes room
  CHECK(push(PacketClass::kNavigation, 60));
  CHECK(model.push({PacketClass::kNavigation, 60}));
  CHECK(push(PacketClass::kEvent, 61));
  CHECK(model.push({PacketClass::kEvent, 61}));
  check_same(model, pop_all());
}

TEST(TelemetryQueue, RandomTrafficFollowsTheRule) {
  // A seeded mix of pushes of every class and pops, compared with the model after each step.
  Model model;
  std::uint32_t state = 12345;
  const auto next = [&state]() {
    state = state * 1664525U + 1013904223U;  // Numerical Recipes' LCG
    return state >> 16U;
  };
  std::uint8_t tag = 0;
  std::uint8_t packet[config::kMaxPacketBytes];
  for (int step = 0; step < 4000; ++step) {
    const std::uint32_t r = next();
    if (r % 5U == 0U) {
      const std::size_t size = g_queue.pop(packet);
      CHECK_EQUAL(!model.items.empty(), size > 0U);
      if (size > 0U) {
        LONGS_EQUAL(model.items.front().tag, packet[size - 3U]);  // user data before the CRC
        model.items.erase(model.items.begin());
      }
      continue;
    }
    const auto cls = static_cast<PacketClass>((r >> 3U) % 6U);
    ++tag;
    CHECK_EQUAL(model.push({cls, tag}), push(cls, tag));
    LONGS_EQUAL(kSlots - model.items.size(), g_queue.free_slots());
  }
  check_same(model, pop_all());
}

TEST(TelemetryQueue, SequenceCountsArePerApidAndWrap) {
  // GIVEN packets on two APIDs, interleaved
  for (std::uint8_t tag = 0; tag < 4; ++tag) {
    CHECK(push(PacketClass::kAck, tag));
    CHECK(push(PacketClass::kHousekeeping, tag));
  }
  // THEN each APID counts its own packets from 0
  const std::vector<Popped> got = pop_all();
  LONGS_EQUAL(8, got.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    LONGS_EQUAL(i / 2U, got[i].sequence);
  }
  // AND a count goes 16382, 16383, 0, 1 (14 bits)
  std::uint8_t packet[config::kMaxPacketBytes];
  for (std::uint32_t n = 4; n < ccsds::kMaxSequenceCount - 1U; ++n) {
    CHECK(push(PacketClass::kAck, 0));
    CHECK(g_queue.pop(packet) > 0U);
  }
  for (std::uint8_t tag = 0; tag < 4; ++tag) {
    CHECK(push(PacketClass::kAck, tag));
  }
  const std::vector<Popped> wrapped = pop_all();
  LONGS_EQUAL(4, wrapped.size());
  LONGS_EQUAL(16382, wrapped[0].sequence);
  LONGS_EQUAL(16383, wrapped[1].sequence);
  LONGS_EQUAL(0, wrapped[2].sequence);
  LONGS_EQUAL(1, wrapped[3].sequence);
  // AND the other APID was not advanced by them
  CHECK(push(PacketClass::kHousekeeping, 9));
  LONGS_EQUAL(4, pop_all()[0].sequence);
}

TEST(TelemetryQueue, ClearRestartsTheCountsAndCounters) {
  CHECK(push(PacketClass::kAck, 1));
  CHECK(push(PacketClass::kAck, 2));
  g_queue.clear();
  LONGS_EQUAL(kSlots, g_queue.free_slots());
  LONGS_EQUAL(0, g_queue.stats().queued);
  CHECK(push(PacketClass::kAck, 3));
  const std::vector<Popped> got = pop_all();
  LONGS_EQUAL(1, got.size());
  LONGS_EQUAL(0, got[0].sequence);
  LONGS_EQUAL(3, got[0].tag);
  LONGS_EQUAL(1, g_queue.stats().queued);
  LONGS_EQUAL(1, g_queue.stats().sent);
}

TEST(TelemetryQueue, RefusesAnApidThatIsNotTelemetry) {
  const std::uint8_t tag = 1;
  CHECK_FALSE(g_queue.push(PacketClass::kAck, config::kApidCommand, &tag, 1));
  CHECK_FALSE(g_queue.push(PacketClass::kAck, config::kMaxTelemetryApid + 1U, &tag, 1));
  CHECK_FALSE(g_queue.push(PacketClass::kAck, 0x7FF, &tag, 1));
  LONGS_EQUAL(kSlots, g_queue.free_slots());
}

TEST(TelemetryQueue, SendEncodesTheLayoutIntoAWholePacket) {
  const telemetry::Ack ack{0x0102, 0x0304, 0x05060708U, 9, 10, 11, 12};
  CHECK(g_queue.send(PacketClass::kAck, config::kApidAck, ack));
  std::uint8_t packet[config::kMaxPacketBytes];
  const std::size_t size = g_queue.pop(packet);
  LONGS_EQUAL(ccsds::packet_bytes(12), size);
  ccsds::ParsedPacket p;
  CHECK(ccsds::parse_packet(packet, size, p) == ccsds::Status::kOk);
  CHECK(p.header.has_secondary_header);
  LONGS_EQUAL(config::kApidAck, p.header.apid);
  const std::uint8_t expected[12] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  MEMCMP_EQUAL(expected, p.user_data, 12);
  LONGS_EQUAL(0, g_queue.pop(packet));
}
