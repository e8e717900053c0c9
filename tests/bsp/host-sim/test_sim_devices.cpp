#include <algorithm>
#include <array>
#include <memory>
#include <vector>

#include "host_sim/sim_devices.hpp"

// CppUTest last: its leak detector redefines operator new for what follows.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::hostsim;

namespace {

// Built before the tests run (the leak detector would count it otherwise).
const std::shared_ptr<const sim::StereoRig> kRig =
    std::make_shared<const sim::StereoRig>(sim::StereoRigConfig::nominal());

sim::SimConfig sim_config() {
  sim::SimConfig c;
  c.world.keep_clear.push_back(sim::KeepClear{2.0, 2.25, 0.8});
  c.rover.start = geometry::Pose2{2.0, 2.25, 0.0};
  return c;
}

std::array<std::uint8_t, hal::kFrameBytes> left_buffer;
std::array<std::uint8_t, hal::kFrameBytes> right_buffer;

}  // namespace

TEST_GROUP(HostSimDevices) {
  std::unique_ptr<sim::Simulator> sim;
  void setup() override {
    sim = std::make_unique<sim::Simulator>(sim_config(), kRig);
  }
  void teardown() override {
    sim.reset();
  }
};

TEST(HostSimDevices, GrabberDeliversTheSimulatorsRenderingWithIncrementingIds) {
  // GIVEN a grabber on a simulator and a second, identical simulator as reference
  SimFrameGrabber grabber(sim.get());
  sim::Simulator reference(sim_config(), kRig);
  std::vector<std::uint8_t> ref_left(hal::kFrameBytes), ref_right(hal::kFrameBytes);
  hal::FrameInfo info{};
  for (std::uint32_t k = 0; k < 2; ++k) {
    // WHEN a pair is acquired
    CHECK(grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes, &info) ==
          hal::Status::kOk);
    reference.render_pair(ref_left.data(), ref_right.data());
    // THEN it is the rendering from the true pose, with the flight format and the next id
    LONGS_EQUAL(k, info.frame_id);
    LONGS_EQUAL(hal::kFrameWidthPx, info.width_px);
    LONGS_EQUAL(hal::kFrameHeightPx, info.height_px);
    CHECK(std::equal(ref_left.begin(), ref_left.end(), left_buffer.begin()));
    CHECK(std::equal(ref_right.begin(), ref_right.end(), right_buffer.begin()));
  }
  CHECK(left_buffer != right_buffer);
}

TEST(HostSimDevices, GrabberInjectsTimeoutsAndBadFrames) {
  SimFrameGrabber grabber(sim.get());
  hal::FrameInfo info{};
  left_buffer.fill(0x5A);
  // GIVEN one injected timeout and one bad frame
  grabber.inject_timeouts(1);
  grabber.inject_bad_frames(1);
  // THEN the first acquisition times out and leaves the buffers alone (no exposure)
  CHECK(grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes, &info) ==
        hal::Status::kTimeout);
  LONGS_EQUAL(0x5A, left_buffer[1000]);
  LONGS_EQUAL(0, grabber.frames());
  // AND the second is a bad frame that still used up an id
  CHECK(grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes, &info) ==
        hal::Status::kBadFrame);
  LONGS_EQUAL(0, info.frame_id);
  // AND then frames are good again
  CHECK(grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes, &info) ==
        hal::Status::kOk);
  LONGS_EQUAL(1, info.frame_id);
  LONGS_EQUAL(3, grabber.attempts());
}

TEST(HostSimDevices, GrabberFaultRatesAreSeededAndRoughlyAsAsked) {
  SimFrameGrabber grabber(sim.get());
  grabber.set_fault_rates(0.5, 0.5, 11);  // every acquisition fails: half timeouts, half bad
  hal::FrameInfo info{};
  int timeouts = 0;
  for (int k = 0; k < 40; ++k) {
    const hal::Status s =
        grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes, &info);
    CHECK(s == hal::Status::kTimeout || s == hal::Status::kBadFrame);
    timeouts += s == hal::Status::kTimeout;
  }
  CHECK(timeouts > 10 && timeouts < 30);
  LONGS_EQUAL(0, sim->frames_rendered());  // nothing was rendered for failed acquisitions
}

