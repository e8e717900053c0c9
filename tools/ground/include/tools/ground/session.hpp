#pragma once
// A ground session on the software-in-the-loop board: the host-sim flight software on a
// simulated rover in a simulated pit (one of the bench's worlds), driven only through commands
// from a script, watched only through telemetry, for a given span of simulated time.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tools/bench/trials.hpp"
#include "tools/ground/ground_station.hpp"
#include "tools/ground/script.hpp"

namespace rovernav::ground {

struct SessionOptions {
  bench::Scenario world = bench::Scenario::kObstructed;  //!< the pit, rocks and start pose
  std::uint64_t seed = 1;
  double duration_s = 60.0;  //!< simulated seconds
  std::string key_path;      //!< empty: the build's test key
};

//! An acknowledgement as the ground saw it.
struct AckSeen {
  double ground_time_s;
  telemetry::Ack ack;
};

//! Everything that came down, in arrival order, with the simulator's truth where it helps.
struct SessionLog {
  std::vector<AckSeen> acks;
  std::vector<std::pair<double, telemetry::Housekeeping>> housekeeping;  //!< ground time
  std::vector<geometry::Pose2> housekeeping_truth;  //!< the true pose at each housekeeping
  std::vector<telemetry::NavigationRecord> navigation;
  std::vector<geometry::Pose2> navigation_truth;
  std::vector<telemetry::EventPacket> events;
  std::vector<telemetry::ObstaclePacket> obstacles;
  std::vector<RangeMapChunk> range_map;
  struct Crossing {
    double board_time_s;
    Direction direction;
    std::uint16_t apid;
    std::uint16_t sequence_count;
    std::size_t bytes;
  };
  std::vector<Crossing> link;  //!< every packet either way
  struct Sent {
    double ground_time_s;
    int line;
    int packet_sequence;  //!< -1 for garbage
    std::string text;
  };
  std::vector<Sent> sent;
  std::vector<geometry::Pose2> truth;  //!< the true pose every tick
  std::vector<sim::Rock> rocks;        //!< the world's, for the plot
  GroundStats ground{};
};

//! Called for every packet as it arrives (the live line).
using SessionObserver = std::function<void(double ground_time_s, const Telemetry& t)>;

//! Runs `script` for options.duration_s; false with a message when the board or the key refused.
bool run_session(const SessionOptions& options, const std::vector<ScriptedCommand>& script,
                 const SessionObserver& observer, const WireTap& tap, SessionLog* log,
                 std::string* error);

//! Writes the log's CSVs into `dir` (acks, housekeeping, navigation, events, obstacles,
//! range_map, link, commands), each whole or not at all, and trajectory.png (truth, filter and
//! dead reckoning at each navigation record over the pit) when records came down; false with
//! "<file>: <problem>".
bool write_session_csvs(const SessionLog& log, const std::string& dir, std::string* error);

}  // namespace rovernav::ground
