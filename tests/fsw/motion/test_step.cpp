// Motion steps: section 5.2.3's step choice and the bang-bang executor on a simulated drive train.
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "fsw/config/motion_config.hpp"
#include "fsw/events/events.hpp"
#include "fsw/geometry/pose2.hpp"
#include "fsw/motion/step.hpp"

using namespace rovernav;
using namespace rovernav::motion;

namespace {

constexpr double kDeg = geometry::kPi / 180.0;

// Motors and encoders of a simulated rover: between two encoder reads every wheel of a powered
// side turns `counts_per_read` counts (times its own factor: slip, a broken encoder).
class FakeDriveTrain final : public hal::MotorDrive, public hal::WheelEncoders {
 public:
  hal::Status set(hal::Side side, hal::Drive drive) override {
    ++commands;
    drive_[static_cast<int>(side)] = drive;
    return fail_set ? hal::Status::kFault : hal::Status::kOk;
  }
  hal::Status read(hal::EncoderSample* sample) override {
    ++reads;
    for (std::size_t w = 0; w < hal::kWheelCount; ++w) {
      const hal::Drive d = drive_[w < hal::kWheelsPerSide ? 0 : 1];
      const int sign = (d == hal::Drive::kForward) ? 1 : (d == hal::Drive::kReverse ? -1 : 0);
      counts_[w] += static_cast<std::int32_t>(sign * counts_per_read * factor[w]);
    }
    sample->counts = counts_;
    const bool fail = (fail_read_after >= 0 && reads > fail_read_after) || reads == fail_read_only;
    return fail ? hal::Status::kTimeout : hal::Status::kOk;
  }
  hal::Drive drive(hal::Side side) const { return drive_[static_cast<int>(side)]; }

  double counts_per_read = 10.0;
  double factor[hal::kWheelCount] = {1, 1, 1, 1, 1, 1};
  bool fail_set = false;
  int fail_read_after = -1;
  int fail_read_only = -1;  // this read alone fails
  int reads = 0;
  int commands = 0;

 private:
  hal::Drive drive_[2] = {hal::Drive::kOff, hal::Drive::kOff};
  std::array<std::int32_t, hal::kWheelCount> counts_{};
};

// Runs the executor from tick `first` until it is idle or `max_ticks` ticks have passed.
std::uint32_t run_until_idle(StepExecutor& exec, std::uint32_t first, std::uint32_t max_ticks) {
  std::uint32_t tick = first;
  for (std::uint32_t n = 0; n < max_ticks && exec.busy(); ++n, ++tick) {
    exec.run(tick);
  }
  return tick;
}

}  // namespace

TEST_GROUP(StepChoice){};

TEST(StepChoice, TurnsTowardTheStreamlineWhenOffByMoreThanFiveDegrees) {
  // GIVEN the rover facing +X  WHEN the streamline is 6 degrees left / right  THEN it turns to it
  CHECK(choose_step(0.0, 6.0 * kDeg, true) == StepKind::kTurnLeft);
  CHECK(choose_step(0.0, -6.0 * kDeg, true) == StepKind::kTurnRight);
  CHECK(choose_step(0.0, 170.0 * kDeg, true) == StepKind::kTurnLeft);
  // WHEN it is within 5 degrees  THEN it drives forward
  CHECK(choose_step(0.0, 4.9 * kDeg, true) == StepKind::kForward);
  CHECK(choose_step(0.0, -4.9 * kDeg, true) == StepKind::kForward);
}

TEST(StepChoice, WrapsTheHeadingError) {
  // GIVEN a heading of 179 deg and a streamline at -179 deg  THEN the error is 2 deg: forward
  CHECK(choose_step(179.0 * kDeg, -179.0 * kDeg, true) == StepKind::kForward);
  // AND -178 deg from 178 deg is 4 deg to the left; -170 deg is 12 deg to the left
  CHECK(choose_step(178.0 * kDeg, -170.0 * kDeg, true) == StepKind::kTurnLeft);
  CHECK(choose_step(-170.0 * kDeg, 178.0 * kDeg, true) == StepKind::kTurnRight);
}

