// The command ingest against a fake byte link: COBS frames in, acknowledgement packets out (read
// back with the packet parser and the telemetry layouts), events, counters, the queue, a stop
// that aborts a real step executor on fake wheels, and the mode checks against a real sequencer
// and guidance (on fake camera, range-map and registration stages that are never stepped).
// The project headers come first: CppUTest's leak-detector macros must not see the standard ones.
#include "command_test_support.hpp"
#include "fsw/camera/cahvor.hpp"
#include "fsw/ccsds/packet.hpp"
#include "fsw/commanding/command.hpp"
#include "fsw/commanding/ingest.hpp"
#include "fsw/config/health_config.hpp"
#include "fsw/events/events.hpp"
#include "fsw/navigation/mission.hpp"
#include "fsw/navigation/sequencer.hpp"
#include "fsw/telemetry/downlink.hpp"
#include "fsw/telemetry/packets.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::commanding;
using namespace rovernav::commanding::test;
using telemetry::AckOutcome;

namespace {

//! The flight side's end of a byte link: the test queues uplink bytes; downlink bytes vanish.
class FakeLink final : public hal::SerialLink {
 public:
  std::size_t write(const std::uint8_t* /*data*/, std::size_t length) override { return length; }
  std::size_t read(std::uint8_t* data, std::size_t capacity) override {
    largest_request = capacity > largest_request ? capacity : largest_request;
    std::size_t n = 0;
    for (; n < capacity && head < size; ++n) {
      data[n] = bytes[head++];
    }
    return n;
  }
  void put(const std::uint8_t* data, std::size_t n) {
    CHECK(size + n <= sizeof bytes);
    std::memcpy(bytes + size, data, n);
    size += n;
  }
  void put(const Frame& f) { put(f.bytes, f.size); }
  void put_byte(std::uint8_t b) { put(&b, 1); }
  std::size_t waiting() const { return size - head; }
  void clear() {
    head = 0;
    size = 0;
    largest_request = 0;
  }

  std::uint8_t bytes[32768] = {};
  std::size_t head = 0;
  std::size_t size = 0;
  std::size_t largest_request = 0;
};

//! Motors and encoders: a driven side's wheels count 64 per read.
class FakeWheels final : public hal::MotorDrive, public hal::WheelEncoders {
 public:
  hal::Status set(hal::Side side, hal::Drive drive) override {
    drive_[static_cast<int>(side)] = drive;
    return hal::Status::kOk;
  }
  hal::Status read(hal::EncoderSample* sample) override {
    for (int side = 0; side < 2; ++side) {
      counts_[side] += drive_[side] == hal::Drive::kForward   ? 64
                       : drive_[side] == hal::Drive::kReverse ? -64
                                                              : 0;
    }
    for (std::size_t w = 0; w < hal::kWheelCount; ++w) {
      sample->counts[w] = counts_[w / hal::kWheelsPerSide];
    }
    return hal::Status::kOk;
  }
  hal::Drive drive(hal::Side side) const { return drive_[static_cast<int>(side)]; }

 private:
  hal::Drive drive_[2] = {hal::Drive::kOff, hal::Drive::kOff};
  std::int32_t counts_[2] = {0, 0};
};

//! No camera: the sequencer is configured and started here, never stepped.
class NoCamera final : public hal::FrameGrabber {
 public:
  hal::Status acquire(std::uint8_t*, std::uint8_t*, std::size_t, hal::FrameInfo*) override {
    return hal::Status::kTimeout;
  }
};

class NoRangeMap final : public rangemap::RangeMapPort {
 public:
  bool configure(const rangemap::RangeMapStageConfig& config) override {
    level_ = config.level_px;
    return rangemap::level_valid(config.level_px);
  }
  std::uint8_t level_px() const override { return level_; }
  rangemap::GenerateStatus generate(const imaging::GreyView&, const imaging::GreyView&,
                                    rangemap::RangeMap* map) override {
    map->reset(true);
    return rangemap::GenerateStatus::kImageTooSmall;
  }

