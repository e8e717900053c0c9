// The dispatcher on the host-sim topology with the simulated pit attached (it advances with the
// ticks; a test may detach a device to make it fail): commands go up as COBS frames on the board's
// link, the scheduler runs its ticks and background slices, and the telemetry that comes down is
// parsed with the packet codec and the telemetry layouts. Commands execute between two sequencer
// stages, change what they name, and a component's refusal fails the command and changes nothing.
// The project headers come first: CppUTest's leak-detector macros must not see the standard ones.
#include "command_test_support.hpp"
#include "fsw/camera/cahvor.hpp"
#include "fsw/ccsds/cobs.hpp"
#include "fsw/ccsds/packet.hpp"
#include "fsw/commanding/command.hpp"
#include "fsw/commanding/dispatcher.hpp"
#include "fsw/commanding/ingest.hpp"
#include "fsw/events/events.hpp"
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
using telemetry::AckOutcome;

namespace {

std::uint64_t g_clock_ns = 0;
std::uint64_t test_clock() {
  return g_clock_ns;
}

// Built before the tests run (the leak detector would count it otherwise).
const std::shared_ptr<const sim::StereoRig> kRig =
    std::make_shared<const sim::StereoRig>(sim::StereoRigConfig::nominal());
std::unique_ptr<sim::Simulator> g_world;  // each test's pit, made in setup

//! What came down the link since the last clear().
struct Downlinked {
  std::vector<telemetry::Ack> acks;
  std::vector<telemetry::ObstaclePacket> obstacles;
  std::vector<telemetry::Housekeeping> housekeeping;
  std::vector<telemetry::NavigationRecord> records;
  std::vector<telemetry::EventPacket> events;
  std::size_t other = 0;
};

Downlinked g_down;
ccsds::CobsDecoder g_decoder;
std::uint32_t g_auth = 1;
std::uint16_t g_sequence = 0;

template <class T>
void take(const ccsds::ParsedPacket& p, std::vector<T>* into) {
  T packet{};
  CHECK(telemetry::decode_exact(p.user_data, p.user_data_bytes, packet));
  into->push_back(packet);
}

//! Reads the ground's end of the link; every frame must be a valid telemetry packet.
void receive() {
  std::uint8_t bytes[1024];
  for (std::size_t n = topology::link.ground_read(bytes, sizeof bytes); n > 0U;
       n = topology::link.ground_read(bytes, sizeof bytes)) {
    for (std::size_t i = 0; i < n; ++i) {
      const ccsds::CobsDecoder::Feed feed = g_decoder.feed(bytes[i]);
      CHECK(feed != ccsds::CobsDecoder::Feed::kBadFrame);
      if (feed != ccsds::CobsDecoder::Feed::kFrame) {
        continue;
      }
      ccsds::ParsedPacket p;
      CHECK(ccsds::parse_packet(g_decoder.frame(), g_decoder.frame_bytes(), p) ==
            ccsds::Status::kOk);
      CHECK(p.header.type == ccsds::PacketType::kTelemetry);
      switch (p.header.apid) {
        case config::kApidAck:
          take(p, &g_down.acks);
          break;
        case config::kApidObstacle:
          take(p, &g_down.obstacles);
          break;
        case config::kApidHousekeeping:
          take(p, &g_down.housekeeping);
          break;
        case config::kApidNavigation:
          take(p, &g_down.records);
          break;
        case config::kApidEvent:
          take(p, &g_down.events);
          break;
        default:
          ++g_down.other;
          break;
      }
    }
  }
}

//! Signs and frames `c` with the next anti-replay number onto the uplink; its packet sequence.
std::uint16_t send(Command c, const std::uint8_t* key = good_key()) {
  c.key_id = kKeyId;
  c.auth_sequence = g_auth++;
  const std::uint16_t sequence = g_sequence;
  g_sequence = ccsds::next_sequence_count(g_sequence);
  const Frame f = frame_of(encode(c, sequence, key));
  CHECK(topology::link.ground_write(f.bytes, f.size) == f.size);
  return sequence;
}

//! One board tick (ingest, motion, housekeeping, downlink), then what it sent down.
void tick() {
  topology::scheduler.on_tick();
  g_world->advance(static_cast<double>(config::kTickPeriodNs) * 1e-9);
  g_clock_ns += config::kTickPeriodNs;
  receive();
}

//! One background slice: one dispatcher step (pending commands, then one sequencer stage).
bool slice() {
  return topology::scheduler.run_background();
}

//! Ticks, each followed by the background slices until the job waits.
void run_ticks(int ticks) {
  for (int t = 0; t < ticks; ++t) {
    tick();
    for (int s = 0; s < 64 && slice(); ++s) {
    }
  }
  receive();
}

//! The acknowledgements of packet `sequence`, in the order they came.
std::vector<telemetry::Ack> acks_of(std::uint16_t sequence) {
  std::vector<telemetry::Ack> out;
  for (const telemetry::Ack& a : g_down.acks) {
    if (a.command_sequence == sequence) {
      out.push_back(a);
    }
  }
  return out;
}

//! True when packet `sequence` was accepted and then completed (or failed for `reason`).
void check_outcome(std::uint16_t sequence, AckOutcome outcome, Reason reason = Reason::kNone) {
  const std::vector<telemetry::Ack> acks = acks_of(sequence);
  LONGS_EQUAL(2, acks.size());
  if (acks.size() == 2U) {
    LONGS_EQUAL(static_cast<int>(AckOutcome::kAccepted), acks[0].outcome);
    LONGS_EQUAL(static_cast<int>(outcome), acks[1].outcome);
    LONGS_EQUAL(static_cast<int>(reason), acks[1].reason);
  }
}

navigation::MissionConfig idle_mission() {
  return navigation::default_mission_config(kRig->left_model(), kRig->right_model(),
                                            navigation::Mode::kIdle,
                                            geometry::Pose2{2.0, 2.25, 0.0});
}

Command obstacle(std::uint8_t kind, double x, double y, double a, double b, double tilt) {
  Command c = make_command(Function::kAddObstacle);
  c.obstacle_kind = kind;
  c.values[0] = x;
  c.values[1] = y;
  c.values[2] = a;
  c.values[3] = b;
  c.values[4] = tilt;
  return c;
}

Command mode_command(guidance::Mode mode, std::uint32_t iterations) {
  Command c = make_command(Function::kSetMode);
  c.mode = static_cast<std::uint8_t>(mode);
  c.count = iterations;
  return c;
}

//! Starts a reactive mission of `iterations` and runs until it is under way.
void start_reactive(std::uint32_t iterations) {
  const std::uint16_t go = send(mode_command(guidance::Mode::kReactive, iterations));
  run_ticks(2);
  check_outcome(go, AckOutcome::kCompleted);
  CHECK_FALSE(topology::sequencer.finished());
}

}  // namespace