TEST(StepChoice, RefusesABlockedForwardStep) {
  // GIVEN an aligned rover whose forward step the guard reports unsafe  THEN it turns instead
  CHECK(choose_step(0.0, 2.0 * kDeg, false) == StepKind::kTurnLeft);
  CHECK(choose_step(0.0, -2.0 * kDeg, false) == StepKind::kTurnRight);
  CHECK(choose_step(0.0, 0.0, false) == StepKind::kTurnLeft);
}

TEST(StepChoice, NamesSteps) {
  STRCMP_EQUAL("turn_left", step_name(StepKind::kTurnLeft));
  STRCMP_EQUAL("turn_right", step_name(StepKind::kTurnRight));
  STRCMP_EQUAL("forward", step_name(StepKind::kForward));
  STRCMP_EQUAL("none", step_name(StepKind::kNone));
}

TEST_GROUP(StepExecutor) {
  FakeDriveTrain rover;
  StepExecutor exec;
  void setup() override {
    events::log().clear();
    CHECK(exec.configure(default_motion_config(&rover, &rover)));
  }
};

TEST(StepExecutor, EncoderTargetsOfTheNominalSteps) {
  // GIVEN R = 0.065 m, B = 0.20 m, 2048 counts per turn
  // THEN a 20 cm drive is 0.2 / 0.065 = 3.0769 rad of wheel = 1002.9 -> 1003 counts per wheel
  const WheelTargets fwd = exec.targets(StepKind::kForward);
  LONGS_EQUAL(1003, fwd.counts);
  CHECK(fwd.left == hal::Drive::kForward && fwd.right == hal::Drive::kForward);
  // AND a 10 degree turn in place is B theta / R = 0.53703 rad = 175.04 -> 175 counts per side
  const WheelTargets left = exec.targets(StepKind::kTurnLeft);
  LONGS_EQUAL(175, left.counts);
  CHECK(left.left == hal::Drive::kReverse && left.right == hal::Drive::kForward);
  const WheelTargets right = exec.targets(StepKind::kTurnRight);
  LONGS_EQUAL(175, right.counts);
  CHECK(right.left == hal::Drive::kForward && right.right == hal::Drive::kReverse);
}

TEST(StepExecutor, ForwardStepRunsBothSidesUntilTheEncodersReportTheTarget) {
  // GIVEN wheels that turn 10 counts per tick
  CHECK(exec.start(StepKind::kForward));
  CHECK(exec.busy());
  // WHEN the first tick runs  THEN both sides are switched forward
  exec.run(100);
  CHECK(rover.drive(hal::Side::kLeft) == hal::Drive::kForward);
  CHECK(rover.drive(hal::Side::kRight) == hal::Drive::kForward);
  // WHEN it runs until idle
  run_until_idle(exec, 101, 2000);
  // THEN it ended done, motors off, after ceil(1003 / 10) = 101 driving ticks + 2 settle ticks
  CHECK_FALSE(exec.busy());
  CHECK(rover.drive(hal::Side::kLeft) == hal::Drive::kOff);
  CHECK(rover.drive(hal::Side::kRight) == hal::Drive::kOff);
  const StepRecord r = exec.last_step();
  CHECK(r.outcome == StepOutcome::kDone);
  CHECK(r.kind == StepKind::kForward);
  LONGS_EQUAL(103, r.ticks);
  LONGS_EQUAL(1010, r.delta_counts[0]);
  LONGS_EQUAL(1010, r.delta_counts[5]);
  // AND the measured wheel rotation is what the encoders saw: 1010 counts = 3.0987 rad
  DOUBLES_EQUAL(1010.0 * 2.0 * geometry::kPi / 2048.0, r.left_wheel_rad, 1e-12);
  DOUBLES_EQUAL(1010.0 * 2.0 * geometry::kPi / 2048.0, r.right_wheel_rad, 1e-12);
  LONGS_EQUAL(1, exec.stats().done);
  LONGS_EQUAL(0, static_cast<long>(events::log().size()));
}