 private:
  std::uint8_t level_ = 0;
};

class NoRegistration final : public registration::MotionMeasurementPort {
 public:
  bool configure(const registration::RegistrationStageConfig&) override { return true; }
  bool select(std::uint8_t, const rangemap::RangeMap&) override { return false; }
  registration::Measurement measure(std::uint8_t, std::uint8_t, const geometry::Pose2&,
                                    std::uint32_t) override {
    registration::Measurement m{};
    m.verdict = registration::Verdict::kFailed;
    return m;
  }
};

// Large: static, as on the board.
FakeLink g_link;
FakeWheels g_wheels;
NoCamera g_camera;
NoRangeMap g_range_map;
NoRegistration g_registration;
navigation::StereoFrame g_frame;
rangemap::FlightRangeMap g_maps[2];
estimation::Estimator g_estimator;
planning::Planner g_planner;
planning::ObstacleExtractor g_extractor;
reactive::ReactiveAvoider g_reactive;
guidance::Guidance g_guidance;
localisation::Localiser g_localiser;
motion::StepExecutor g_motion;
health::FaultProtection g_health;
navigation::Sequencer g_sequencer;
KeyTable g_keys;
CommandQueue g_queue;
telemetry::TelemetryQueue g_telemetry;
CommandIngest g_ingest;
std::uint32_t g_tick = 0;

IngestPorts ingest_ports() {
  return IngestPorts{&g_link,   &g_keys,      &g_queue,    &g_telemetry,
                     &g_motion, &g_sequencer, &g_guidance, &g_health};
}

navigation::MissionConfig idle_mission() {
  camera::Cahvor left{};
  camera::Cahvor right{};
  camera::nominal_stereo_pair(&left, &right);
  return navigation::default_mission_config(left, right, navigation::Mode::kIdle,
                                            geometry::Pose2{0.0, 0.0, 0.0});
}

//! Sends `c` on the link as the ground would: signed, framed.
void send(const Command& c, std::uint16_t sequence = 7) {
  g_link.put(frame_of(encode(c, sequence)));
}

//! Runs the ingest until the link is drained (at most `ticks` runs).
void ingest(int ticks = 50) {
  for (int n = 0; n < ticks && g_link.waiting() > 0U; ++n) {
    g_ingest.run(g_tick++);
  }
}

//! Every acknowledgement the ingest queued, oldest first; each parses as a telemetry packet on
//! the acknowledgement APID with the acknowledgement layout, and nothing else was queued.
std::vector<telemetry::Ack> take_acks() {
  std::vector<telemetry::Ack> acks;
  std::uint8_t packet[config::kMaxPacketBytes];
  for (std::size_t size = g_telemetry.pop(packet); size > 0U; size = g_telemetry.pop(packet)) {
    ccsds::ParsedPacket parsed;
    CHECK(ccsds::parse_packet(packet, size, parsed) == ccsds::Status::kOk);
    CHECK(parsed.header.type == ccsds::PacketType::kTelemetry);
    LONGS_EQUAL(config::kApidAck, parsed.header.apid);
    telemetry::Ack ack{};
    CHECK(telemetry::decode_exact(parsed.user_data, parsed.user_data_bytes, ack));
    acks.push_back(ack);
  }
  return acks;
}

//! The only acknowledgement queued.
telemetry::Ack take_ack() {
  const std::vector<telemetry::Ack> acks = take_acks();
  LONGS_EQUAL(1, acks.size());
  return acks.empty() ? telemetry::Ack{} : acks[0];
}

std::size_t events_of(std::uint16_t id) {
  return events::log().count_of(id);
}

//! The newest event with `id` (FAIL when none).
platform::Event newest(std::uint16_t id) {
  const events::SystemEventLog& log = events::log();
  for (std::size_t i = log.size(); i-- > 0U;) {
    if (log.at(i).id == id) {
      return log.at(i);
    }
  }
  FAIL("no such event");
  return platform::Event{};
}

void check_ack(const telemetry::Ack& ack, AckOutcome outcome, Reason reason, std::uint8_t function,
               std::uint16_t sequence) {
  LONGS_EQUAL(static_cast<int>(outcome), ack.outcome);
  LONGS_EQUAL(static_cast<int>(reason), ack.reason);
  LONGS_EQUAL(function, ack.function_code);
  LONGS_EQUAL(sequence, ack.command_sequence);
}

void start_mission() {
  CHECK(g_sequencer.start(navigation::Mode::kReactive, 5));
  CHECK_FALSE(g_sequencer.finished());
}

}  // namespace

