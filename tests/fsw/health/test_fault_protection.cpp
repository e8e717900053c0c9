// Fault protection: the table's rows, runs that escalate, and safe mode's effects.
#include <cstring>

#include "fsw/config/health_config.hpp"
#include "fsw/events/events.hpp"
#include "fsw/health/fault_protection.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::health;

namespace {

//! A drive train whose wheels turn 10 counts per read while powered.
class Wheels final : public hal::MotorDrive, public hal::WheelEncoders {
 public:
  hal::Status set(hal::Side side, hal::Drive drive) override {
    drive_[static_cast<int>(side)] = drive;
    return hal::Status::kOk;
  }
  hal::Status read(hal::EncoderSample* sample) override {
    for (std::size_t w = 0; w < hal::kWheelCount; ++w) {
      const hal::Drive d = drive_[w < hal::kWheelsPerSide ? 0 : 1];
      counts_[w] += (d == hal::Drive::kForward) ? 10 : (d == hal::Drive::kReverse ? -10 : 0);
    }
    sample->counts = counts_;
    return hal::Status::kOk;
  }
  bool any_on() const { return drive_[0] != hal::Drive::kOff || drive_[1] != hal::Drive::kOff; }

 private:
  hal::Drive drive_[2] = {hal::Drive::kOff, hal::Drive::kOff};
  std::array<std::int32_t, hal::kWheelCount> counts_{};
};

std::size_t count_of(std::uint16_t id, std::int32_t arg0) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < events::log().size(); ++i) {
    n += (events::log().at(i).id == id && events::log().at(i).arg0 == arg0) ? 1U : 0U;
  }
  return n;
}

}  // namespace

TEST_GROUP(FaultProtection) {
  Wheels wheels;
  motion::StepExecutor motion;
  FaultProtection health;
  void setup() override {
    events::log().clear();
    CHECK(motion.configure(motion::default_motion_config(&wheels, &wheels)));
    CHECK(health.connect(&motion));
  }
};

TEST(FaultProtection, TheTableHasOneNamedRowPerFaultInOrder) {
  for (std::uint8_t f = 1; f < static_cast<std::uint8_t>(Fault::kCount); ++f) {
    const FaultEntry& e = fault_entry(static_cast<Fault>(f));
    LONGS_EQUAL(f, static_cast<int>(e.fault));
    CHECK(std::strlen(e.name) > 0U && std::strlen(e.detection) > 0U);
    STRCMP_EQUAL(e.name, fault_name(e.fault));
    CHECK(std::strcmp(response_name(e.response), "?") != 0);
  }
  STRCMP_EQUAL("none", fault_name(Fault::kNone));
  STRCMP_EQUAL("?", fault_name(Fault::kCount));
  // The faults the rover cannot act through go to safe mode at once.
  for (Fault f : {Fault::kMotorFault, Fault::kNonFinite, Fault::kLinkSilent, Fault::kWatchdog}) {
    CHECK(fault_entry(f).response == Response::kSafeMode);
  }
}

TEST(FaultProtection, ARunEscalatesAtItsLengthAndANominalOutcomeEndsIt) {
  // GIVEN camera timeouts one short of the run that escalates
  for (std::uint8_t n = 1; n < config::kCameraFailuresToSafeMode; ++n) {
    CHECK(health.report(Fault::kCameraTimeout, n) == Response::kRetry);
  }
  // WHEN a good frame comes THEN the run starts afresh
  health.clear(Fault::kCameraTimeout);
  LONGS_EQUAL(0, health.run_length(Fault::kCameraTimeout));
  for (std::uint8_t n = 1; n < config::kCameraFailuresToSafeMode; ++n) {
    CHECK(health.report(Fault::kCameraTimeout, n) == Response::kRetry);
  }
  CHECK_FALSE(health.safe_mode());
  // WHEN the run reaches its length THEN safe mode, for that fault
  CHECK(health.report(Fault::kCameraTimeout, 99) == Response::kSafeMode);
  CHECK(health.safe_mode());
  CHECK(health.safe_mode_reason() == Fault::kCameraTimeout);
  LONGS_EQUAL(2 * config::kCameraFailuresToSafeMode - 1,
              health.stats().detected[static_cast<int>(Fault::kCameraTimeout)]);
  // AND every detection was raised, and safe mode once
  LONGS_EQUAL(2 * config::kCameraFailuresToSafeMode - 1,
              count_of(kEventFaultDetected, static_cast<std::int32_t>(Fault::kCameraTimeout)));
  LONGS_EQUAL(1, count_of(kEventSafeModeEntered, static_cast<std::int32_t>(Fault::kCameraTimeout)));
}

TEST(FaultProtection, SafeModeStopsTheMotorsAtOnceAndOnlyLeavingEndsIt) {
  // GIVEN a forward step under way
  CHECK(motion.start(motion::StepKind::kForward));
  std::uint32_t tick = 0;
  for (; tick < 5U; ++tick) {
    motion.run(tick);
  }
  CHECK(wheels.any_on());
  // WHEN a motor fault enters safe mode THEN the next tick switches the motors off
  CHECK(health.report(Fault::kMotorFault, 3) == Response::kSafeMode);
  motion.run(tick++);
  CHECK_FALSE(wheels.any_on());
  for (; motion.busy() && tick < 50U; ++tick) {
    motion.run(tick);
  }
  CHECK(motion.last_step().outcome == motion::StepOutcome::kAborted);
  // AND a second fault does not enter it again
  (void)health.report(Fault::kNonFinite, 4);
  CHECK(health.safe_mode_reason() == Fault::kMotorFault);
  LONGS_EQUAL(1, health.stats().safe_mode_entries);
  // WHEN it is left THEN runs start afresh, and leaving twice is refused
  CHECK(health.leave_safe_mode(5));
  CHECK_FALSE(health.safe_mode());
  CHECK(health.safe_mode_reason() == Fault::kNone);
  LONGS_EQUAL(0, health.run_length(Fault::kMotorFault));
  CHECK_FALSE(health.leave_safe_mode(6));
  LONGS_EQUAL(1, count_of(kEventSafeModeLeft, 0));
}