TEST(StepExecutor, LeftTurnReversesTheLeftSide) {
  CHECK(exec.start(StepKind::kTurnLeft));
  exec.run(0);
  CHECK(rover.drive(hal::Side::kLeft) == hal::Drive::kReverse);
  CHECK(rover.drive(hal::Side::kRight) == hal::Drive::kForward);
  run_until_idle(exec, 1, 1000);
  const StepRecord r = exec.last_step();
  CHECK(r.outcome == StepOutcome::kDone);
  // 175 counts at 10 per tick: 18 ticks; the left wheels ran backwards
  LONGS_EQUAL(-180, r.delta_counts[1]);
  LONGS_EQUAL(180, r.delta_counts[4]);
  CHECK(r.left_wheel_rad < 0.0);
  CHECK(r.right_wheel_rad > 0.0);
}

TEST(StepExecutor, EachSideStopsOnItsOwnCount) {
  // GIVEN a right side that turns half as fast
  rover.factor[3] = rover.factor[4] = rover.factor[5] = 0.5;
  CHECK(exec.start(StepKind::kForward));
  std::uint32_t tick = 0;
  exec.run(tick++);
  // WHEN the left side has reached 1003 counts (after 101 ticks)
  for (; tick <= 101; ++tick) {
    exec.run(tick);
  }
  // THEN the left side is off while the right one still drives
  CHECK(rover.drive(hal::Side::kLeft) == hal::Drive::kOff);
  CHECK(rover.drive(hal::Side::kRight) == hal::Drive::kForward);
  run_until_idle(exec, tick, 2000);
  CHECK(exec.last_step().outcome == StepOutcome::kDone);
  CHECK(exec.last_step().delta_counts[3] >= 1003);
}

TEST(StepExecutor, OneBrokenEncoderDoesNotStallTheStep) {
  // GIVEN the middle left wheel's encoder stuck at zero  THEN the median of three still ends it
  rover.factor[1] = 0.0;
  CHECK(exec.start(StepKind::kForward));
  run_until_idle(exec, 0, 2000);
  CHECK(exec.last_step().outcome == StepOutcome::kDone);
}

TEST(StepExecutor, AStepThatOutlastsItsBoundStallsAndStopsTheMotors) {
  // GIVEN wheels that do not turn (the rover is stuck)
  rover.counts_per_read = 0.0;
  CHECK(exec.start(StepKind::kForward));
  // WHEN it runs one tick short of the 1000-tick bound  THEN it is still driving
  std::uint32_t tick = 0;
  for (; tick < 1000; ++tick) {
    exec.run(tick);
  }
  CHECK(exec.busy());
  CHECK(rover.drive(hal::Side::kLeft) == hal::Drive::kForward);
  // WHEN the bound is reached  THEN the motors are off, the outcome is a stall, one event
  exec.run(tick);
  CHECK_FALSE(exec.busy());
  CHECK(rover.drive(hal::Side::kLeft) == hal::Drive::kOff);
  CHECK(rover.drive(hal::Side::kRight) == hal::Drive::kOff);
  CHECK(exec.last_step().outcome == StepOutcome::kStalled);
  LONGS_EQUAL(1000, exec.last_step().ticks);
  LONGS_EQUAL(1, static_cast<long>(events::log().count_of(kEventStepStalled)));
  LONGS_EQUAL(static_cast<long>(StepKind::kForward), events::log().at(0).arg0);
  LONGS_EQUAL(1, exec.stats().stalled);
}