TEST_GROUP(CommandIngest){void setup() override{events::log().clear();
g_link.clear();
g_telemetry.clear();
g_keys.clear();
CHECK(g_keys.load(kKeyId, good_key()));
CHECK(g_guidance.connect(guidance::GuidancePorts{&g_planner, &g_extractor, &g_reactive}));
CHECK(g_health.connect(&g_motion));
CHECK(g_sequencer.connect(navigation::SequencerPorts{&g_camera,
                                                     &g_frame,
                                                     {&g_maps[0], &g_maps[1]},
                                                     &g_range_map,
                                                     &g_registration,
                                                     &g_estimator,
                                                     &g_localiser,
                                                     &g_guidance,
                                                     &g_motion,
                                                     &g_health}));
// A step the last test left running ends before the executor is configured again.
g_motion.abort();
for (int n = 0; n < 100 && g_motion.busy(); ++n) {
  g_motion.run(g_tick++);
}
CHECK(g_motion.configure(motion::default_motion_config(&g_wheels, &g_wheels)));
CHECK(g_sequencer.configure(idle_mission()));
CHECK(g_ingest.connect(ingest_ports()));
}
}
;

// --- Accepted commands --------------------------------------------------------------------

TEST(CommandIngest, AValidCommandIsQueuedAcknowledgedAndRaisesAnEvent) {
  // GIVEN set_goal on the link, packet 33, anti-replay number 5
  const Command sent = valid_command(Function::kSetGoal, 5);
  const Frame frame = frame_of(encode(sent, 33));
  g_link.put(frame);
  // WHEN the ingest runs once
  g_ingest.run(g_tick++);
  // THEN it is queued as sent
  LONGS_EQUAL(frame.size, g_ingest.stats().bytes);
  LONGS_EQUAL(1, g_ingest.stats().frames);
  LONGS_EQUAL(0, g_ingest.stats().frames_bad);
  LONGS_EQUAL(1, g_ingest.stats().accepted);
  LONGS_EQUAL(0, g_ingest.stats().rejected);
  LONGS_EQUAL(1, g_queue.size());
  Command queued{};
  CHECK(g_queue.pop(&queued));
  Command expected = sent;
  expected.packet_sequence = 33;
  const char* difference = first_difference(expected, queued);
  CHECK_TEXT(difference == nullptr, difference);
  // AND acknowledged as accepted with its key id and number
  const telemetry::Ack ack = take_ack();
  check_ack(ack, AckOutcome::kAccepted, Reason::kNone, 0x02, 33);
  LONGS_EQUAL(kKeyId, ack.key_id);
  LONGS_EQUAL(5, ack.auth_sequence);
  // AND an accepted event names its function and packet
  LONGS_EQUAL(1, events_of(kEventCommandAccepted));
  LONGS_EQUAL(0x02, newest(kEventCommandAccepted).arg0);
  LONGS_EQUAL(33, newest(kEventCommandAccepted).arg1);
  LONGS_EQUAL(0, events_of(kEventCommandRejected));
}

TEST(CommandIngest, CommandsQueueInTheOrderTheyArrived) {
  for (std::uint32_t n = 1; n <= 5; ++n) {
    send(valid_command(Function::kNoOp, n), static_cast<std::uint16_t>(100U + n));
  }
  ingest();
  LONGS_EQUAL(5, g_queue.size());
  const std::vector<telemetry::Ack> acks = take_acks();
  LONGS_EQUAL(5, acks.size());
  for (std::uint32_t n = 1; n <= 5; ++n) {
    Command c{};
    CHECK(g_queue.pop(&c));
    LONGS_EQUAL(n, c.auth_sequence);
    LONGS_EQUAL(100U + n, acks[n - 1U].command_sequence);
  }
}

TEST(CommandIngest, ReadsAtMostItsBytesPerTick) {
  // GIVEN three set_filter frames, more bytes than one tick takes
  for (std::uint32_t n = 1; n <= 3; ++n) {
    send(valid_command(Function::kSetFilter, n));
  }
  const std::size_t total = g_link.waiting();
  CHECK(total > config::kUplinkBytesPerTick);
  // WHEN the ingest runs once THEN it took exactly one tick's bytes
  g_ingest.run(g_tick++);
  LONGS_EQUAL(config::kUplinkBytesPerTick, g_ingest.stats().bytes);
  CHECK(g_link.largest_request <= config::kUplinkBytesPerTick);
  // AND the frames split across ticks all arrive
  ingest();
  LONGS_EQUAL(total, g_ingest.stats().bytes);
  LONGS_EQUAL(3, g_ingest.stats().accepted);
  LONGS_EQUAL(3, g_queue.size());
}

// --- Refusals -----------------------------------------------------------------------------

