// The downlink tick task on a fake byte link that takes a set number of bytes per tick: each
// packet framed with COBS, whole and in order, a part-written frame resumed on the next tick,
// and the event log's events turned into event packets (a few per tick, losses counted).
// The project headers come first: CppUTest's leak-detector macros must not see the standard ones.
#include "fsw/ccsds/cobs.hpp"
#include "fsw/ccsds/packet.hpp"
#include "fsw/config/config.hpp"
#include "fsw/config/link_config.hpp"
#include "fsw/events/events.hpp"
#include "fsw/telemetry/downlink.hpp"
#include "fsw/telemetry/packets.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

#include <CppUTest/TestHarness.h>

using namespace rovernav;
using telemetry::PacketClass;

namespace {

//! A link that takes at most `budget` bytes per tick (reset by the test) and keeps them.
class MeteredLink final : public hal::SerialLink {
 public:
  std::size_t write(const std::uint8_t* data, std::size_t length) override {
    std::size_t n = 0;
    for (; n < length && budget > 0U && size < sizeof bytes; ++n, --budget) {
      bytes[size++] = data[n];
    }
    return n;
  }
  std::size_t read(std::uint8_t* /*data*/, std::size_t /*capacity*/) override { return 0; }

  std::size_t budget = 0;
  std::uint8_t bytes[65536] = {};
  std::size_t size = 0;
};

struct Received {
  std::uint16_t apid;
  std::uint16_t sequence;
  std::vector<std::uint8_t> user;
  std::vector<std::uint8_t> packet;  //!< the whole packet the frame held
};

MeteredLink g_link;
telemetry::TelemetryQueue g_queue;
telemetry::Downlink g_downlink;

//! Decodes the link's bytes: every frame must be whole and a valid telemetry packet.
std::vector<Received> frames_on_link() {
  std::vector<Received> out;
  ccsds::CobsDecoder decoder;
  for (std::size_t i = 0; i < g_link.size; ++i) {
    const ccsds::CobsDecoder::Feed feed = decoder.feed(g_link.bytes[i]);
    CHECK(feed != ccsds::CobsDecoder::Feed::kBadFrame);
    if (feed == ccsds::CobsDecoder::Feed::kFrame) {
      ccsds::ParsedPacket p;
      CHECK(ccsds::parse_packet(decoder.frame(), decoder.frame_bytes(), p) == ccsds::Status::kOk);
      out.push_back(
          {p.header.apid, p.header.sequence_count,
           std::vector<std::uint8_t>(p.user_data, p.user_data + p.user_data_bytes),
           std::vector<std::uint8_t>(decoder.frame(), decoder.frame() + decoder.frame_bytes())});
    }
  }
  return out;
}

//! Queues an acknowledgement-class packet of `size` bytes, each byte `tag`.
void queue_packet(std::uint8_t tag, std::size_t size = 4) {
  std::uint8_t user[config::kMaxUserDataBytes];
  for (std::size_t i = 0; i < size; ++i) {
    user[i] = tag;
  }
  CHECK(g_queue.push(PacketClass::kAck, config::kApidAck, user, size));
}

void downlink_tick(std::size_t budget) {
  g_link.budget = budget;
  g_downlink.run(0);
}

std::vector<telemetry::EventPacket> event_packets(const std::vector<Received>& frames) {
  std::vector<telemetry::EventPacket> out;
  for (const Received& r : frames) {
    if (r.apid == config::kApidEvent) {
      telemetry::EventPacket e{};
      CHECK(telemetry::decode_exact(r.user.data(), r.user.size(), e));
      out.push_back(e);
    }
  }
  return out;
}

}  // namespace

TEST_GROUP(Downlink){void setup() override{g_link.size = 0;
g_link.budget = 0;
g_queue.clear();
events::log().clear();
CHECK(g_downlink.connect(&g_link, &g_queue));
}
}
;