TEST(StepExecutor, TurnsHaveTheirOwnBound) {
  rover.counts_per_read = 0.0;
  CHECK(exec.start(StepKind::kTurnRight));
  const std::uint32_t end = run_until_idle(exec, 7, 5000);
  // started at tick 7, stalled at tick 7 + 500
  LONGS_EQUAL(7 + 500 + 1, end);
  CHECK(exec.last_step().outcome == StepOutcome::kStalled);
  LONGS_EQUAL(500, exec.last_step().ticks);
}

TEST(StepExecutor, BoundSurvivesTickWrapAround) {
  rover.counts_per_read = 0.0;
  CHECK(exec.start(StepKind::kTurnLeft));
  run_until_idle(exec, UINT32_MAX - 10U, 5000);
  CHECK(exec.last_step().outcome == StepOutcome::kStalled);
  LONGS_EQUAL(500, exec.last_step().ticks);
}

TEST(StepExecutor, RejectsASecondStepWhileBusyAndAnEmptyStep) {
  CHECK_FALSE(exec.start(StepKind::kNone));
  CHECK(exec.start(StepKind::kForward));
  CHECK_FALSE(exec.start(StepKind::kTurnLeft));
  LONGS_EQUAL(2, exec.stats().rejected);
  run_until_idle(exec, 0, 2000);
  CHECK(exec.start(StepKind::kTurnLeft));
}

TEST(StepExecutor, EncoderFaultStopsTheMotors) {
  rover.fail_read_after = 5;
  CHECK(exec.start(StepKind::kForward));
  run_until_idle(exec, 0, 2000);
  CHECK(exec.last_step().outcome == StepOutcome::kEncoderFault);
  CHECK(rover.drive(hal::Side::kLeft) == hal::Drive::kOff);
  CHECK(rover.drive(hal::Side::kRight) == hal::Drive::kOff);
  LONGS_EQUAL(1, static_cast<long>(events::log().count_of(kEventEncoderFault)));
}

TEST(StepExecutor, MotorFaultEndsTheStep) {
  rover.fail_set = true;
  CHECK(exec.start(StepKind::kForward));
  run_until_idle(exec, 0, 10);
  CHECK(exec.last_step().outcome == StepOutcome::kMotorFault);
  CHECK(events::log().count_of(kEventMotorFault) >= 1U);
}

TEST(StepExecutor, AbortStopsTheMotorsAndMeasuresThePartMade) {
  CHECK(exec.start(StepKind::kForward));
  exec.run(0);
  exec.run(1);
  exec.abort();
  exec.run(2);
  // Off in the tick of the abort; the step ends once the wheels have settled.
  CHECK(rover.drive(hal::Side::kLeft) == hal::Drive::kOff);
  CHECK(rover.drive(hal::Side::kRight) == hal::Drive::kOff);
  run_until_idle(exec, 3, 100);
  CHECK(exec.last_step().outcome == StepOutcome::kAborted);
  // The wheels turned before the abort: the filter gets that rotation, less than a whole step.
  const StepRecord aborted = exec.last_step();
  CHECK(aborted.left_wheel_rad > 0.0);
  CHECK(aborted.right_wheel_rad > 0.0);
  CHECK(aborted.left_wheel_rad <
        exec.targets(StepKind::kForward).counts * 2.0 * 3.14159265 /
            static_cast<double>(default_motion_config(&rover, &rover).counts_per_rev));
}

TEST(StepExecutor, AbortBeforeTheStepBeginsEndsItWithNoRotation) {
  CHECK(exec.start(StepKind::kForward));
  exec.abort();
  exec.run(0);
  CHECK_FALSE(exec.busy());
  CHECK(exec.last_step().outcome == StepOutcome::kAborted);
  DOUBLES_EQUAL(0.0, exec.last_step().left_wheel_rad, 0.0);
}

TEST(StepExecutor, RejectsBadConfigurations) {
  StepExecutor other;
  MotionConfig c = default_motion_config(&rover, &rover);
  c.motors = nullptr;
  CHECK_FALSE(other.configure(c));
  c = default_motion_config(&rover, &rover);
  c.wheel_radius_m = 0.0;
  CHECK_FALSE(other.configure(c));
  c = default_motion_config(&rover, &rover);
  c.forward_timeout_ticks = 0;
  CHECK_FALSE(other.configure(c));
  c = default_motion_config(&rover, &rover);
  c.counts_per_rev = 0;
  CHECK_FALSE(other.configure(c));
}