TEST(CommandIngest, EachRefusalIsAcknowledgedWithItsReasonCountedAndChangesNothing) {
  struct Case {
    Packet packet;
    Reason reason;
    std::uint8_t function_code;  // as far as it was read
    std::uint8_t argument_index;
  };
  std::vector<Case> cases;
  Packet p = encode(valid_command(Function::kSetGoal, 20));
  p.bytes[p.size - 1U] ^= 0xFFU;
  cases.push_back({p, Reason::kBadPacket, 0, 0});
  p = encode(valid_command(Function::kSetGoal, 20));
  p.bytes[1] = static_cast<std::uint8_t>(config::kApidHousekeeping);
  refit_crc(p);
  cases.push_back({p, Reason::kWrongApid, 0, 0});
  p = encode(valid_command(Function::kSetGoal, 20));
  p.bytes[0] &= static_cast<std::uint8_t>(~0x10U);
  refit_crc(p);
  cases.push_back({p, Reason::kNotTelecommand, 0, 0});
  Command c = valid_command(Function::kSetGoal, 20);
  c.key_id = 4;
  cases.push_back({encode(c), Reason::kUnknownKey, 0, 0});
  cases.push_back(
      {encode(valid_command(Function::kSetGoal, 20), 7, other_key()), Reason::kBadMac, 0, 0});
  cases.push_back({hand_built(kKeyId, 20, 0x42, nullptr, 0), Reason::kUnknownFunction, 0x42, 0});
  const std::uint8_t three[3] = {};
  cases.push_back({hand_built(kKeyId, 20, 0x02, three, 3), Reason::kBadLength, 0x02, 0});
  c = valid_command(Function::kAddObstacle, 20);
  c.values[3] = std::numeric_limits<double>::infinity();
  cases.push_back({encode(c), Reason::kNotFinite, 0x03, 4});
  c = valid_command(Function::kSetPose, 20);
  c.values[5] = 10.0;
  cases.push_back({encode(c), Reason::kOutOfRange, 0x0C, 5});
  cases.push_back({encode(valid_command(Function::kSetGoal, 19)), Reason::kReplayed, 0x00, 0});

  // GIVEN an ingest that accepted number 19
  send(valid_command(Function::kNoOp, 19));
  ingest();
  (void)take_acks();
  Command drained{};
  CHECK(g_queue.pop(&drained));
  std::uint32_t rejected = 0;
  for (const Case& k : cases) {
    // WHEN a bad packet arrives
    g_link.put(frame_of(k.packet));
    ingest();
    // THEN it is rejected with its reason and where it failed, counted and raised
    const char* name = reason_name(k.reason);
    const telemetry::Ack ack = take_ack();
    LONGS_EQUAL_TEXT(static_cast<int>(AckOutcome::kRejected), ack.outcome, name);
    LONGS_EQUAL_TEXT(static_cast<int>(k.reason), ack.reason, name);
    LONGS_EQUAL_TEXT(k.function_code, ack.function_code, name);
    LONGS_EQUAL_TEXT(k.argument_index, ack.argument_index, name);
    LONGS_EQUAL_TEXT(7, ack.command_sequence, name);
    LONGS_EQUAL_TEXT(++rejected, g_ingest.stats().rejected, name);
    LONGS_EQUAL_TEXT(1, g_ingest.stats().rejected_by[static_cast<std::size_t>(k.reason)], name);
    LONGS_EQUAL_TEXT(static_cast<int>(k.reason), newest(kEventCommandRejected).arg0, name);
    LONGS_EQUAL_TEXT(k.function_code, newest(kEventCommandRejected).arg1, name);
    // AND nothing was queued
    LONGS_EQUAL_TEXT(0, g_queue.size(), name);
  }
  LONGS_EQUAL(1, g_ingest.stats().accepted);
  // AND number 20, which every refused packet carried, is still fresh
  send(valid_command(Function::kNoOp, 20));
  ingest();
  check_ack(take_ack(), AckOutcome::kAccepted, Reason::kNone, 0x01, 7);
}