TEST(HostSimDevices, GrabberRejectsBadBuffers) {
  SimFrameGrabber grabber(sim.get());
  hal::FrameInfo info{};
  CHECK(grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes - 1, &info) ==
        hal::Status::kInvalidArgument);
  CHECK(grabber.acquire(nullptr, right_buffer.data(), hal::kFrameBytes, &info) ==
        hal::Status::kInvalidArgument);
  CHECK(grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes, nullptr) ==
        hal::Status::kInvalidArgument);
}

TEST(HostSimDevices, MotorCommandsMoveTheRoverAndTheEncodersCountIt) {
  SimMotorDrive drive(sim.get());
  SimWheelEncoders encoders(sim.get());
  hal::EncoderSample before{};
  CHECK(encoders.read(&before) == hal::Status::kOk);
  // WHEN both sides are driven forward for one second of simulated time
  CHECK(drive.set(hal::Side::kLeft, hal::Drive::kForward) == hal::Status::kOk);
  CHECK(drive.set(hal::Side::kRight, hal::Drive::kForward) == hal::Status::kOk);
  CHECK(sim->rover().drive(hal::Side::kLeft) == hal::Drive::kForward);
  sim->advance(1.0);
  hal::EncoderSample after{};
  CHECK(encoders.read(&after) == hal::Status::kOk);
  // THEN every wheel turned forward by about 0.1 m / R (within the 1 % wheel speed spread x 4)
  const double expected = 0.1 / config::kWheelRadiusM * config::kEncoderCountsPerRev / 6.283185307;
  for (std::size_t i = 0; i < hal::kWheelCount; ++i) {
    DOUBLES_EQUAL(expected, after.counts[i] - before.counts[i], 0.04 * expected + 1.0);
  }
  CHECK(sim->rover().true_pose().x_m > 2.03);
  LONGS_EQUAL(2, drive.commands());
  // AND a value outside the enums is refused and changes nothing
  CHECK(drive.set(hal::Side::kLeft, static_cast<hal::Drive>(7)) == hal::Status::kInvalidArgument);
  CHECK(drive.set(static_cast<hal::Side>(3), hal::Drive::kOff) == hal::Status::kInvalidArgument);
  CHECK(sim->rover().drive(hal::Side::kLeft) == hal::Drive::kForward);
}

TEST(HostSimDevices, EncodersInjectTimeoutsAndRejectNull) {
  SimWheelEncoders encoders(sim.get());
  hal::EncoderSample sample{};
  encoders.inject_timeouts(2);
  CHECK(encoders.read(&sample) == hal::Status::kTimeout);
  CHECK(encoders.read(&sample) == hal::Status::kTimeout);
  CHECK(encoders.read(&sample) == hal::Status::kOk);
  CHECK(encoders.read(nullptr) == hal::Status::kInvalidArgument);
}

TEST(HostSimDevices, DetachedDevicesAnswerAsAbsentHardwareAndAttachClearsFaults) {
  // GIVEN devices with no simulator (the board's own program, before a trial attaches one)
  SimFrameGrabber grabber;
  SimMotorDrive drive;
  SimWheelEncoders encoders;
  hal::FrameInfo info{};
  hal::EncoderSample sample{};
  // THEN the camera times out, the motors fault, the encoders time out
  CHECK(grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes, &info) ==
        hal::Status::kTimeout);
  CHECK(drive.set(hal::Side::kLeft, hal::Drive::kForward) == hal::Status::kFault);
  CHECK(encoders.read(&sample) == hal::Status::kTimeout);
  // WHEN a simulator is attached, faults injected before it are gone
  grabber.inject_timeouts(3);
  encoders.inject_timeouts(3);
  grabber.attach(sim.get());
  drive.attach(sim.get());
  encoders.attach(sim.get());
  CHECK(grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes, &info) ==
        hal::Status::kOk);
  LONGS_EQUAL(0, info.frame_id);
  CHECK(drive.set(hal::Side::kLeft, hal::Drive::kOff) == hal::Status::kOk);
  CHECK(encoders.read(&sample) == hal::Status::kOk);
  // AND detaching makes them absent again
  grabber.attach(nullptr);
  CHECK(grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes, &info) ==
        hal::Status::kTimeout);
}