TEST_GROUP(CommandDispatcher){void setup() override{events::log().clear();
topology::link.reset();
g_down = Downlinked{};
g_decoder.reset();
g_auth = 1;
g_sequence = 0;
// A step the last test's mission left running ends before the executor is configured again.
topology::step_executor.abort();
for (std::uint32_t n = 0; n < 100U && topology::step_executor.busy(); ++n) {
  topology::step_executor.run(n);
}
sim::SimConfig world{};
world.rover.start = geometry::Pose2{2.0, 2.25, 0.0};
world.world.keep_clear.push_back(sim::KeepClear{2.0, 2.25, 0.8});
g_world = std::make_unique<sim::Simulator>(world, kRig);
CHECK(topology::configure(g_world.get(), test_clock));
topology::command_keys.clear();
CHECK(topology::command_keys.load(kKeyId, good_key()));
// The board boots idle with its calibration and the flight defaults, as the bench's does.
CHECK(topology::sequencer.configure(idle_mission()));
}
void teardown() override {
  topology::detach();
  g_world.reset();
  g_down = Downlinked{};  // frees what the test received before the leak check
}
}
;

TEST(CommandDispatcher, ACommandIsExecutedInTheBackgroundNotInTheTick) {
  // GIVEN set_goal on the link
  const std::uint16_t seq = send(Command{valid_command(Function::kSetGoal, 0)});
  // WHEN one tick runs THEN it is accepted and queued, but the planner has no goal yet
  tick();
  LONGS_EQUAL(1, acks_of(seq).size());
  LONGS_EQUAL(1, topology::command_queue.size());
  CHECK_FALSE(topology::planner.has_goal());
  // WHEN the background job takes one slice THEN the goal is set and the command completed
  (void)slice();
  CHECK(topology::planner.has_goal());
  DOUBLES_EQUAL(12.5, topology::planner.goal_x_m(), 0.0);
  DOUBLES_EQUAL(-7.25, topology::planner.goal_y_m(), 0.0);
  LONGS_EQUAL(0, topology::command_queue.size());
  tick();
  check_outcome(seq, AckOutcome::kCompleted);
  LONGS_EQUAL(1, topology::command_dispatcher.stats().completed);
}

