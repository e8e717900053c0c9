#include <CppUTest/TestHarness.h>

#include <time.h>

#include "hal/loopback/loopback_wheels.hpp"

using namespace rovernav::hal;

namespace {
void sleep_ms(long ms) {
  timespec nap{0, ms * 1'000'000L};
  nanosleep(&nap, nullptr);
}
}  // namespace

TEST_GROUP(LoopbackWheels){};

TEST(LoopbackWheels, CountsOnlyWhileDrivenAndInTheDrivenDirection) {
  // GIVEN wheels counting 10,000 per second
  LoopbackWheels wheels(10'000);
  EncoderSample before{};
  CHECK(wheels.read(&before) == Status::kOk);
  // WHEN the left side drives forward and the right side in reverse for 50 ms, then both stop
  CHECK(wheels.set(Side::kLeft, Drive::kForward) == Status::kOk);
  CHECK(wheels.set(Side::kRight, Drive::kReverse) == Status::kOk);
  sleep_ms(50);
  CHECK(wheels.set(Side::kLeft, Drive::kOff) == Status::kOk);
  CHECK(wheels.set(Side::kRight, Drive::kOff) == Status::kOk);
  EncoderSample stopped{};
  CHECK(wheels.read(&stopped) == Status::kOk);
  sleep_ms(20);
  EncoderSample later{};
  CHECK(wheels.read(&later) == Status::kOk);
  // THEN the left wheels counted up and the right ones down by about 500, and nothing moved after
  CHECK(stopped.counts[0] >= 500 && stopped.counts[0] < 5000);
  CHECK(stopped.counts[3] <= -500 && stopped.counts[3] > -5000);
  LONGS_EQUAL(stopped.counts[0], stopped.counts[2]);
  LONGS_EQUAL(stopped.counts[0], later.counts[0]);
  LONGS_EQUAL(stopped.counts[5], later.counts[5]);
}

TEST(LoopbackWheels, RejectsBadArguments) {
  LoopbackWheels wheels(1000);
  CHECK(wheels.read(nullptr) == Status::kInvalidArgument);
  CHECK(wheels.set(Side::kLeft, static_cast<Drive>(7)) == Status::kInvalidArgument);
}