TEST(CommandIngest, QueueFullIsRefusedWithItsReason) {
  // GIVEN a command queue that holds its configured capacity
  std::size_t held = 0;
  while (held < 2U * config::kCommandQueueCapacity &&
         g_queue.push(valid_command(Function::kNoOp, 0))) {
    ++held;
  }
  LONGS_EQUAL(config::kCommandQueueCapacity, held);
  LONGS_EQUAL(config::kCommandQueueCapacity, g_queue.size());
  // WHEN one more valid command arrives
  send(valid_command(Function::kSetGoal, 8), 12);
  ingest();
  // THEN it is rejected as queue full, with its key id and number, and the queue is as it was
  const telemetry::Ack ack = take_ack();
  check_ack(ack, AckOutcome::kRejected, Reason::kQueueFull, 0x02, 12);
  LONGS_EQUAL(kKeyId, ack.key_id);
  LONGS_EQUAL(8, ack.auth_sequence);
  LONGS_EQUAL(1, g_ingest.stats().rejected_by[static_cast<std::size_t>(Reason::kQueueFull)]);
  LONGS_EQUAL(0, g_ingest.stats().accepted);
  LONGS_EQUAL(config::kCommandQueueCapacity, g_queue.size());
  for (std::size_t i = 0; i < held; ++i) {
    Command c{};
    CHECK(g_queue.pop(&c));
    CHECK(c.function == Function::kNoOp);
  }
  // AND an authenticated command refused for the rover's state spent its number: a recording
  // of it is not accepted once the queue has room
  send(valid_command(Function::kSetGoal, 8), 12);
  ingest();
  check_ack(take_ack(), AckOutcome::kRejected, Reason::kReplayed, 0x00, 12);
  send(valid_command(Function::kSetGoal, 9), 13);
  ingest();
  check_ack(take_ack(), AckOutcome::kAccepted, Reason::kNone, 0x02, 13);
}

TEST(CommandIngest, GarbageAndTruncatedFramesCountAsBadAndTheNextFrameDecodes) {
  // GIVEN a frame whose code byte promises more bytes than come before the delimiter
  const std::uint8_t short_block[] = {0x05, 0x11, 0x22, 0x00};
  g_link.put(short_block, sizeof short_block);
  // AND a real frame cut inside its first block
  const Frame whole = frame_of(encode(valid_command(Function::kSetGoal, 1)));
  CHECK(whole.bytes[0] >= 2U);
  g_link.put(whole.bytes, whole.bytes[0] - 1U);
  g_link.put_byte(0x00);
  // AND more non-zero bytes than any frame holds
  for (std::size_t i = 0; i < config::kMaxFrameBytes + 10U; ++i) {
    g_link.put_byte(static_cast<std::uint8_t>(1U + i % 255U));
  }
  g_link.put_byte(0x00);
  // AND then a valid frame
  send(valid_command(Function::kSetGoal, 2), 40);
  // WHEN the ingest reads it all
  ingest();
  // THEN three frames were bad, each raised with the count so far
  LONGS_EQUAL(3, g_ingest.stats().frames_bad);
  LONGS_EQUAL(3, events_of(kEventBadFrame));
  LONGS_EQUAL(3, newest(kEventBadFrame).arg0);
  // AND the valid frame after them was accepted
  LONGS_EQUAL(1, g_ingest.stats().frames);
  LONGS_EQUAL(1, g_ingest.stats().accepted);
  check_ack(take_ack(), AckOutcome::kAccepted, Reason::kNone, 0x02, 40);
  LONGS_EQUAL(1, g_queue.size());
}

TEST(CommandIngest, AFrameThatIsNotAPacketIsRejectedAsABadPacket) {
  // GIVEN a well-formed COBS frame of two bytes (no space packet is that short)
  const std::uint8_t tiny[] = {0x03, 0x41, 0x42, 0x00};
  g_link.put(tiny, sizeof tiny);
  ingest();
  // THEN the frame counts as a frame, and its packet is rejected
  LONGS_EQUAL(1, g_ingest.stats().frames);
  LONGS_EQUAL(0, g_ingest.stats().frames_bad);
  const telemetry::Ack ack = take_ack();
  LONGS_EQUAL(static_cast<int>(AckOutcome::kRejected), ack.outcome);
  LONGS_EQUAL(static_cast<int>(Reason::kBadPacket), ack.reason);
}

TEST(CommandIngest, ALostDelimiterCostsTheTwoFramesItJoinedNotTheNext) {
  // GIVEN frame A without its delimiter, then frames B and C
  const Frame a = frame_of(encode(valid_command(Function::kNoOp, 1), 1));
  g_link.put(a.bytes, a.size - 1U);
  send(valid_command(Function::kNoOp, 2), 2);
  send(valid_command(Function::kNoOp, 3), 3);
  ingest();
  // THEN A and B arrive as one frame that is no packet, and C is accepted
  LONGS_EQUAL(2, g_ingest.stats().frames);
  const std::vector<telemetry::Ack> acks = take_acks();
  LONGS_EQUAL(2, acks.size());
  LONGS_EQUAL(static_cast<int>(Reason::kBadPacket), acks[0].reason);
  check_ack(acks[1], AckOutcome::kAccepted, Reason::kNone, 0x01, 3);
}