TEST(CommandDispatcher, ObstaclesAreAddedListedAndCleared) {
  // GIVEN a cylinder and an ellipse designated
  const std::uint16_t c1 = send(obstacle(0, 2.0, 1.0, 0.3, 0.3, 0.0));
  const std::uint16_t c2 = send(obstacle(1, -1.0, 3.0, 0.8, 0.4, 0.5));
  run_ticks(3);
  check_outcome(c1, AckOutcome::kCompleted);
  check_outcome(c2, AckOutcome::kCompleted);
  LONGS_EQUAL(2, topology::planner.obstacles().size());
  // WHEN they are listed THEN one obstacle packet each comes down, as designated
  const std::uint16_t list = send(make_command(Function::kListObstacles));
  run_ticks(3);
  check_outcome(list, AckOutcome::kCompleted);
  LONGS_EQUAL(2, g_down.obstacles.size());
  if (g_down.obstacles.size() == 2U) {
    const telemetry::ObstaclePacket& a = g_down.obstacles[0];
    const telemetry::ObstaclePacket& b = g_down.obstacles[1];
    LONGS_EQUAL(0, a.index);
    LONGS_EQUAL(2, a.count);
    LONGS_EQUAL(static_cast<int>(planning::ObstacleKind::kCylinder), a.kind);
    DOUBLES_EQUAL(2.0, a.x_m, 0.0);
    DOUBLES_EQUAL(1.0, a.y_m, 0.0);
    DOUBLES_EQUAL(0.3, a.a_m, 0.0);
    DOUBLES_EQUAL(0.3, a.b_m, 0.0);
    LONGS_EQUAL(1, b.index);
    LONGS_EQUAL(2, b.count);
    LONGS_EQUAL(static_cast<int>(planning::ObstacleKind::kEllipse), b.kind);
    DOUBLES_EQUAL(-1.0, b.x_m, 0.0);
    DOUBLES_EQUAL(3.0, b.y_m, 0.0);
    DOUBLES_EQUAL(0.8, b.a_m, 0.0);
    DOUBLES_EQUAL(0.4, b.b_m, 0.0);
    DOUBLES_EQUAL(0.5, b.tilt_rad, 0.0);
  }
  // WHEN they are cleared and listed again THEN none is held and none comes down
  const std::uint16_t clear = send(make_command(Function::kClearObstacles));
  const std::uint16_t relist = send(make_command(Function::kListObstacles));
  g_down.obstacles.clear();
  run_ticks(3);
  check_outcome(clear, AckOutcome::kCompleted);
  check_outcome(relist, AckOutcome::kCompleted);
  LONGS_EQUAL(0, topology::planner.obstacles().size());
  LONGS_EQUAL(0, g_down.obstacles.size());
}