TEST(HostSimDevices, GrabberInjectsSaturatedFramesAsGoodOnes) {
  SimFrameGrabber grabber(sim.get());
  hal::FrameInfo info{};
  // GIVEN two injected saturated frames
  grabber.inject_saturated_frames(2);
  for (std::uint32_t k = 0; k < 2; ++k) {
    left_buffer.fill(0x5A);
    right_buffer.fill(0x5A);
    // THEN each acquisition says kOk, uses up an id, and both images are all 255
    CHECK(grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes, &info) ==
          hal::Status::kOk);
    LONGS_EQUAL(k, info.frame_id);
    CHECK(std::all_of(left_buffer.begin(), left_buffer.end(),
                      [](std::uint8_t v) { return v == 255U; }));
    CHECK(std::all_of(right_buffer.begin(), right_buffer.end(),
                      [](std::uint8_t v) { return v == 255U; }));
  }
  LONGS_EQUAL(0, sim->frames_rendered());
  // AND the third is a rendering again (not uniform)
  CHECK(grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes, &info) ==
        hal::Status::kOk);
  LONGS_EQUAL(1, sim->frames_rendered());
  CHECK(std::any_of(left_buffer.begin(), left_buffer.end(),
                    [](std::uint8_t v) { return v != 255U; }));
}

TEST(HostSimDevices, GrabberInjectsBlankFramesAsGoodOnesAndBadFramesStayBad) {
  SimFrameGrabber grabber(sim.get());
  hal::FrameInfo info{};
  left_buffer.fill(0x5A);
  right_buffer.fill(0x5A);
  // GIVEN one blank frame and one bad frame injected
  grabber.inject_blank_frames(1);
  grabber.inject_bad_frames(1);
  // THEN the bad frame comes first, kBadFrame as before
  CHECK(grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes, &info) ==
        hal::Status::kBadFrame);
  left_buffer.fill(0x5A);
  right_buffer.fill(0x5A);
  // AND the blank one is kOk with both images all 0
  CHECK(grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes, &info) ==
        hal::Status::kOk);
  LONGS_EQUAL(1, info.frame_id);
  CHECK(
      std::all_of(left_buffer.begin(), left_buffer.end(), [](std::uint8_t v) { return v == 0U; }));
  CHECK(std::all_of(right_buffer.begin(), right_buffer.end(),
                    [](std::uint8_t v) { return v == 0U; }));
  LONGS_EQUAL(0, sim->frames_rendered());
  LONGS_EQUAL(2, grabber.attempts());
  LONGS_EQUAL(0, grabber.timeouts());
}

TEST(HostSimDevices, GrabberCountsItsTimeouts) {
  SimFrameGrabber grabber(sim.get());
  hal::FrameInfo info{};
  grabber.inject_timeouts(2);
  for (int k = 0; k < 3; ++k) {
    grabber.acquire(left_buffer.data(), right_buffer.data(), hal::kFrameBytes, &info);
  }
  LONGS_EQUAL(3, grabber.attempts());
  LONGS_EQUAL(2, grabber.timeouts());
}

TEST(HostSimDevices, AStuckSideKeepsItsCountsWhileTheWheelsTurn) {
  SimMotorDrive drive(sim.get());
  SimWheelEncoders encoders(sim.get());
  hal::EncoderSample before{};
  CHECK(encoders.read(&before) == hal::Status::kOk);
  CHECK(drive.set(hal::Side::kLeft, hal::Drive::kForward) == hal::Status::kOk);
  CHECK(drive.set(hal::Side::kRight, hal::Drive::kForward) == hal::Status::kOk);
  sim->advance(0.5);
  // GIVEN the right side's encoders stuck for 2 reads, from now
  const hal::EncoderSample at_fault = sim->rover().encoders();
  encoders.inject_stuck_side(hal::Side::kRight, 2);
  sim->advance(0.5);
  hal::EncoderSample a{};
  CHECK(encoders.read(&a) == hal::Status::kOk);
  sim->advance(0.5);
  hal::EncoderSample b{};
  CHECK(encoders.read(&b) == hal::Status::kOk);
  // THEN the right wheels (3..5) read their value when the fault began, the left ones count on
  const hal::EncoderSample truth = sim->rover().encoders();
  for (std::size_t i = 0; i < hal::kWheelsPerSide; ++i) {
    LONGS_EQUAL(at_fault.counts[3 + i], a.counts[3 + i]);
    LONGS_EQUAL(at_fault.counts[3 + i], b.counts[3 + i]);
    LONGS_EQUAL(truth.counts[i], b.counts[i]);
    CHECK(b.counts[i] > at_fault.counts[i] + 100);
  }
  // AND the wheels did turn: the third read has the right side's true counts again
  hal::EncoderSample c{};
  CHECK(encoders.read(&c) == hal::Status::kOk);
  for (std::size_t i = 0; i < hal::kWheelsPerSide; ++i) {
    LONGS_EQUAL(truth.counts[3 + i], c.counts[3 + i]);
    CHECK(c.counts[3 + i] > at_fault.counts[3 + i] + 100);
  }
}