TEST(StepExecutor, AnEncoderThatFailsOnceIsMeasuredWholeByTheSettleReading) {
  // GIVEN the 6th read fails and the encoders answer again
  rover.fail_read_only = 6;
  CHECK(exec.start(StepKind::kForward));
  run_until_idle(exec, 0, 2000);
  // THEN the step ends on the fault, motors off, with every count measured: nothing unknown
  const StepRecord r = exec.last_step();
  CHECK(r.outcome == StepOutcome::kEncoderFault);
  CHECK(rover.drive(hal::Side::kLeft) == hal::Drive::kOff);
  DOUBLES_EQUAL(0.0, r.left_wheel_sd_rad, 0.0);
  DOUBLES_EQUAL(0.0, r.right_wheel_sd_rad, 0.0);
  DOUBLES_EQUAL(r.delta_counts[0] * 2.0 * geometry::kPi / 2048.0, r.left_wheel_rad, 1e-12);
}

TEST(StepExecutor, AnEncoderThatStaysSilentLeavesTheRestOfTheStepUnknownAtTopSpeed) {
  // GIVEN reads fail from the 6th on
  rover.fail_read_after = 5;
  CHECK(exec.start(StepKind::kForward));
  run_until_idle(exec, 0, 2000);
  // THEN the rotation since the last good reading is taken as half what the top speed allows in
  // that time, with that half as its deviation: the 4 good reads while driving gave 40 counts
  const StepRecord r = exec.last_step();
  CHECK(r.outcome == StepOutcome::kEncoderFault);
  const double measured_rad = 40.0 * 2.0 * geometry::kPi / 2048.0;
  const double unknown_rad = 3.0 * config::kMaxWheelRadPerTick;  // 1 drive + 2 settle ticks
  DOUBLES_EQUAL(0.5 * unknown_rad, r.left_wheel_sd_rad, 1e-12);
  DOUBLES_EQUAL(0.5 * unknown_rad, r.right_wheel_sd_rad, 1e-12);
  DOUBLES_EQUAL(measured_rad + 0.5 * unknown_rad, r.left_wheel_rad, 1e-12);
}

TEST(StepExecutor, ASideThatCountsNothingWhileTheOtherTurnsIsStuck) {
  // GIVEN the left side's three encoders stuck during a left turn
  rover.factor[0] = rover.factor[1] = rover.factor[2] = 0.0;
  CHECK(exec.start(StepKind::kTurnLeft));
  run_until_idle(exec, 0, 2000);
  // THEN the step ends stuck once the right side has turned the evidence counts, motors off
  const StepRecord r = exec.last_step();
  CHECK(r.outcome == StepOutcome::kEncoderStuck);
  CHECK(rover.drive(hal::Side::kLeft) == hal::Drive::kOff);
  CHECK(rover.drive(hal::Side::kRight) == hal::Drive::kOff);
  CHECK(r.delta_counts[3] >= config::kStuckEncoderEvidenceCounts);
  CHECK(r.delta_counts[3] < exec.targets(StepKind::kTurnLeft).counts);
  LONGS_EQUAL(1, static_cast<long>(events::log().count_of(kEventEncoderStuck)));
  // AND the stuck side turned backwards between not at all and as far as the right side did
  DOUBLES_EQUAL(-0.5 * r.right_wheel_rad, r.left_wheel_rad, 1e-12);
  DOUBLES_EQUAL(0.5 * r.right_wheel_rad, r.left_wheel_sd_rad, 1e-12);
  DOUBLES_EQUAL(0.0, r.right_wheel_sd_rad, 0.0);
  LONGS_EQUAL(1, exec.stats().encoders_stuck);
}
