// A scripted ground session on the software-in-the-loop board: goal, obstacles, go, a stop in
// the middle of a step, and malformed commands, checked only through what came down the link
// (and the simulator's truth, which the ground sees beside it).
#include <cmath>
#include <string>
#include <vector>

#include "fsw/commanding/command.hpp"
#include "fsw/commanding/ingest.hpp"
#include "fsw/navigation/sequencer.hpp"
#include "tools/ground/session.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using commanding::Reason;
using telemetry::AckOutcome;

namespace {

// The goal trial's own setup, at the coarsest level so that the debug build runs it quickly.
const char* const kSetup =
    "0.0 set_range_map 16 2.5\n"
    "0.0 set_pose 1.0 2.0 0.0\n"
    "0.0 set_goal 8.0 2.3\n"
    "0.0 set_workspace 0.3 0.3 8.8 4.2\n"
    "0.0 add_obstacle ellipse 4.5 2.25 1.2 0.5 1.5707963\n"
    "0.1 set_mode go_to_goal 40\n";

constexpr double kDurationS = 30.0;
constexpr double kTickS = 0.01;

ground::SessionLog run_script(const std::string& script) {
  std::vector<ground::ScriptedCommand> commands;
  std::string error;
  CHECK_TEXT(ground::parse_script_text(script, "test", &commands, &error), error.c_str());
  ground::SessionOptions options;
  options.duration_s = kDurationS;
  ground::SessionLog log;
  CHECK_TEXT(ground::run_session(options, commands, nullptr, nullptr, &log, &error), error.c_str());
  return log;
}

//! The acknowledgements of one command packet, in order.
std::vector<telemetry::Ack> acks_of(const ground::SessionLog& log, int packet_sequence) {
  std::vector<telemetry::Ack> out;
  for (const ground::AckSeen& a : log.acks) {
    if (a.ack.command_sequence == packet_sequence) {
      out.push_back(a.ack);
    }
  }
  return out;
}

int sequence_of_line(const ground::SessionLog& log, int line) {
  for (const ground::SessionLog::Sent& s : log.sent) {
    if (s.line == line) {
      return s.packet_sequence;
    }
  }
  FAIL("no such script line was sent");
  return -1;
}

bool moved(const geometry::Pose2& a, const geometry::Pose2& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m) > 1e-6 ||
         std::fabs(a.theta_rad - b.theta_rad) > 1e-6;
}

}  // namespace

TEST_GROUP(GroundSession){};

TEST(GroundSession, SetupCommandsCompleteAndTheRoverDrivesToItsGoal) {
  const ground::SessionLog log = run_script(kSetup);
  for (int line = 1; line <= 6; ++line) {
    const std::vector<telemetry::Ack> acks = acks_of(log, sequence_of_line(log, line));
    LONGS_EQUAL_TEXT(2, acks.size(), "accepted, then completed");
    LONGS_EQUAL(static_cast<int>(AckOutcome::kAccepted), acks[0].outcome);
    LONGS_EQUAL(static_cast<int>(AckOutcome::kCompleted), acks[1].outcome);
  }
  CHECK(log.navigation.size() >= 5U);
  // Toward the goal at x = 8 m: the true rover made eastward progress.
  CHECK(log.truth.back().x_m > log.truth.front().x_m + 0.3);
  // Records come in order, one per iteration.
  for (std::size_t i = 0; i < log.navigation.size(); ++i) {
    LONGS_EQUAL(i, log.navigation[i].iteration);
  }
  LONGS_EQUAL(0, log.ground.packets_bad);
  LONGS_EQUAL(0, log.ground.sequence_gaps);
}