TEST(HostSimDevices, AStuckLeftSideIsWheelsZeroToTwoAndZeroReadsClearsIt) {
  SimMotorDrive drive(sim.get());
  SimWheelEncoders encoders(sim.get());
  CHECK(drive.set(hal::Side::kLeft, hal::Drive::kForward) == hal::Status::kOk);
  encoders.inject_stuck_side(hal::Side::kLeft, 5);
  const hal::EncoderSample at_fault = sim->rover().encoders();
  sim->advance(0.5);
  hal::EncoderSample a{};
  CHECK(encoders.read(&a) == hal::Status::kOk);
  for (std::size_t i = 0; i < hal::kWheelsPerSide; ++i) {
    LONGS_EQUAL(at_fault.counts[i], a.counts[i]);
  }
  CHECK(sim->rover().encoders().counts[0] > at_fault.counts[0] + 100);
  // WHEN the fault is cleared THEN the left counts are the wheels' own again
  encoders.inject_stuck_side(hal::Side::kLeft, 0);
  CHECK(encoders.read(&a) == hal::Status::kOk);
  LONGS_EQUAL(sim->rover().encoders().counts[0], a.counts[0]);
}

TEST(HostSimDevices, InjectedMotorFaultsRefuseEveryCommandAndChangeNothing) {
  SimMotorDrive drive(sim.get());
  CHECK(drive.set(hal::Side::kLeft, hal::Drive::kForward) == hal::Status::kOk);
  // GIVEN two injected motor faults
  drive.inject_faults(2);
  // THEN the next two commands fail, turning off included, and the drive stays as it was
  CHECK(drive.set(hal::Side::kLeft, hal::Drive::kOff) == hal::Status::kFault);
  CHECK(drive.set(hal::Side::kRight, hal::Drive::kForward) == hal::Status::kFault);
  CHECK(sim->rover().drive(hal::Side::kLeft) == hal::Drive::kForward);
  CHECK(sim->rover().drive(hal::Side::kRight) == hal::Drive::kOff);
  LONGS_EQUAL(2, drive.faults());
  LONGS_EQUAL(1, drive.commands());
  // AND an invalid value is still refused as such, without using up a fault
  drive.inject_faults(1);
  CHECK(drive.set(hal::Side::kLeft, static_cast<hal::Drive>(7)) == hal::Status::kInvalidArgument);
  CHECK(drive.set(hal::Side::kLeft, hal::Drive::kOff) == hal::Status::kFault);
  CHECK(drive.set(hal::Side::kLeft, hal::Drive::kOff) == hal::Status::kOk);
  CHECK(sim->rover().drive(hal::Side::kLeft) == hal::Drive::kOff);
}

TEST(HostSimDevices, TheBenchStopsTheMotorsWhateverIsInjected) {
  SimMotorDrive drive(sim.get());
  CHECK(drive.set(hal::Side::kLeft, hal::Drive::kForward) == hal::Status::kOk);
  CHECK(drive.set(hal::Side::kRight, hal::Drive::kReverse) == hal::Status::kOk);
  drive.inject_faults(10);
  CHECK(drive.set(hal::Side::kLeft, hal::Drive::kOff) == hal::Status::kFault);
  drive.stop();
  CHECK(sim->rover().drive(hal::Side::kLeft) == hal::Drive::kOff);
  CHECK(sim->rover().drive(hal::Side::kRight) == hal::Drive::kOff);
  // AND attach clears what is injected
  drive.attach(sim.get());
  CHECK(drive.set(hal::Side::kLeft, hal::Drive::kForward) == hal::Status::kOk);
}