// --- Stop ---------------------------------------------------------------------------------

TEST(CommandIngest, StopAbortsTheStepAtOnceAndIsCompletedWithoutQueueing) {
  // GIVEN a forward step under way
  CHECK(g_motion.start(motion::StepKind::kForward));
  g_motion.run(g_tick++);
  g_motion.run(g_tick++);
  CHECK(g_motion.busy());
  CHECK(g_wheels.drive(hal::Side::kLeft) == hal::Drive::kForward);
  const std::uint32_t aborted_before = g_motion.stats().aborted;
  // WHEN a stop arrives and the ingest runs, then the step executor (the schedule's order)
  send(valid_command(Function::kStop, 3), 50);
  g_ingest.run(g_tick);
  g_motion.run(g_tick++);
  // THEN both sides are off in that tick
  CHECK(g_wheels.drive(hal::Side::kLeft) == hal::Drive::kOff);
  CHECK(g_wheels.drive(hal::Side::kRight) == hal::Drive::kOff);
  // AND once the wheels have settled the step ends as aborted, never as done
  for (std::uint32_t n = 0; n <= config::kStepSettleTicks && g_motion.busy(); ++n) {
    g_motion.run(g_tick++);
  }
  CHECK_FALSE(g_motion.busy());
  LONGS_EQUAL(aborted_before + 1U, g_motion.stats().aborted);
  CHECK(g_motion.last_step().outcome == motion::StepOutcome::kAborted);
  // AND the stop was accepted and completed, not queued, and latched once for the dispatcher
  const std::vector<telemetry::Ack> acks = take_acks();
  LONGS_EQUAL(2, acks.size());
  check_ack(acks[0], AckOutcome::kAccepted, Reason::kNone, 0x07, 50);
  check_ack(acks[1], AckOutcome::kCompleted, Reason::kNone, 0x07, 50);
  LONGS_EQUAL(0, g_queue.size());
  LONGS_EQUAL(1, g_ingest.stats().stops);
  LONGS_EQUAL(1, events_of(kEventStop));
  CHECK(g_ingest.take_stop());
  CHECK_FALSE(g_ingest.take_stop());
}

TEST(CommandIngest, ARejectedStopDoesNotStopTheStep) {
  CHECK(g_motion.start(motion::StepKind::kTurnLeft));
  g_motion.run(g_tick++);
  g_link.put(frame_of(encode(valid_command(Function::kStop, 3), 51, other_key())));
  g_ingest.run(g_tick);
  g_motion.run(g_tick++);
  CHECK(g_motion.busy());
  CHECK_FALSE(g_ingest.take_stop());
  LONGS_EQUAL(0, g_ingest.stats().stops);
  LONGS_EQUAL(static_cast<int>(Reason::kBadMac), take_ack().reason);
}

// --- Mode checks --------------------------------------------------------------------------

TEST(CommandIngest, ModeCheckWhileIdle) {
  CHECK(g_sequencer.finished());
  CHECK(mode_check(valid_command(Function::kSetPose, 1), g_sequencer, g_guidance) == Reason::kNone);
  Command mode = valid_command(Function::kSetMode, 1);
  mode.mode = static_cast<std::uint8_t>(guidance::Mode::kReactive);
  CHECK(mode_check(mode, g_sequencer, g_guidance) == Reason::kNone);
  mode.mode = static_cast<std::uint8_t>(guidance::Mode::kIdle);
  CHECK(mode_check(mode, g_sequencer, g_guidance) == Reason::kNone);
  // go-to-goal needs a goal
  mode.mode = static_cast<std::uint8_t>(guidance::Mode::kGoToGoal);
  CHECK_FALSE(g_planner.has_goal());
  CHECK(mode_check(mode, g_sequencer, g_guidance) == Reason::kWrongMode);
  CHECK(g_guidance.set_goal(3.0, 4.0));
  CHECK(mode_check(mode, g_sequencer, g_guidance) == Reason::kNone);
}

