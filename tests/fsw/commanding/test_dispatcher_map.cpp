// The dispatcher's range-map downlink on the host-sim topology with a simulated world attached
// (the bench's pit, rendered) and a slow ground link: a requested map comes down in chunk packets
// that hold, in order, every point of the map the next record was made from, and the rover
// stands until they are out.
// The project headers come first: CppUTest's leak-detector macros must not see the standard ones.
#include "command_test_support.hpp"
#include "fsw/ccsds/cobs.hpp"
#include "fsw/ccsds/packet.hpp"
#include "fsw/ccsds/wire.hpp"
#include "fsw/commanding/command.hpp"
#include "fsw/navigation/mission.hpp"
#include "fsw/telemetry/packets.hpp"
#include "host_sim/sim/simulator.hpp"
#include "host_sim/sim/stereo_rig.hpp"
#include "topology.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::commanding;
using namespace rovernav::commanding::test;

namespace {

// Built before the tests run (the leak detector would count it otherwise).
const std::shared_ptr<const sim::StereoRig> kRig =
    std::make_shared<const sim::StereoRig>(sim::StereoRigConfig::nominal());

std::uint64_t g_now_ns = 0;
std::uint64_t sim_clock() {
  return g_now_ns;
}

struct Chunk {
  std::size_t arrival;  //!< the packet's place in the downlink
  telemetry::RangeMapChunkHeader header;
  std::vector<telemetry::RangeMapPoint> points;
};

struct Record {
  std::size_t arrival;
  telemetry::NavigationRecord record;
};

std::vector<Chunk> g_chunks;
std::vector<Record> g_records;
std::size_t g_arrivals = 0;
ccsds::CobsDecoder g_decoder;

void take(const ccsds::ParsedPacket& p) {
  ++g_arrivals;
  if (p.header.apid == config::kApidNavigation) {
    Record r{g_arrivals, {}};
    CHECK(telemetry::decode_exact(p.user_data, p.user_data_bytes, r.record));
    g_records.push_back(r);
  } else if (p.header.apid == config::kApidRangeMap) {
    Chunk c{g_arrivals, {}, {}};
    ccsds::WireReader in(p.user_data, p.user_data_bytes);
    CHECK(telemetry::decode(in, c.header));
    CHECK(c.header.count <= config::kRangeMapPointsPerChunk);
    LONGS_EQUAL(c.header.count * telemetry::wire_bytes<telemetry::RangeMapPoint>(), in.remaining());
    for (std::size_t i = 0; i < c.header.count; ++i) {
      telemetry::RangeMapPoint point{};
      CHECK(telemetry::decode(in, point));
      c.points.push_back(point);
    }
    g_chunks.push_back(c);
  }
}

//! Reads at most `budget` bytes of the ground's end of the link (a slow ground link, so that the
//! map takes longer to come down than a motion step takes); returns how many.
std::size_t receive(std::size_t budget = 256) {
  std::uint8_t bytes[256];
  const std::size_t n =
      topology::link.ground_read(bytes, budget < sizeof bytes ? budget : sizeof bytes);
  for (std::size_t i = 0; i < n; ++i) {
    const ccsds::CobsDecoder::Feed feed = g_decoder.feed(bytes[i]);
    CHECK(feed != ccsds::CobsDecoder::Feed::kBadFrame);
    if (feed == ccsds::CobsDecoder::Feed::kFrame) {
      ccsds::ParsedPacket p;
      CHECK(ccsds::parse_packet(g_decoder.frame(), g_decoder.frame_bytes(), p) ==
            ccsds::Status::kOk);
      take(p);
    }
  }
  return n;
}

std::uint32_t g_auth = 1;

void send(Command c) {
  c.key_id = kKeyId;
  c.auth_sequence = g_auth;
  const Frame f = frame_of(encode(c, static_cast<std::uint16_t>(g_auth)));
  ++g_auth;
  CHECK(topology::link.ground_write(f.bytes, f.size) == f.size);
}

//! True when the chunks hold exactly the points of `map`, in order.
bool chunks_hold(const rangemap::RangeMap& map) {
  std::size_t i = 0;
  for (const Chunk& c : g_chunks) {
    for (const telemetry::RangeMapPoint& p : c.points) {
      if (i >= map.size()) {
        return false;
      }
      const rangemap::RangePoint& q = map.at(i++);
      if (q.x.raw() != p.x_q12 || q.y.raw() != p.y_q12 || q.z.raw() != p.z_q12 ||
          static_cast<std::uint16_t>(q.xr.raw()) != p.xr_q6 ||
          static_cast<std::uint16_t>(q.yr.raw()) != p.yr_q6 || q.score_q15 != p.score_q15 ||
          q.xl_px != p.xl_px || q.yl_px != p.yl_px || q.level_px != p.level_px) {
        return false;
      }
    }
  }
  return i == map.size();
}

}  // namespace

