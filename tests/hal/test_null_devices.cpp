#include <CppUTest/TestHarness.h>

#include <array>

#include "hal/null/null_devices.hpp"

using namespace rovernav::hal;

TEST_GROUP(NullDevices){};

TEST(NullDevices, FrameGrabberTimesOutAndLeavesBuffersAlone) {
  // GIVEN caller-owned flight-size buffers filled with a pattern
  static std::array<std::uint8_t, kFrameBytes> left;
  static std::array<std::uint8_t, kFrameBytes> right;
  left.fill(0xA5);
  right.fill(0x5A);
  NullFrameGrabber grabber;
  FrameInfo info{};
  // WHEN a pair is acquired  THEN no frame comes and the buffers are untouched
  CHECK(grabber.acquire(left.data(), right.data(), kFrameBytes, &info) == Status::kTimeout);
  LONGS_EQUAL(0xA5, left[kFrameBytes - 1]);
  LONGS_EQUAL(0x5A, right[0]);
  LONGS_EQUAL(1, grabber.attempts());
}

TEST(NullDevices, FrameGrabberRejectsBuffersTooSmall) {
  static std::array<std::uint8_t, kFrameBytes> buffer;
  NullFrameGrabber grabber;
  FrameInfo info{};
  CHECK(grabber.acquire(buffer.data(), buffer.data(), kFrameBytes - 1, &info) ==
        Status::kInvalidArgument);
  CHECK(grabber.acquire(nullptr, buffer.data(), kFrameBytes, &info) == Status::kInvalidArgument);
}

TEST(NullDevices, MotorDriveRemembersTheLastCommandPerSide) {
  NullMotorDrive drive;
  CHECK(drive.last(Side::kLeft) == Drive::kOff);
  CHECK(drive.set(Side::kLeft, Drive::kForward) == Status::kOk);
  CHECK(drive.set(Side::kRight, Drive::kReverse) == Status::kOk);
  CHECK(drive.last(Side::kLeft) == Drive::kForward);
  CHECK(drive.last(Side::kRight) == Drive::kReverse);
  LONGS_EQUAL(2, drive.commands());
}

TEST(NullDevices, EncodersReportStillWheels) {
  NullWheelEncoders encoders;
  EncoderSample sample{};
  sample.counts.fill(123);
  CHECK(encoders.read(&sample) == Status::kOk);
  for (std::int32_t c : sample.counts) {
    LONGS_EQUAL(0, c);
  }
  CHECK(encoders.read(nullptr) == Status::kInvalidArgument);
}

TEST(NullDevices, SerialLinkDiscardsWritesAndReceivesNothing) {
  NullSerialLink link;
  const std::uint8_t out[5] = {1, 2, 3, 4, 5};
  std::uint8_t in[8] = {};
  LONGS_EQUAL(5, link.write(out, sizeof(out)));
  LONGS_EQUAL(0, link.read(in, sizeof(in)));
  LONGS_EQUAL(5, link.bytes_discarded());
}

TEST(NullDevices, StatusNames) {
  STRCMP_EQUAL("ok", status_name(Status::kOk));
  STRCMP_EQUAL("bad_frame", status_name(Status::kBadFrame));
  STRCMP_EQUAL("timeout", status_name(Status::kTimeout));
}