TEST(CommandIngest, ModeCheckWhileAMissionRuns) {
  start_mission();
  CHECK(mode_check(valid_command(Function::kSetPose, 1), g_sequencer, g_guidance) ==
        Reason::kWrongMode);
  Command mode = valid_command(Function::kSetMode, 1);
  for (guidance::Mode m : {guidance::Mode::kReactive, guidance::Mode::kGoToGoal}) {
    mode.mode = static_cast<std::uint8_t>(m);
    CHECK(mode_check(mode, g_sequencer, g_guidance) == Reason::kWrongMode);
  }
  mode.mode = static_cast<std::uint8_t>(guidance::Mode::kIdle);
  CHECK(mode_check(mode, g_sequencer, g_guidance) == Reason::kNone);
  // Safe mode is not on: there is none to clear.
  CHECK(mode_check(valid_command(Function::kClearSafeMode, 1), g_sequencer, g_guidance) ==
        Reason::kWrongMode);
  // The other functions do not depend on the mode.
  for (Function f : kAllFunctions) {
    if (f != Function::kSetPose && f != Function::kSetMode && f != Function::kClearSafeMode) {
      CHECK_TEXT(mode_check(valid_command(f, 1), g_sequencer, g_guidance) == Reason::kNone,
                 function_name(f));
    }
  }
}

TEST(CommandIngest, SetPoseWhileAMissionRunsIsRejectedAsWrongMode) {
  // GIVEN a mission under way
  start_mission();
  // WHEN set_pose arrives
  send(valid_command(Function::kSetPose, 4), 60);
  ingest();
  // THEN it is rejected for the mode, with its key id and number, and not queued
  const telemetry::Ack ack = take_ack();
  check_ack(ack, AckOutcome::kRejected, Reason::kWrongMode, 0x0C, 60);
  LONGS_EQUAL(kKeyId, ack.key_id);
  LONGS_EQUAL(4, ack.auth_sequence);
  LONGS_EQUAL(0, g_queue.size());
  LONGS_EQUAL(1, g_ingest.stats().rejected_by[static_cast<std::size_t>(Reason::kWrongMode)]);
  LONGS_EQUAL(static_cast<int>(Reason::kWrongMode), newest(kEventCommandRejected).arg0);
}

TEST(CommandIngest, GoToGoalWithoutAGoalIsRejectedAsWrongMode) {
  Command mode = valid_command(Function::kSetMode, 4);
  mode.mode = static_cast<std::uint8_t>(guidance::Mode::kGoToGoal);
  send(mode, 61);
  ingest();
  check_ack(take_ack(), AckOutcome::kRejected, Reason::kWrongMode, 0x06, 61);
  LONGS_EQUAL(0, g_queue.size());
}

TEST(CommandIngest, BehindAQueuedCommandTheModeIsCheckedWhenItExecutes) {
  // GIVEN a set_goal queued and not yet executed
  Command goal = valid_command(Function::kSetGoal, 1);
  send(goal, 70);
  ingest();
  CHECK_FALSE(g_planner.has_goal());
  // WHEN go-to-goal arrives behind it
  Command mode = valid_command(Function::kSetMode, 2);
  mode.mode = static_cast<std::uint8_t>(guidance::Mode::kGoToGoal);
  send(mode, 71);
  ingest();
  // THEN it is accepted and queued: the goal ahead of it may make it valid
  const std::vector<telemetry::Ack> acks = take_acks();
  LONGS_EQUAL(2, acks.size());
  check_ack(acks[1], AckOutcome::kAccepted, Reason::kNone, 0x06, 71);
  LONGS_EQUAL(2, g_queue.size());
}

// --- Connections and the queue ----------------------------------------------------------------

TEST(CommandIngest, ConnectRefusesAMissingPortAndAnUnconnectedIngestDoesNothing) {
  IngestPorts p = ingest_ports();
  p.motion = nullptr;
  CommandIngest other;
  CHECK_FALSE(other.connect(p));
  send(valid_command(Function::kNoOp, 1));
  other.run(0);
  const Packet packet = encode(valid_command(Function::kNoOp, 1));
  other.handle_packet(packet.bytes, packet.size);
  LONGS_EQUAL(0, other.stats().bytes);
  LONGS_EQUAL(0, g_queue.size());
  LONGS_EQUAL(0, take_acks().size());
}

TEST(CommandIngest, ConnectStartsAfreshAndEmptiesTheQueue) {
  send(valid_command(Function::kNoOp, 30));
  ingest();
  CHECK(g_queue.size() == 1U);
  CHECK(g_ingest.connect(ingest_ports()));
  LONGS_EQUAL(0, g_queue.size());
  LONGS_EQUAL(0, g_ingest.stats().accepted);
  CHECK(g_ingest.replay().check(kKeyId, 30) == auth::ReplayStatus::kFresh);
}