TEST(Downlink, FramesEachPacketWithCobsInOrder) {
  // GIVEN three packets queued, one with zero bytes in it
  queue_packet(0x11);
  queue_packet(0x00, 300);  // more than a COBS block, all zeros
  queue_packet(0x33);
  // WHEN the downlink runs on a link that takes everything
  downlink_tick(100000);
  // THEN three whole frames went out, in order, and the queue is empty
  const std::vector<Received> frames = frames_on_link();
  LONGS_EQUAL(3, frames.size());
  LONGS_EQUAL(0x11, frames[0].user[0]);
  LONGS_EQUAL(300, frames[1].user.size());
  LONGS_EQUAL(0x33, frames[2].user[0]);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    LONGS_EQUAL(i, frames[i].sequence);
  }
  LONGS_EQUAL(config::kTelemetryQueueSlots, g_queue.free_slots());
  LONGS_EQUAL(3, g_queue.stats().sent);
  // AND the only zero bytes on the link are the three delimiters, each ending a frame
  std::size_t zeros = 0;
  for (std::size_t i = 0; i < g_link.size; ++i) {
    zeros += g_link.bytes[i] == 0U ? 1U : 0U;
  }
  LONGS_EQUAL(3, zeros);
  LONGS_EQUAL(0, g_link.bytes[g_link.size - 1U]);
}

TEST(Downlink, ResumesAPartlyWrittenFrameWhenTheLinkTakesAFewBytesPerTick) {
  // GIVEN three packets, the largest the link carries among them
  queue_packet(0x21);
  queue_packet(0x22, config::kMaxUserDataBytes);
  queue_packet(0x23);
  // WHEN the link takes 7 bytes a tick (none at all on every fifth)
  for (std::size_t tick = 0; tick < 400U; ++tick) {
    const std::size_t before = g_link.size;
    downlink_tick(tick % 5U == 4U ? 0U : 7U);
    // THEN no tick writes more than the link takes
    CHECK(g_link.size - before <= 7U);
    if (tick == 0U) {
      // AND while a frame is under way the next packets wait in the queue
      LONGS_EQUAL(7, g_link.size);
      LONGS_EQUAL(config::kTelemetryQueueSlots - 2U, g_queue.free_slots());
    }
  }
  // THEN the stream is the three frames, whole and in order
  LONGS_EQUAL(config::kTelemetryQueueSlots, g_queue.free_slots());
  const std::vector<Received> frames = frames_on_link();
  LONGS_EQUAL(3, frames.size());
  LONGS_EQUAL(0x21, frames[0].user[0]);
  LONGS_EQUAL(config::kMaxUserDataBytes, frames[1].user.size());
  LONGS_EQUAL(0x22, frames[1].user[config::kMaxUserDataBytes - 1U]);
  LONGS_EQUAL(0x23, frames[2].user[0]);
  // AND the bytes are exactly those frames' (nothing repeated, nothing lost)
  std::size_t expected = 0;
  for (const Received& r : frames) {
    std::uint8_t frame[config::kMaxFrameBytes];
    std::size_t framed = 0;
    CHECK(ccsds::cobs_encode(r.packet.data(), r.packet.size(), frame, sizeof frame, framed) ==
          ccsds::Status::kOk);
    expected += framed;
  }
  LONGS_EQUAL(expected, g_link.size);
}

TEST(Downlink, NothingIsLostWhileTheLinkTakesNothing) {
  queue_packet(0x41);
  for (int n = 0; n < 10; ++n) {
    downlink_tick(0);
  }
  LONGS_EQUAL(0, g_link.size);
  downlink_tick(100000);
  const std::vector<Received> frames = frames_on_link();
  LONGS_EQUAL(1, frames.size());
  LONGS_EQUAL(0x41, frames[0].user[0]);
}