TEST(CommandDispatcher, ACylinderTakesItsRadiusForBothAxes) {
  // The second axis of a cylinder is not used: the planner holds b = a.
  const std::uint16_t c = send(obstacle(0, 2.0, 1.0, 0.3, 0.7, 0.0));
  run_ticks(3);
  check_outcome(c, AckOutcome::kCompleted);
  LONGS_EQUAL(1, topology::planner.obstacles().size());
  DOUBLES_EQUAL(0.3, topology::planner.obstacles().at(0).b_m, 0.0);
}

TEST(CommandDispatcher, AComponentRefusalFailsTheCommandAndChangesNothing) {
  // GIVEN one obstacle held
  const std::uint16_t first = send(obstacle(1, -1.0, 3.0, 0.8, 0.4, 0.5));
  run_ticks(3);
  check_outcome(first, AckOutcome::kCompleted);
  // WHEN an ellipse arrives whose minor axis exceeds its major one (within the command's
  // ranges, but no ellipse the planner takes)
  const std::uint16_t bad = send(obstacle(1, 4.0, 4.0, 0.2, 0.9, 0.0));
  run_ticks(3);
  // THEN it was accepted, then failed as refused, with an event, and the list is as it was
  check_outcome(bad, AckOutcome::kFailed, Reason::kRefused);
  LONGS_EQUAL(1, topology::planner.obstacles().size());
  DOUBLES_EQUAL(-1.0, topology::planner.obstacles().at(0).x_m, 0.0);
  LONGS_EQUAL(1, topology::command_dispatcher.stats().failed);
  LONGS_EQUAL(1, events::log().count_of(kEventCommandFailed));
  bool named = false;
  for (const telemetry::EventPacket& e : g_down.events) {
    named = named || (e.id == kEventCommandFailed && e.arg0 == 0x03 &&
                      e.arg1 == static_cast<std::int32_t>(Reason::kRefused));
  }
  CHECK(named);
}

TEST(CommandDispatcher, ARejectedCommandChangesNothingOnTheBoard) {
  const std::uint16_t bad = send(obstacle(0, 2.0, 1.0, 0.3, 0.3, 0.0), other_key());
  run_ticks(3);
  const std::vector<telemetry::Ack> acks = acks_of(bad);
  LONGS_EQUAL(1, acks.size());
  LONGS_EQUAL(static_cast<int>(AckOutcome::kRejected), acks[0].outcome);
  LONGS_EQUAL(static_cast<int>(Reason::kBadMac), acks[0].reason);
  LONGS_EQUAL(0, topology::planner.obstacles().size());
  LONGS_EQUAL(0, topology::command_dispatcher.stats().completed);
}

TEST(CommandDispatcher, ACommandRunsBeforeTheNextStageNotAfterIt) {
  // GIVEN a reactive mission between two iterations (the next stage would acquire a pair)
  start_reactive(20);
  for (int n = 0; n < 2000; ++n) {
    if (topology::sequencer.records() >= 1U &&
        topology::sequencer.phase() == navigation::Phase::kAcquire) {
      break;
    }
    tick();
    (void)slice();
  }
  CHECK(topology::sequencer.phase() == navigation::Phase::kAcquire);
  const std::uint32_t attempts = topology::cameras.attempts();
  const std::uint32_t records = topology::sequencer.records();
  // WHEN set_mode idle arrives and is queued by a tick
  const std::uint16_t idle = send(mode_command(guidance::Mode::kIdle, 1));
  tick();
  CHECK_FALSE(topology::sequencer.finished());
  // THEN the next slice runs it before the stage: the mission ends without acquiring again
  (void)slice();
  CHECK(topology::sequencer.finished());
  LONGS_EQUAL(attempts, topology::cameras.attempts());
  LONGS_EQUAL(records, topology::sequencer.records());
  run_ticks(1);
  check_outcome(idle, AckOutcome::kCompleted);
}