TEST(CommandIngest, CommandQueueIsFirstInFirstOutAcrossItsWrap) {
  CommandQueue queue;
  Command c{};
  CHECK_FALSE(queue.pop(&c));
  std::uint32_t pushed = 0;
  std::uint32_t popped = 0;
  // Three pushes and two pops per round walk the ring round several times.
  for (int round = 0; round < 3 * static_cast<int>(config::kCommandQueueCapacity); ++round) {
    for (int k = 0; k < 3 && queue.size() < config::kCommandQueueCapacity; ++k) {
      CHECK(queue.push(valid_command(Function::kNoOp, ++pushed)));
    }
    for (int k = 0; k < 2 && queue.pop(&c); ++k) {
      LONGS_EQUAL(++popped, c.auth_sequence);
    }
    LONGS_EQUAL(pushed - popped, queue.size());
  }
  while (queue.pop(&c)) {
    LONGS_EQUAL(++popped, c.auth_sequence);
  }
  LONGS_EQUAL(pushed, popped);
  LONGS_EQUAL(0, queue.size());
}

TEST(CommandIngest, SafeModeRefusesAMissionUntilClearSafeModeIsAllowed) {
  // GIVEN safe mode, idle
  g_health.enter_safe_mode(health::Fault::kMotorFault, 0);
  CHECK(g_sequencer.safe_mode());
  Command go = valid_command(Function::kSetMode, 1);
  go.mode = static_cast<std::uint8_t>(guidance::Mode::kReactive);
  // THEN no mission may start, and clearing it is allowed
  CHECK(mode_check(go, g_sequencer, g_guidance) == Reason::kWrongMode);
  CHECK_FALSE(g_sequencer.start(navigation::Mode::kReactive, 5));
  CHECK(mode_check(valid_command(Function::kClearSafeMode, 1), g_sequencer, g_guidance) ==
        Reason::kNone);
  // WHEN it is cleared THEN a mission starts again
  CHECK(g_sequencer.clear_safe_mode());
  CHECK(mode_check(go, g_sequencer, g_guidance) == Reason::kNone);
  CHECK(g_sequencer.start(navigation::Mode::kReactive, 5));
}

TEST(CommandIngest, ALinkSilentBeyondItsBoundDuringAMissionEntersSafeMode) {
  // GIVEN a command accepted at tick 100 and a mission under way
  send(valid_command(Function::kNoOp, 1));
  g_ingest.run(100);
  LONGS_EQUAL(1, g_ingest.stats().accepted);
  start_mission();
  // WHEN the link stays silent up to the bound THEN nothing happens
  g_ingest.run(100 + config::kLinkSilenceBoundTicks);
  CHECK_FALSE(g_health.safe_mode());
  // WHEN one tick more passes THEN safe mode, for link silence, reported once
  g_ingest.run(101 + config::kLinkSilenceBoundTicks);
  CHECK(g_health.safe_mode());
  CHECK(g_health.safe_mode_reason() == health::Fault::kLinkSilent);
  g_ingest.run(102 + config::kLinkSilenceBoundTicks);
  LONGS_EQUAL(1, g_health.stats().detected[static_cast<int>(health::Fault::kLinkSilent)]);
}

TEST(CommandIngest, ALinkNeverHeardIsNotWatched) {
  // The board's own boot mission, before any ground has spoken, is not a lost link.
  start_mission();
  g_ingest.run(10 * config::kLinkSilenceBoundTicks);
  CHECK_FALSE(g_health.safe_mode());
}

TEST(CommandIngest, ALinkSilentWhileIdleEntersSafeModeToo) {
  // No mission to stop, but a rover nobody hears from waits in safe mode for the ground.
  send(valid_command(Function::kNoOp, 1));
  g_ingest.run(1);
  LONGS_EQUAL(1, g_ingest.stats().accepted);
  CHECK(g_sequencer.finished());
  g_ingest.run(1 + config::kLinkSilenceBoundTicks);
  CHECK_FALSE(g_health.safe_mode());
  g_ingest.run(2 + config::kLinkSilenceBoundTicks);
  CHECK(g_health.safe_mode());
  CHECK(g_health.safe_mode_reason() == health::Fault::kLinkSilent);
}