TEST(GroundSession, StopInTheMiddleOfAStepTurnsTheMotorsOffAndEndsTheMission) {
  // The world is deterministic: a first run finds a tick where the rover is moving.
  const ground::SessionLog free_run = run_script(kSetup);
  std::size_t moving_tick = 0;
  for (std::size_t t = 600; t + 1 < free_run.truth.size() && moving_tick == 0; ++t) {
    moving_tick = moved(free_run.truth[t], free_run.truth[t + 1]) ? t : 0;
  }
  CHECK_TEXT(moving_tick > 0, "the rover never moved after 6 s");
  const double stop_s = static_cast<double>(moving_tick) * kTickS;
  const ground::SessionLog log =
      run_script(std::string(kSetup) + std::to_string(stop_s) + " stop\n");
  const int stop_line = 7;
  const std::vector<telemetry::Ack> acks = acks_of(log, sequence_of_line(log, stop_line));
  LONGS_EQUAL(2, acks.size());
  LONGS_EQUAL(static_cast<int>(AckOutcome::kAccepted), acks[0].outcome);
  LONGS_EQUAL(static_cast<int>(AckOutcome::kCompleted), acks[1].outcome);
  // The rover was moving when the stop went up, and stands still a few ticks later (the
  // motors are off in the tick the stop arrives; the wheels settle).
  const std::size_t stop_tick = moving_tick;
  CHECK(moved(log.truth[stop_tick - 1], log.truth[stop_tick]));
  const std::size_t settled = stop_tick + 20;  // 0.2 s
  for (std::size_t t = settled; t + 1 < log.truth.size(); ++t) {
    CHECK_FALSE_TEXT(moved(log.truth[t], log.truth[t + 1]), "the rover moved after the stop");
  }
  // The mission ended: no record after the stop, the last housekeeping says idle, and the
  // aborted step's wheel rotation still moved the dead reckoning past the last record's.
  CHECK(log.navigation.size() < free_run.navigation.size());
  const telemetry::Housekeeping& last = log.housekeeping.back().second;
  LONGS_EQUAL(static_cast<int>(navigation::Phase::kIdle), last.phase);
  LONGS_EQUAL(static_cast<int>(guidance::Mode::kIdle), last.mode);
  const telemetry::NavigationRecord& r = log.navigation.back();
  CHECK(std::hypot(last.dead_reckoned_x_m - r.dead_reckoned_x_m,
                   last.dead_reckoned_y_m - r.dead_reckoned_y_m) +
            std::fabs(last.dead_reckoned_theta_rad - r.dead_reckoned_theta_rad) >
        1e-4);
}

TEST(GroundSession, MalformedCommandsAreRefusedWithTheirReasonAndChangeNothing) {
  const std::string script = std::string(kSetup) +
                             "0.2 malformed bad_crc set_goal 1 1\n"     // line 7
                             "0.2 malformed bad_mac set_goal 1 1\n"     // 8
                             "0.2 malformed replay set_goal 1 1\n"      // 9
                             "0.2 malformed unknown_function\n"         // 10
                             "0.2 malformed wrong_apid set_goal 1 1\n"  // 11
                             "0.2 malformed truncated set_goal 1 1\n"   // 12
                             "0.2 set_goal nan 1\n"                     // 13
                             "0.2 add_obstacle cylinder 3 3 -0.5\n"     // 14
                             "0.2 set_pose 2 2 0\n"                     // 15: mid-mission
                             "0.2 malformed garbage\n"                  // 16
                             "0.3 list_obstacles\n";                    // 17
  const ground::SessionLog log = run_script(script);
  const struct {
    int line;
    Reason reason;
  } refused[] = {
      {7, Reason::kBadPacket},        {8, Reason::kBadMac},      {9, Reason::kReplayed},
      {10, Reason::kUnknownFunction}, {11, Reason::kWrongApid},  {12, Reason::kBadPacket},
      {13, Reason::kNotFinite},       {14, Reason::kOutOfRange}, {15, Reason::kWrongMode}};
  for (const auto& r : refused) {
    const std::vector<telemetry::Ack> acks = acks_of(log, sequence_of_line(log, r.line));
    LONGS_EQUAL_TEXT(1, acks.size(), ("line " + std::to_string(r.line)).c_str());
    LONGS_EQUAL(static_cast<int>(AckOutcome::kRejected), acks[0].outcome);
    LONGS_EQUAL_TEXT(static_cast<int>(r.reason), acks[0].reason,
                     ("line " + std::to_string(r.line)).c_str());
  }
  // Garbage is no packet: no acknowledgement, but the board counted the bad frame.
  CHECK(log.housekeeping.back().second.frames_bad >= 1U);
  CHECK(log.housekeeping.back().second.commands_rejected >= 9U);
  // Nothing changed: the one designated obstacle is all the planner holds that was commanded,
  // and the rover still drives to the original goal, not to (1, 1).
  bool listed = false;
  for (const telemetry::ObstaclePacket& o : log.obstacles) {
    if (o.index == 0U) {
      DOUBLES_EQUAL(4.5, o.x_m, 1e-12);
      DOUBLES_EQUAL(2.25, o.y_m, 1e-12);
      listed = true;
    }
  }
  CHECK(listed);
  CHECK(log.truth.back().x_m > log.truth.front().x_m + 0.3);
  // The events of the refusals came down too.
  std::size_t rejected_events = 0;
  for (const telemetry::EventPacket& e : log.events) {
    rejected_events += e.id == commanding::kEventCommandRejected ? 1U : 0U;
  }
  CHECK(rejected_events >= 9U);
}