TEST(CommandDispatcher, AMissionRunsAndSendsOneRecordPerIteration) {
  start_reactive(3);
  for (int n = 0; n < 3000 && !topology::sequencer.finished(); ++n) {
    run_ticks(1);
  }
  run_ticks(2);  // the last record goes down the tick after it was taken
  CHECK(topology::sequencer.finished());
  LONGS_EQUAL(3, topology::sequencer.records());
  LONGS_EQUAL(3, g_down.records.size());
  for (std::size_t i = 0; i < g_down.records.size(); ++i) {
    LONGS_EQUAL(i, g_down.records[i].iteration);
  }
  // The first map is the vision reference: nothing to measure against yet.
  LONGS_EQUAL(static_cast<int>(navigation::VisionStatus::kNone), g_down.records[0].vision);
  // The mission's end sent housekeeping at once, idle.
  CHECK(!g_down.housekeeping.empty());
  const telemetry::Housekeeping& last = g_down.housekeeping.back();
  LONGS_EQUAL(static_cast<int>(navigation::Phase::kIdle), last.phase);
  LONGS_EQUAL(3, last.records);
}

TEST(CommandDispatcher, StopEndsTheMissionAtTheNextBoundary) {
  // GIVEN a long reactive mission under way
  start_reactive(100);
  run_ticks(20);
  CHECK_FALSE(topology::sequencer.finished());
  // WHEN stop arrives
  const std::uint16_t stop = send(make_command(Function::kStop));
  tick();
  // THEN it is accepted and completed in that tick, and the mission ends at the next boundary
  check_outcome(stop, AckOutcome::kCompleted);
  run_ticks(3);
  CHECK(topology::sequencer.finished());
  CHECK(topology::sequencer.records() < 100U);
  LONGS_EQUAL(0, topology::command_queue.size());
}

TEST(CommandDispatcher, SetPoseWhileIdleRestartsTheFilterThere) {
  Command pose = valid_command(Function::kSetPose, 0);
  const std::uint16_t seq = send(pose);
  run_ticks(2);
  check_outcome(seq, AckOutcome::kCompleted);
  const geometry::Pose2 state = topology::estimator.state();
  DOUBLES_EQUAL(1.0, state.x_m, 1e-12);
  DOUBLES_EQUAL(2.0, state.y_m, 1e-12);
  DOUBLES_EQUAL(0.5, state.theta_rad, 1e-12);
  DOUBLES_EQUAL(0.01, topology::estimator.covariance()(0, 0), 1e-15);
  DOUBLES_EQUAL(0.003, topology::estimator.covariance()(2, 2), 1e-15);
}

TEST(CommandDispatcher, GoalThenGoToGoalInTheSameTickStartsTheMission) {
  // GIVEN an operator's goal and go, sent together (they arrive in the same tick)
  Command goal = make_command(Function::kSetGoal);
  goal.values[0] = 3.0;
  goal.values[1] = 0.0;
  const std::uint16_t g = send(goal);
  const std::uint16_t go = send(mode_command(guidance::Mode::kGoToGoal, 5));
  run_ticks(3);
  // THEN both are completed: the goal is set before the mode is checked for it
  check_outcome(g, AckOutcome::kCompleted);
  check_outcome(go, AckOutcome::kCompleted);
  CHECK_FALSE(topology::sequencer.finished());
}

TEST(CommandDispatcher, GoToGoalQueuedWithoutAnyGoalFailsForTheModeWhenExecuted) {
  // GIVEN a no-op and go-to-goal sent together, and no goal anywhere
  const std::uint16_t noop = send(make_command(Function::kNoOp));
  const std::uint16_t go = send(mode_command(guidance::Mode::kGoToGoal, 5));
  run_ticks(3);
  // THEN go-to-goal, accepted behind the no-op, fails when executed: still no goal
  check_outcome(noop, AckOutcome::kCompleted);
  check_outcome(go, AckOutcome::kFailed, Reason::kWrongMode);
  CHECK(topology::sequencer.finished());
  LONGS_EQUAL(1, topology::command_dispatcher.stats().failed);
}