TEST_GROUP(CommandDispatcherMap) {
  std::unique_ptr<sim::Simulator> world;
  void setup() override {
    sim::SimConfig c;
    c.rover.start = geometry::Pose2{2.0, 2.25, 0.0};
    c.world.keep_clear.push_back(sim::KeepClear{2.0, 2.25, 0.8});
    world = std::make_unique<sim::Simulator>(c, kRig);
    g_now_ns = 0;
    g_auth = 1;
    g_arrivals = 0;
    g_decoder.reset();
    events::log().clear();
    CHECK(topology::configure(world.get(), sim_clock));
    topology::command_keys.clear();
    CHECK(topology::command_keys.load(kKeyId, good_key()));
    CHECK(topology::sequencer.configure(navigation::default_mission_config(
        kRig->left_model(), kRig->right_model(), navigation::Mode::kIdle, c.rover.start)));
  }
  void teardown() override {
    topology::detach();
    world.reset();
    g_chunks = std::vector<Chunk>{};
    g_records = std::vector<Record>{};
  }
};

TEST(CommandDispatcherMap, ARequestedMapComesDownInChunksOfTheNextRecordsMap) {
  // GIVEN the finest range maps (the most points: many chunks), a map requested, and then a
  // reactive mission of two iterations
  Command level = make_command(Function::kSetRangeMap);
  level.level_px = 1;
  level.values[0] = 2.5;
  send(level);
  send(make_command(Function::kRequestRangeMap));
  Command go = make_command(Function::kSetMode);
  go.mode = static_cast<std::uint8_t>(guidance::Mode::kReactive);
  go.count = 2;
  send(go);
  // WHEN the board runs until the mission has ended and the link has gone quiet
  int quiet_ticks = 0;
  for (int tick = 0; tick < 20000 && quiet_ticks < 50; ++tick) {
    topology::scheduler.on_tick();
    for (int s = 0; s < 64 && topology::scheduler.run_background(); ++s) {
    }
    const bool quiet = receive() == 0U;
    quiet_ticks = (quiet && topology::sequencer.finished()) ? quiet_ticks + 1 : 0;
    world->advance(static_cast<double>(config::kTickPeriodNs) * 1e-9);
    g_now_ns += config::kTickPeriodNs;
  }
  CHECK(topology::sequencer.finished());
  // THEN both records came down, and the first one's map in chunks
  LONGS_EQUAL(2, g_records.size());
  const telemetry::NavigationRecord& first = g_records.at(0).record;
  CHECK(first.range_points > 0U);
  CHECK(!g_chunks.empty());
  // AND the chunks hold every point of that map once, in order, in full chunks but the last
  std::size_t next = 0;
  for (const Chunk& c : g_chunks) {
    LONGS_EQUAL(first.iteration, c.header.iteration);
    LONGS_EQUAL(first.range_points, c.header.total_points);
    LONGS_EQUAL(next, c.header.first_point);
    LONGS_EQUAL(c.header.count, c.points.size());
    const bool last = &c == &g_chunks.back();
    CHECK(last || c.header.count == config::kRangeMapPointsPerChunk);
    CHECK(c.header.count > 0U);
    next += c.header.count;
  }
  LONGS_EQUAL(first.range_points, next);
  // AND they are the stored points of that map (it stays in its buffer as the reference while
  // the second iteration maps into the other)
  bool found = false;
  for (const rangemap::RangeMap& map : topology::range_maps) {
    found = found || chunks_hold(map);
  }
  CHECK(found);
  // AND the rover stood until the map was out: the second record came after the last chunk
  CHECK(g_chunks.back().arrival < g_records.at(1).arrival);
  CHECK(g_records.at(0).arrival < g_chunks.front().arrival);
}