TEST(Downlink, EventsBecomeEventPacketsAFewPerTick) {
  // GIVEN three events raised
  events::raise(0x0F02, platform::Severity::kWarning, -5, 7);
  events::raise(0x0F03, platform::Severity::kError, 2147483647, -2147483647 - 1);
  events::raise(0x0F04, platform::Severity::kInfo, 0, 0);
  // WHEN the downlink runs once THEN kEventPacketsPerTick of them went down, oldest first
  downlink_tick(100000);
  std::vector<telemetry::EventPacket> got = event_packets(frames_on_link());
  LONGS_EQUAL(config::kEventPacketsPerTick, got.size());
  // WHEN it runs again THEN the rest followed
  downlink_tick(100000);
  got = event_packets(frames_on_link());
  LONGS_EQUAL(3, got.size());
  const events::SystemEventLog& log = events::log();
  for (std::size_t i = 0; i < got.size(); ++i) {
    const platform::Event e = log.at(i);
    LONGS_EQUAL(e.sequence, got[i].event_sequence);
    LONGS_EQUAL(e.id, got[i].id);
    LONGS_EQUAL(static_cast<int>(e.severity), got[i].severity);
    LONGS_EQUAL(e.arg0, got[i].arg0);
    LONGS_EQUAL(e.arg1, got[i].arg1);
    CHECK(e.time_ns == got[i].time_ns);
  }
  LONGS_EQUAL(0x0F02, got[0].id);
  LONGS_EQUAL(-2147483647 - 1, got[1].arg1);
  LONGS_EQUAL(0, g_downlink.events_lost());
}

TEST(Downlink, EventsOverwrittenBeforeTheyWentDownAreCountedLost) {
  // GIVEN more events raised than the log holds before the downlink runs
  const std::size_t extra = 5;
  for (std::size_t i = 0; i < config::kEventLogCapacity + extra; ++i) {
    events::raise(0x0F10, platform::Severity::kInfo, static_cast<std::int32_t>(i));
  }
  // WHEN the downlink runs until they are all down
  for (std::size_t n = 0; n < config::kEventLogCapacity; ++n) {
    downlink_tick(100000);
  }
  // THEN the overwritten ones are counted lost, and the rest came down without a gap
  LONGS_EQUAL(extra, g_downlink.events_lost());
  const std::vector<telemetry::EventPacket> got = event_packets(frames_on_link());
  LONGS_EQUAL(config::kEventLogCapacity, got.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    LONGS_EQUAL(extra + i, got[i].event_sequence);
    LONGS_EQUAL(extra + i, got[i].arg0);
  }
}

TEST(Downlink, AnEventWaitsWhileTheQueueIsFullOfAcks) {
  // GIVEN a queue full of acknowledgements and a link that takes nothing
  for (std::uint8_t tag = 0; tag < config::kTelemetryQueueSlots; ++tag) {
    queue_packet(tag);
  }
  events::raise(0x0F20, platform::Severity::kWarning, 42);
  downlink_tick(0);
  downlink_tick(0);
  // WHEN the link opens
  for (int n = 0; n < 20; ++n) {
    downlink_tick(100000);
  }
  // THEN every acknowledgement and then the event came down, none lost
  const std::vector<Received> frames = frames_on_link();
  std::size_t acks = 0;
  for (const Received& r : frames) {
    acks += r.apid == config::kApidAck ? 1U : 0U;
  }
  LONGS_EQUAL(config::kTelemetryQueueSlots, acks);
  const std::vector<telemetry::EventPacket> got = event_packets(frames);
  CHECK(!got.empty());
  LONGS_EQUAL(0x0F20, got[0].id);
  LONGS_EQUAL(42, got[0].arg0);
  LONGS_EQUAL(0, g_downlink.events_lost());
}

TEST(Downlink, ConnectRefusesAMissingLinkOrQueue) {
  telemetry::Downlink other;
  CHECK_FALSE(other.connect(nullptr, &g_queue));
  CHECK_FALSE(other.connect(&g_link, nullptr));
  CHECK(other.connect(&g_link, &g_queue));
}
