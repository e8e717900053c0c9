#include "tools/ground/session.hpp"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "fsw/ccsds/crc16.hpp"
#include "fsw/config/config.hpp"
#include "fsw/navigation/mission.hpp"
#include "tools/bench/trial_output.hpp"
#include "tools/common/file_io.hpp"
#include "topology.hpp"

namespace rovernav::ground {
namespace {

constexpr double kTickS = static_cast<double>(config::kTickPeriodNs) * 1e-9;
std::uint64_t g_session_ns = 0;  // the board's scheduler clock: simulated time
std::uint64_t session_now_ns() {
  return g_session_ns;
}

//! The ground's end of the host-sim board's link.
class GroundEnd final : public hal::SerialLink {
 public:
  std::size_t write(const std::uint8_t* data, std::size_t length) override {
    return topology::link.ground_write(data, length);
  }
  std::size_t read(std::uint8_t* data, std::size_t capacity) override {
    return topology::link.ground_read(data, capacity);
  }
};

// Sends one scripted command, spoiled as the script says; the packet's sequence count, -1 for
// garbage, -2 when the link refused it. `last_good_auth` is the anti-replay number of the last
// command sent unspoiled (what a replay repeats).
int send_scripted(GroundStation& station, const ScriptedCommand& s, std::uint64_t now_ns,
                  std::uint32_t* last_good_auth) {
  constexpr std::size_t kFunctionAt = 6 + 6 + 6;  // primary + secondary + security header
  switch (s.fault) {
    case Fault::kNone: {
      const std::uint32_t auth = station.next_auth_sequence();
      const int sequence = station.send(s.command, now_ns);
      *last_good_auth = sequence >= 0 ? auth : *last_good_auth;
      return sequence < 0 ? -2 : sequence;
    }
    case Fault::kGarbage: {
      std::uint8_t bytes[41];
      std::uint32_t lcg = 0x2545F491U;
      for (std::size_t i = 0; i + 1U < sizeof bytes; ++i) {
        lcg = lcg * 1664525U + 1013904223U;
        bytes[i] = static_cast<std::uint8_t>((lcg >> 24U) | 1U);  // no 0x00: one long frame
      }
      bytes[sizeof bytes - 1U] = 0x00;
      return station.send_bytes(bytes, sizeof bytes) ? -1 : -2;
    }
    default:
      break;
  }
  std::vector<std::uint8_t> p = station.build(
      s.command, s.fault == Fault::kReplay ? *last_good_auth : station.next_auth_sequence());
  if (p.empty()) {
    return -2;
  }
  const auto sequence =
      static_cast<int>(((p[2] & 0x3FU) << 8U) | p[3]);  // the 14-bit count it went out with
  switch (s.fault) {
    case Fault::kBadCrc:
      p.back() ^= 0x01U;
      break;
    case Fault::kBadMac:
      p[p.size() - config::kPacketCrcBytes - 1U] ^= 0x01U;  // the MAC's last byte
      {
        const std::uint16_t crc = ccsds::crc16_ccitt(p.data(), p.size() - 2U);
        p[p.size() - 2] = static_cast<std::uint8_t>(crc >> 8U);
        p[p.size() - 1] = static_cast<std::uint8_t>(crc & 0xFFU);
      }
      break;
    case Fault::kUnknownFunction:
      p[kFunctionAt] = 0x7F;
      station.resign(&p);
      break;
    case Fault::kWrongApid:
      p[1] = static_cast<std::uint8_t>(p[1] ^ 0x01U);  // APID's low bit
      station.resign(&p);
      break;
    case Fault::kTruncated: {
      // The frame of the whole packet less its last 5 bytes: its CRC cannot match.
      p.resize(p.size() - 5U);
      break;
    }
    case Fault::kReplay:
    case Fault::kNone:
    case Fault::kGarbage:
      break;
  }
  if (!station.send_packet(p.data(), p.size(), now_ns)) {
    return -2;
  }
  if (s.fault != Fault::kReplay) {
    station.consume_auth_sequence();
  }
  return sequence;
}

template <class T>
struct CsvHeader {
  std::string& out;
  template <class F>
  void operator()(const char* name, F& /*field*/) {
    out += ',';
    out += name;
  }
};

struct CsvRow {
  std::string& out;
  void operator()(const char* /*name*/, double& v) {
    char text[40];
    std::snprintf(text, sizeof text, ",%.9g", v);
    out += text;
  }
  template <class F>
  void operator()(const char* /*name*/, F& v) {
    out += ',';
    out += std::to_string(static_cast<long long>(v));
  }
};

template <class T>
std::string header_of(const char* first) {
  std::string h = first;
  T t{};
  CsvHeader<T> visitor{h};
  telemetry::layout(visitor, t);
  return h + "\n";
}

template <class T>
std::string row_of(T t) {
  std::string r;
  CsvRow visitor{r};
  telemetry::layout(visitor, t);
  return r;
}

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

std::string pose_columns(const geometry::Pose2& p) {
  return number(p.x_m) + "," + number(p.y_m) + "," + number(p.theta_rad);
}

}  // namespace

bool run_session(const SessionOptions& options, const std::vector<ScriptedCommand>& script,
                 const SessionObserver& observer, const WireTap& tap, SessionLog* log,
                 std::string* error) {
  std::uint8_t key[config::kAuthKeyBytes];
  if (!read_key_file(options.key_path.empty() ? default_test_key_path() : options.key_path, key,
                     error)) {
    return false;
  }
  bench::TrialOptions trial_options;
  trial_options.seed = options.seed;
  const bench::TrialSetup setup = bench::make_trial(options.world, trial_options);
  sim::Simulator sim(setup.sim);
  struct Detach {
    ~Detach() { topology::detach(); }
  } const detach_at_exit;
  g_session_ns = 0;
  if (!topology::configure(&sim, session_now_ns) ||
      !topology::command_keys.load(bench::kKeyId, key)) {
    *error = "the host-sim topology refused its configuration";
    return false;
  }
  // The board boots idle at the pit's start pose with its calibration and flight defaults.
  const navigation::MissionConfig boot = navigation::default_mission_config(
      sim.rig().left_model(), sim.rig().right_model(), navigation::Mode::kIdle, setup.start);
  if (!topology::sequencer.configure(boot)) {
    *error = "the navigation sequencer refused its boot configuration";
    return false;
  }
  GroundEnd end;
  GroundStation station(&end, key, bench::kKeyId);
  station.set_tap(
      [&](Direction d, std::uint64_t now_ns, const std::uint8_t* packet, std::size_t size) {
        if (size >= config::kPrimaryHeaderBytes) {
          const auto apid = static_cast<std::uint16_t>(((packet[0] & 0x07U) << 8U) | packet[1]);
          const auto count = static_cast<std::uint16_t>(((packet[2] & 0x3FU) << 8U) | packet[3]);
          log->link.push_back({static_cast<double>(now_ns) * 1e-9, d, apid, count, size});
        }
        if (tap) {
          tap(d, now_ns, packet, size);
        }
      });
  std::size_t next = 0;
  std::uint32_t last_good_auth = 0;
  const auto ticks = static_cast<std::uint64_t>(std::ceil(options.duration_s / kTickS));
  for (std::uint64_t tick = 0; tick <= ticks; ++tick) {
    const double now_s = static_cast<double>(g_session_ns) * 1e-9;
    for (; next < script.size() && script[next].time_s <= now_s + 1e-12; ++next) {
      const int sequence = send_scripted(station, script[next], g_session_ns, &last_good_auth);
      if (sequence == -2) {
        *error = "the uplink could not take line " + std::to_string(script[next].line) + " (" +
                 script[next].text + ")";
        return false;
      }
      log->sent.push_back({now_s, script[next].line, sequence, script[next].text});
    }
    topology::scheduler.on_tick();
    for (int slice = 0; slice < 64; ++slice) {
      if (!topology::scheduler.run_background()) {
        break;
      }
    }
    const geometry::Pose2 truth = sim.rover().true_pose2();
    for (const Telemetry& t : station.poll(g_session_ns)) {
      switch (t.kind) {
        case Telemetry::Kind::kAck:
          log->acks.push_back({now_s, t.ack});
          break;
        case Telemetry::Kind::kHousekeeping:
          log->housekeeping.emplace_back(now_s, t.housekeeping);
          log->housekeeping_truth.push_back(truth);
          break;
        case Telemetry::Kind::kNavigation:
          log->navigation.push_back(t.navigation);
          log->navigation_truth.push_back(truth);
          break;
        case Telemetry::Kind::kEvent:
          log->events.push_back(t.event);
          break;
        case Telemetry::Kind::kObstacle:
          log->obstacles.push_back(t.obstacle);
          break;
        case Telemetry::Kind::kRangeMap:
          log->range_map.push_back(t.range_map);
          break;
      }
      if (observer) {
        observer(now_s, t);
      }
    }
    log->truth.push_back(truth);
    sim.advance(kTickS);
    g_session_ns += config::kTickPeriodNs;
  }
  log->ground = station.stats();
  log->rocks = sim.world().rocks();
  return true;
}

bool write_session_csvs(const SessionLog& log, const std::string& dir, std::string* error) {
  std::string acks = header_of<telemetry::Ack>("ground_time_s");
  acks.pop_back();  // the names follow the numbers
  acks += ",function,outcome_name,reason_name\n";
  for (const AckSeen& a : log.acks) {
    acks += number(a.ground_time_s) + row_of(a.ack) + "," +
            commanding::function_name(static_cast<commanding::Function>(a.ack.function_code)) +
            "," + telemetry::ack_outcome_name(static_cast<telemetry::AckOutcome>(a.ack.outcome)) +
            "," + commanding::reason_name(static_cast<commanding::Reason>(a.ack.reason)) + "\n";
  }
  std::string hk =
      "ground_time_s,true_x_m,true_y_m,true_theta_rad" + header_of<telemetry::Housekeeping>("");
  for (std::size_t i = 0; i < log.housekeeping.size(); ++i) {
    hk += number(log.housekeeping[i].first) + "," + pose_columns(log.housekeeping_truth[i]) +
          row_of(log.housekeeping[i].second) + "\n";
  }
  std::string nav = "true_x_m,true_y_m,true_theta_rad" + header_of<telemetry::NavigationRecord>("");
  for (std::size_t i = 0; i < log.navigation.size(); ++i) {
    nav += pose_columns(log.navigation_truth[i]) + row_of(log.navigation[i]) + "\n";
  }
  std::string events = header_of<telemetry::EventPacket>("").substr(1);
  for (const telemetry::EventPacket& e : log.events) {
    events += row_of(e).substr(1) + "\n";
  }
  std::string obstacles = header_of<telemetry::ObstaclePacket>("").substr(1);
  for (const telemetry::ObstaclePacket& o : log.obstacles) {
    obstacles += row_of(o).substr(1) + "\n";
  }
  std::string map = "iteration,x_m,y_m,z_m" + header_of<telemetry::RangeMapPoint>("");
  for (const RangeMapChunk& c : log.range_map) {
    for (const telemetry::RangeMapPoint& p : c.points) {
      map += std::to_string(c.header.iteration) + "," + number(p.x_q12 / 4096.0) + "," +
             number(p.y_q12 / 4096.0) + "," + number(p.z_q12 / 4096.0) + row_of(p) + "\n";
    }
  }
  std::string link = "board_time_s,direction,apid,sequence_count,packet_bytes\n";
  for (const SessionLog::Crossing& c : log.link) {
    char time_text[32];
    std::snprintf(time_text, sizeof time_text, "%.6f", c.board_time_s);
    link += std::string(time_text) + "," + (c.direction == Direction::kUplink ? "tc" : "tm") + "," +
            std::to_string(c.apid) + "," + std::to_string(c.sequence_count) + "," +
            std::to_string(c.bytes) + "\n";
  }
  std::string sent = "ground_time_s,script_line,packet_sequence,command\n";
  for (const SessionLog::Sent& s : log.sent) {
    std::string text = s.text;
    for (char& ch : text) {
      ch = ch == ',' ? ';' : ch;  // the command's own commas (set_filter triples)
    }
    sent += number(s.ground_time_s) + "," + std::to_string(s.line) + "," +
            std::to_string(s.packet_sequence) + "," + text + "\n";
  }
  const std::pair<const char*, const std::string*> files[] = {
      {"acks.csv", &acks},     {"housekeeping.csv", &hk},     {"navigation.csv", &nav},
      {"events.csv", &events}, {"obstacles.csv", &obstacles}, {"range_map.csv", &map},
      {"link.csv", &link},     {"commands.csv", &sent}};
  for (const auto& f : files) {
    if (!tools::write_file_atomically(dir + "/" + f.first, *f.second, error)) {
      return false;
    }
  }
  if (log.navigation.empty()) {
    return true;
  }
  std::vector<bench::TrialRecord> records;
  for (std::size_t i = 0; i < log.navigation.size(); ++i) {
    const telemetry::NavigationRecord& r = log.navigation[i];
    bench::TrialRecord rec;
    rec.iteration = static_cast<int>(r.iteration);
    rec.truth = log.navigation_truth[i];
    rec.filter = {r.filtered_x_m, r.filtered_y_m, r.filtered_theta_rad};
    rec.dead_reckoned = {r.dead_reckoned_x_m, r.dead_reckoned_y_m, r.dead_reckoned_theta_rad};
    records.push_back(rec);
  }
  bench::TrajectoryPlot plot;
  plot.title = "ground session";
  plot.rocks = log.rocks;
  return bench::plot_trajectories(dir + "/trajectory.png", records, plot, error);
}

}  // namespace rovernav::ground