TEST(CommandDispatcher, HousekeepingCarriesTheLinkCounters) {
  // GIVEN one accepted, one rejected command and one bad frame
  (void)send(make_command(Function::kNoOp));
  (void)send(make_command(Function::kNoOp), other_key());
  const std::uint8_t garbage[] = {0x07, 0x01, 0x02, 0x00};
  CHECK(topology::link.ground_write(garbage, sizeof garbage) == sizeof garbage);
  // WHEN the board runs for two housekeeping periods and one tick
  run_ticks(2 * static_cast<int>(config::kHousekeepingPeriodTicks) + 1);
  // THEN housekeeping came every period, idle, and the last one holds the counts
  LONGS_EQUAL(3, g_down.housekeeping.size());
  const telemetry::Housekeeping& h = g_down.housekeeping.back();
  LONGS_EQUAL(1, h.commands_accepted);
  LONGS_EQUAL(1, h.commands_rejected);
  LONGS_EQUAL(1, h.commands_completed);
  LONGS_EQUAL(0, h.commands_failed);
  LONGS_EQUAL(1, h.frames_bad);
  LONGS_EQUAL(static_cast<int>(guidance::Mode::kIdle), h.mode);
  LONGS_EQUAL(config::kHousekeepingPeriodTicks, h.ticks - g_down.housekeeping[1].ticks);
  LONGS_EQUAL(config::kHousekeepingPeriodTicks,
              g_down.housekeeping[1].ticks - g_down.housekeeping[0].ticks);
}

TEST(CommandDispatcher, AMotorFaultEntersSafeModeWhichOnlyClearSafeModeLeaves) {
  // GIVEN a mission under way WHEN the motor drives stop answering
  start_reactive(50);
  topology::motors.attach(nullptr);
  for (int n = 0; n < 2000 && !topology::sequencer.finished(); ++n) {
    run_ticks(1);
  }
  // THEN safe mode, for the motor fault, and the mission has ended
  CHECK(topology::sequencer.finished());
  CHECK(topology::fault_protection.safe_mode());
  CHECK(topology::fault_protection.safe_mode_reason() == health::Fault::kMotorFault);
  bool raised = false;
  const events::SystemEventLog& log = events::log();
  for (std::size_t i = 0; i < log.size(); ++i) {
    raised = raised || (log.at(i).id == health::kEventSafeModeEntered &&
                        log.at(i).arg0 == static_cast<std::int32_t>(health::Fault::kMotorFault));
  }
  CHECK(raised);
  run_ticks(2);
  CHECK(!g_down.housekeeping.empty());
  LONGS_EQUAL(1, g_down.housekeeping.back().safe_mode);
  LONGS_EQUAL(static_cast<int>(health::Fault::kMotorFault),
              g_down.housekeeping.back().safe_mode_fault);
  // WHEN a mission is commanded THEN it is rejected; commands are still served
  const std::uint16_t refused = send(mode_command(guidance::Mode::kReactive, 5));
  const std::uint16_t noop = send(make_command(Function::kNoOp));
  run_ticks(3);
  LONGS_EQUAL(1, acks_of(refused).size());
  LONGS_EQUAL(static_cast<int>(Reason::kWrongMode), acks_of(refused)[0].reason);
  check_outcome(noop, AckOutcome::kCompleted);
  // WHEN the motors answer again and clear_safe_mode is sent THEN a mission starts
  topology::motors.attach(g_world.get());
  const std::uint16_t cleared = send(make_command(Function::kClearSafeMode));
  run_ticks(3);
  check_outcome(cleared, AckOutcome::kCompleted);
  CHECK_FALSE(topology::fault_protection.safe_mode());
  start_reactive(5);
}
