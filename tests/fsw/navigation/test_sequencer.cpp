// The sequencer's iteration and its failure paths, against fake devices and fake stages: each
// failure gives its event and its fallback, the filter carries on by dead reckoning, nothing is
// NaN. The estimator, localiser, guidance and step executor are the flight ones.
// The project headers come first: CppUTest's leak-detector macros must not see the standard ones.
#include "fsw/config/health_config.hpp"
#include "fsw/events/events.hpp"
#include "fsw/navigation/sequencer.hpp"

#include <cmath>
#include <cstring>

#include <CppUTest/TestHarness.h>

using namespace rovernav;

namespace {

//! A frame grabber that delivers what the test scripts: kOk, kTimeout or kBadFrame.
class FakeGrabber final : public hal::FrameGrabber {
 public:
  hal::Status acquire(std::uint8_t* left, std::uint8_t* right, std::size_t capacity_bytes,
                      hal::FrameInfo* info) override {
    ++calls;
    if (timeouts > 0U) {
      --timeouts;
      return hal::Status::kTimeout;
    }
    if (status != hal::Status::kOk) {
      return status;
    }
    for (std::size_t i = 0; i < capacity_bytes; ++i) {  // texture: not blank, not clipped
      left[i] = pixel(i);
      right[i] = pixel(i);
    }
    info->frame_id = calls;
    info->width_px = width_px;
    info->height_px = hal::kFrameHeightPx;
    return hal::Status::kOk;
  }
  hal::Status status = hal::Status::kOk;
  std::uint16_t width_px = hal::kFrameWidthPx;
  std::uint32_t calls = 0;
  //! Acquisitions from now on that time out before the status above applies again.
  std::uint32_t timeouts = 0;
  enum class Picture { kTextured, kBlank, kSaturated } picture = Picture::kTextured;

 private:
  std::uint8_t pixel(std::size_t i) const {
    switch (picture) {
      case Picture::kBlank:
        return 0;
      case Picture::kSaturated:
        return (i % 16U == 0U) ? 100 : 255;  // three in four sampled pixels clipped
      case Picture::kTextured:
        break;
    }
    return static_cast<std::uint8_t>((i * 73U) % 251U);
  }
};

//! A range-map stage that maps `points` points of flat ground ahead, or refuses the pair.
class FakeRangeMap final : public rangemap::RangeMapPort {
 public:
  bool configure(const rangemap::RangeMapStageConfig& config) override {
    level = config.level_px;
    return rangemap::level_valid(config.level_px);
  }
  std::uint8_t level_px() const override { return level; }
  rangemap::GenerateStatus generate(const imaging::GreyView&, const imaging::GreyView&,
                                    rangemap::RangeMap* map) override {
    ++calls;
    map->reset(true);
    if (status != rangemap::GenerateStatus::kOk) {
      return status;
    }
    for (std::uint32_t i = 0; i < points; ++i) {
      rangemap::RangePoint p{};
      p.x = fixed::MetresQ3_12::from(1.0 + 0.01 * (i % 100U));
      p.y = fixed::MetresQ3_12::from(-0.5 + 0.01 * (i / 100U));
      p.z = fixed::MetresQ3_12::from(0.0);
      p.score_q15 = 29000;
      p.level_px = 4;
      (void)map->push(p);
    }
    return rangemap::GenerateStatus::kOk;
  }
  rangemap::GenerateStatus status = rangemap::GenerateStatus::kOk;
  std::uint8_t level = 0;
  std::uint32_t points = 500;
  std::uint32_t calls = 0;
};

//! A registration stage that measures what the test scripts.
class FakeRegistration final : public registration::MotionMeasurementPort {
 public:
  bool configure(const registration::RegistrationStageConfig& config) override {
    min_points = config.min_points;
    return config.min_points >= 3U;
  }
  bool select(std::uint8_t, const rangemap::RangeMap& map) override {
    return map.size() >= min_points;
  }
  registration::Measurement measure(std::uint8_t latest, std::uint8_t reference,
                                    const geometry::Pose2& predicted,
                                    std::uint32_t steps) override {
    ++calls;
    last_latest = latest;
    last_reference = reference;
    last_steps = steps;
    registration::Measurement m{};
    m.verdict = verdict;
    m.icp.status = registration::Status::kOk;
    m.icp.matches = 400;
    m.icp.iterations = 7;
    m.icp.mu_m = 0.01;
    m.motion = use_prediction ? predicted : motion;
    m.noise_scale = 1.0;
    return m;
  }
  registration::Verdict verdict = registration::Verdict::kMeasured;
  bool use_prediction = true;  // otherwise `motion`
  geometry::Pose2 motion{0.0, 0.0, 0.0};
  std::uint32_t min_points = 3;
  std::uint32_t calls = 0;
  std::uint8_t last_latest = 0;
  std::uint8_t last_reference = 0;
  std::uint32_t last_steps = 0;
};

//! Motors and encoders: a driven side's wheels count `counts_per_read` per read; stuck wheels
//! never turn; a faulty encoder answers kFault.
class FakeWheels final : public hal::MotorDrive, public hal::WheelEncoders {
 public:
  enum class Mode { kTurning, kStuck, kEncoderFault, kLeftStuck };
  hal::Status set(hal::Side side, hal::Drive drive) override {
    drive_[static_cast<int>(side)] = drive;
    return hal::Status::kOk;
  }
  hal::Status read(hal::EncoderSample* sample) override {
    if (mode == Mode::kEncoderFault) {
      return hal::Status::kFault;
    }
    for (int side = (mode == Mode::kLeftStuck) ? 1 : 0;
         side < 2 && (mode == Mode::kTurning || mode == Mode::kLeftStuck); ++side) {
      const std::int32_t sign = drive_[side] == hal::Drive::kForward   ? 1
                                : drive_[side] == hal::Drive::kReverse ? -1
                                                                       : 0;
      counts_[side] += sign * kCountsPerRead;
    }
    for (std::size_t w = 0; w < hal::kWheelCount; ++w) {
      sample->counts[w] = counts_[w / hal::kWheelsPerSide];
    }
    return hal::Status::kOk;
  }
  Mode mode = Mode::kTurning;

 private:
  static constexpr std::int32_t kCountsPerRead = 64;
  hal::Drive drive_[2] = {hal::Drive::kOff, hal::Drive::kOff};
  std::int32_t counts_[2] = {0, 0};
};

// Large: static, as on the board.
FakeGrabber g_grabber;
FakeRangeMap g_range_map;
FakeRegistration g_registration;
FakeWheels g_wheels;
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
std::uint32_t g_tick = 0;

navigation::SequencerPorts ports() {
  return navigation::SequencerPorts{&g_grabber,   &g_frame,        {&g_maps[0], &g_maps[1]},
                                    &g_range_map, &g_registration, &g_estimator,
                                    &g_localiser, &g_guidance,     &g_motion,
                                    &g_health};
}

navigation::MissionConfig mission(navigation::Mode mode) {
  camera::Cahvor left{};
  camera::Cahvor right{};
  camera::nominal_stereo_pair(&left, &right);
  navigation::MissionConfig m =
      navigation::default_mission_config(left, right, mode, geometry::Pose2{1.0, 2.0, 0.5});
  m.max_iterations = 20;
  return m;
}

//! Runs the sequencer and the step executor tick by tick until `records` iterations are
//! recorded or the mission ends; false when the tick bound ran out first.
bool run_until(std::uint32_t records) {
  for (std::uint32_t n = 0; n < 5000U; ++n) {
    g_motion.run(g_tick++);
    while (g_sequencer.step()) {
      if (g_sequencer.records() >= records) {
        return true;
      }
    }
    if (g_sequencer.finished() || g_sequencer.records() >= records) {
      return true;
    }
  }
  return false;
}

bool raised(std::uint16_t id, std::int32_t arg0) {
  const events::SystemEventLog& log = events::log();
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (log.at(i).id == id && log.at(i).arg0 == arg0) {
      return true;
    }
  }
  return false;
}

bool finite(const navigation::IterationRecord& r) {
  return std::isfinite(r.filtered.x_m) && std::isfinite(r.filtered.y_m) &&
         std::isfinite(r.filtered.theta_rad) && std::isfinite(r.p_xx_m2) &&
         std::isfinite(r.p_yy_m2) && std::isfinite(r.p_tt_rad2);
}

//! True when the filter has fused nothing: its pose is the wheels' alone (no mean slip here).
bool dead_reckoning_only(const navigation::IterationRecord& r) {
  return std::fabs(r.filtered.x_m - r.dead_reckoned.x_m) < 1e-9 &&
         std::fabs(r.filtered.y_m - r.dead_reckoned.y_m) < 1e-9 &&
         std::fabs(r.filtered.theta_rad - r.dead_reckoned.theta_rad) < 1e-9;
}

std::uint32_t failed(navigation::VisionFailure f) {
  return g_sequencer.stats().vision_failed[static_cast<std::size_t>(f)];
}

}  // namespace

TEST_GROUP(Sequencer){void setup() override{events::log().clear();
g_grabber = FakeGrabber{};
g_range_map = FakeRangeMap{};
g_registration = FakeRegistration{};
g_wheels.mode = FakeWheels::Mode::kTurning;
CHECK(g_guidance.connect(guidance::GuidancePorts{&g_planner, &g_extractor, &g_reactive}));
CHECK(g_health.connect(&g_motion));
CHECK(g_sequencer.connect(ports()));
// The last test may have left a step running: end it before the executor is configured again.
g_motion.abort();
for (int n = 0; n < 100 && g_motion.busy(); ++n) {
  g_motion.run(g_tick++);
}
CHECK(g_motion.configure(motion::default_motion_config(&g_wheels, &g_wheels)));
navigation::MissionConfig m = mission(navigation::Mode::kReactive);
m.filter.drive_slip = 0.0;  // the filter's prediction is then the wheels' dead reckoning
m.filter.turn_slip = 0.0;
m.filter.veer_rad_per_m = 0.0;
CHECK(g_sequencer.configure(m));
}
}
;

TEST(Sequencer, ConnectRefusesAMissingPortAndOneMapForBoth) {
  navigation::Sequencer s;
  navigation::SequencerPorts p = ports();
  p.registration = nullptr;
  CHECK_FALSE(s.connect(p));
  CHECK_FALSE(s.configure(mission(navigation::Mode::kReactive)));  // unconnected
  p = ports();
  p.maps[1] = p.maps[0];
  CHECK_FALSE(s.connect(p));
  CHECK(s.connect(ports()));
}

TEST(Sequencer, ConfigureRefusesBadMissionsAndEachStagesBadPart) {
  navigation::MissionConfig bad = mission(navigation::Mode::kReactive);
  bad.max_iterations = 0;
  CHECK_FALSE(g_sequencer.configure(bad));
  CHECK(g_sequencer.finished());
  bad = mission(navigation::Mode::kReactive);
  bad.max_iterations = config::kMaxNavigationIterations + 1U;
  CHECK_FALSE(g_sequencer.configure(bad));
  bad = mission(navigation::Mode::kReactive);
  bad.range_map.level_px = 3;
  CHECK_FALSE(g_sequencer.configure(bad));
  bad = mission(navigation::Mode::kReactive);
  bad.registration.min_points = 2;
  CHECK_FALSE(g_sequencer.configure(bad));
  bad = mission(navigation::Mode::kReactive);
  bad.filter.wheel_radius_m = -1.0;
  CHECK_FALSE(g_sequencer.configure(bad));
  bad = mission(navigation::Mode::kReactive);
  bad.landmarks.sigma_m = -0.05;
  CHECK_FALSE(g_sequencer.configure(bad));
  // AND a refused mission runs nothing
  CHECK_FALSE(g_sequencer.step());
  LONGS_EQUAL(0, g_grabber.calls);
  // AND an idle mission is finished at once
  CHECK(g_sequencer.configure(mission(navigation::Mode::kIdle)));
  CHECK(g_sequencer.finished());
}

TEST(Sequencer, TheFirstMapBecomesTheReferenceAndTheNextIsFused) {
  // GIVEN good frames, maps and registrations that agree with the wheels
  // WHEN two iterations run
  CHECK(run_until(2));
  // THEN the first map is the reference, with nothing to register against
  LONGS_EQUAL(2, g_sequencer.records());
  const navigation::IterationRecord& r = g_sequencer.last_record();
  // AND the second is registered against it from the filter's prediction and fused
  LONGS_EQUAL(1, g_registration.calls);
  LONGS_EQUAL(0, g_registration.last_reference);
  LONGS_EQUAL(1, g_registration.last_latest);
  LONGS_EQUAL(1, g_registration.last_steps);
  CHECK(navigation::VisionStatus::kUsed == r.vision);
  CHECK(r.motion_measured);
  LONGS_EQUAL(0, r.reference_iteration);
  LONGS_EQUAL(1, g_sequencer.stats().vision_used);
  LONGS_EQUAL(400, r.icp_matches);
  CHECK(finite(r));
  // AND each stage that ran has its cost recorded under its name
  CHECK(r.costs[navigation::Stage::kRangeMap] > 0U);
  CHECK(r.costs[navigation::Stage::kRegistration] > 0U);
  CHECK(r.costs[navigation::Stage::kFilter] > 0U);
  CHECK(r.costs[navigation::Stage::kPlanning] > 0U);
  STRCMP_EQUAL("registration", navigation::stage_name(navigation::Stage::kRegistration));
}

TEST(Sequencer, AnAcquireTimeoutFallsBackToDeadReckoningAndTurnsInPlace) {
  // GIVEN a camera that never answers
  g_grabber.status = hal::Status::kTimeout;
  // WHEN three iterations run
  CHECK(run_until(3));
  // THEN each is an acquire failure, raised, with no range map made
  const navigation::IterationRecord& r = g_sequencer.last_record();
  CHECK(navigation::VisionStatus::kFailed == r.vision);
  CHECK(navigation::VisionFailure::kAcquire == r.failure);
  LONGS_EQUAL(3, failed(navigation::VisionFailure::kAcquire));
  CHECK(raised(navigation::kEventVisionFailed,
               static_cast<std::int32_t>(navigation::VisionFailure::kAcquire)));
  LONGS_EQUAL(0, g_range_map.calls);
  // AND the blind rover turns in place, the filter on its wheels alone, nothing NaN
  CHECK(motion::StepKind::kTurnLeft == r.step);
  CHECK(g_sequencer.stats().turns_left >= 2U);
  CHECK(dead_reckoning_only(r));
  CHECK(r.filtered.theta_rad > 0.5);
  CHECK(finite(r));
  // AND no stage cost is recorded for stages that did not run
  LONGS_EQUAL(0, r.costs[navigation::Stage::kRangeMap]);
  LONGS_EQUAL(0, r.costs[navigation::Stage::kRegistration]);
}

TEST(Sequencer, ABadFrameOrAFrameOfTheWrongSizeIsAnAcquireFailure) {
  g_grabber.status = hal::Status::kBadFrame;
  CHECK(run_until(1));
  CHECK(navigation::VisionFailure::kAcquire == g_sequencer.last_record().failure);
  g_grabber.status = hal::Status::kOk;
  g_grabber.width_px = 128;  // not the camera model's
  CHECK(run_until(2));
  CHECK(navigation::VisionFailure::kAcquire == g_sequencer.last_record().failure);
  LONGS_EQUAL(2, failed(navigation::VisionFailure::kAcquire));
  LONGS_EQUAL(0, g_range_map.calls);
}

TEST(Sequencer, ARefusedPairIsARangeMapFailure) {
  g_range_map.status = rangemap::GenerateStatus::kGroundOutside;
  CHECK(run_until(2));
  CHECK(navigation::VisionFailure::kRangeMap == g_sequencer.last_record().failure);
  LONGS_EQUAL(2, failed(navigation::VisionFailure::kRangeMap));
  LONGS_EQUAL(0, g_registration.calls);
  CHECK(dead_reckoning_only(g_sequencer.last_record()));
}

TEST(Sequencer, AThinMapKeepsTheReferenceForTheNextMap) {
  // GIVEN a good first map, then one too thin to register, then a good one
  CHECK(run_until(1));
  g_range_map.points = 2;
  CHECK(run_until(2));
  // THEN the thin map is a failure and is not registered
  CHECK(navigation::VisionFailure::kThinMap == g_sequencer.last_record().failure);
  LONGS_EQUAL(0, g_registration.calls);
  LONGS_EQUAL(2, g_sequencer.last_record().range_points);
  // AND the next map is registered against the first, over both steps
  g_range_map.points = 500;
  CHECK(run_until(3));
  LONGS_EQUAL(2, g_registration.last_steps);
  LONGS_EQUAL(0, g_sequencer.last_record().reference_iteration);
  CHECK(navigation::VisionStatus::kUsed == g_sequencer.last_record().vision);
}

TEST(Sequencer, AFailedRegistrationRenewsTheReferenceAndFusesNothing) {
  g_registration.verdict = registration::Verdict::kFailed;
  CHECK(run_until(3));
  const navigation::IterationRecord& r = g_sequencer.last_record();
  CHECK(navigation::VisionFailure::kRegistration == r.failure);
  CHECK_FALSE(r.motion_measured);
  LONGS_EQUAL(2, failed(navigation::VisionFailure::kRegistration));
  // AND the reference is the map before (renewed at once with the flight age of 1)
  LONGS_EQUAL(1, r.reference_iteration);
  LONGS_EQUAL(1, g_registration.last_steps);
  CHECK(dead_reckoning_only(r));
  CHECK(finite(r));
  LONGS_EQUAL(2, g_health.stats().detected[static_cast<int>(health::Fault::kVisionDivergence)]);
}

TEST(Sequencer, AnImplausibleMotionIsRecordedButNotFused) {
  g_registration.verdict = registration::Verdict::kImplausible;
  g_registration.use_prediction = false;
  g_registration.motion = geometry::Pose2{2.0, 0.0, 0.0};
  CHECK(run_until(2));
  const navigation::IterationRecord& r = g_sequencer.last_record();
  CHECK(navigation::VisionFailure::kImplausible == r.failure);
  CHECK(r.motion_measured);
  DOUBLES_EQUAL(2.0, r.vision_motion.x_m, 1e-12);
  CHECK(dead_reckoning_only(r));
  CHECK(raised(health::kEventFaultDetected,
               static_cast<std::int32_t>(health::Fault::kVisionDivergence)));
}

TEST(Sequencer, AMotionTheFiltersGateRefusesIsRejected) {
  // GIVEN a registration 0.5 m sideways of a turn in place, far outside the filter's gate
  g_registration.use_prediction = false;
  g_registration.motion = geometry::Pose2{0.0, 0.5, 0.0};
  CHECK(run_until(2));
  const navigation::IterationRecord& r = g_sequencer.last_record();
  CHECK(navigation::VisionStatus::kRejected == r.vision);
  LONGS_EQUAL(1, g_sequencer.stats().vision_rejected);
  CHECK(dead_reckoning_only(r));
  LONGS_EQUAL(1, g_health.stats().detected[static_cast<int>(health::Fault::kVisionDivergence)]);
  // AND 0.5 m beside a turn in place is more than the wheels allow: reported as such
  LONGS_EQUAL(1, g_health.stats().detected[static_cast<int>(health::Fault::kMotionBeyondWheels)]);
  // AND the next registration starts from the map of the rejected one
  CHECK(run_until(3));
  LONGS_EQUAL(1, g_sequencer.last_record().reference_iteration);
}

TEST(Sequencer, AStalledStepIsCountedAndTheFilterTakesTheWheelsAsTheyTurned) {
  // GIVEN wheels that do not turn
  g_wheels.mode = FakeWheels::Mode::kStuck;
  CHECK(run_until(2));
  // THEN the step times out as a stall, the filter propagates no motion, and the next
  // iteration runs
  LONGS_EQUAL(1, g_sequencer.stats().steps_stalled);
  CHECK(
      raised(motion::kEventStepStalled, static_cast<std::int32_t>(motion::StepKind::kTurnLeft)) ||
      raised(motion::kEventStepStalled, static_cast<std::int32_t>(motion::StepKind::kTurnRight)) ||
      raised(motion::kEventStepStalled, static_cast<std::int32_t>(motion::StepKind::kForward)));
  const navigation::IterationRecord& r = g_sequencer.last_record();
  DOUBLES_EQUAL(0.5, r.dead_reckoned.theta_rad, 1e-12);
  DOUBLES_EQUAL(1.0, r.dead_reckoned.x_m, 1e-12);
  CHECK(finite(r));
  CHECK(raised(health::kEventFaultDetected, static_cast<std::int32_t>(health::Fault::kWheelStall)));
  CHECK_FALSE(g_sequencer.safe_mode());  // one stall is not yet a rover stuck for good
}

TEST(Sequencer, AnEncoderFaultEndsTheStepAndASecondInARowEntersSafeMode) {
  // GIVEN encoders that never answer
  g_wheels.mode = FakeWheels::Mode::kEncoderFault;
  CHECK(run_until(2));
  // THEN the first step ends on the fault and the mission goes on
  CHECK(motion::StepOutcome::kEncoderFault == g_motion.last_step().outcome);
  CHECK(raised(motion::kEventEncoderFault, static_cast<std::int32_t>(hal::Status::kFault)));
  LONGS_EQUAL(2, g_sequencer.records());
  CHECK(finite(g_sequencer.last_record()));
  // AND the second in a row enters safe mode, which ends the mission and refuses a new one
  CHECK(run_until(10));
  CHECK(g_sequencer.finished());
  LONGS_EQUAL(2, g_sequencer.records());
  CHECK(g_sequencer.safe_mode());
  CHECK(g_health.safe_mode_reason() == health::Fault::kEncoderFault);
  CHECK_FALSE(g_sequencer.start(navigation::Mode::kReactive, 5));
  CHECK(g_sequencer.clear_safe_mode());
  CHECK(g_sequencer.start(navigation::Mode::kReactive, 5));
}

TEST(Sequencer, ATimeoutIsRetriedWithinTheIterationAndItsVisionKept) {
  // GIVEN one acquisition that times out
  g_grabber.timeouts = 1;
  CHECK(run_until(1));
  // THEN the retry maps, and the timeout was reported
  LONGS_EQUAL(2, g_grabber.calls);
  LONGS_EQUAL(1, g_range_map.calls);
  CHECK(navigation::VisionStatus::kNone == g_sequencer.last_record().vision);
  CHECK(raised(health::kEventFaultDetected,
               static_cast<std::int32_t>(health::Fault::kCameraTimeout)));
  LONGS_EQUAL(0, g_health.run_length(health::Fault::kCameraTimeout));  // the good frame ended it
}

TEST(Sequencer, ABlankOrOverExposedPairIsRetriedThenTheIterationDeadReckons) {
  for (FakeGrabber::Picture picture :
       {FakeGrabber::Picture::kBlank, FakeGrabber::Picture::kSaturated}) {
    setup();
    g_grabber.picture = picture;
    CHECK(run_until(1));
    // THEN every attempt was checked and refused before correlation
    LONGS_EQUAL(config::kCameraAttemptsPerIteration, g_grabber.calls);
    LONGS_EQUAL(0, g_range_map.calls);
    LONGS_EQUAL(1, failed(navigation::VisionFailure::kAcquire));
    CHECK(raised(health::kEventFaultDetected, static_cast<std::int32_t>(health::Fault::kBadFrame)));
    CHECK(dead_reckoning_only(g_sequencer.last_record()));
  }
}

TEST(Sequencer, ACameraThatNeverAnswersEntersSafeModeAfterItsRun) {
  g_grabber.status = hal::Status::kTimeout;
  CHECK(run_until(20));
  // THEN safe mode once the run of failed acquisitions is long enough: five iterations' worth,
  // the last of which ends there unrecorded
  CHECK(g_sequencer.finished());
  CHECK(g_sequencer.safe_mode());
  CHECK(g_health.safe_mode_reason() == health::Fault::kCameraTimeout);
  LONGS_EQUAL(config::kCameraFailuresToSafeMode / config::kCameraAttemptsPerIteration - 1U,
              g_sequencer.records());
  LONGS_EQUAL(config::kCameraFailuresToSafeMode, g_grabber.calls);
  CHECK(finite(g_sequencer.last_record()));
}

TEST(Sequencer, AStuckEncoderWidensTheCovarianceByTheUnknownRotation) {
  // GIVEN a normal first step, then one whose left encoders are stuck
  CHECK(run_until(2));
  const double p_tt_before = g_sequencer.last_record().p_tt_rad2;
  g_wheels.mode = FakeWheels::Mode::kLeftStuck;
  g_registration.verdict = registration::Verdict::kFailed;  // no vision to shrink it again
  CHECK(run_until(3));
  // THEN the step ended stuck, was reported, and the heading's variance grew by at least what
  // the left side's unknown rotation gives through (R / 2B)
  const motion::StepRecord step = g_motion.last_step();
  CHECK(motion::StepOutcome::kEncoderStuck == step.outcome);
  CHECK(
      raised(health::kEventFaultDetected, static_cast<std::int32_t>(health::Fault::kEncoderStuck)));
  LONGS_EQUAL(1, g_estimator.counters().wheel_uncertainties);
  CHECK(step.left_wheel_sd_rad > 0.0);
  const double turn = config::kWheelRadiusM / (2.0 * config::kHalfWheelBaseM);
  CHECK(g_sequencer.last_record().p_tt_rad2 - p_tt_before >=
        turn * turn * step.left_wheel_sd_rad * step.left_wheel_sd_rad);
  CHECK(finite(g_sequencer.last_record()));
}

TEST(Sequencer, APoseCovarianceBeyondTheStereoRangeEndsTheMission) {
  // GIVEN a filter whose 3-sigma position ellipse is wider than the stereo range
  const double sigma_m = config::kPoseLost3SigmaM / 3.0 * 1.1;
  CHECK(g_estimator.reset_pose(g_estimator.state(),
                               estimation::Vector3(sigma_m * sigma_m, 0.01, 0.01)));
  CHECK(run_until(5));
  // THEN the first iteration is recorded standing, the mission ends, and it said why
  CHECK(g_sequencer.finished());
  LONGS_EQUAL(1, g_sequencer.records());
  CHECK(motion::StepKind::kNone == g_sequencer.last_record().step);
  CHECK(raised(health::kEventFaultDetected, static_cast<std::int32_t>(health::Fault::kPoseLost)));
  CHECK_FALSE(g_sequencer.safe_mode());  // the operator can set a pose and go on
}

TEST(Sequencer, TheMissionEndsAtItsIterationBound) {
  navigation::MissionConfig m = mission(navigation::Mode::kReactive);
  m.max_iterations = 3;
  CHECK(g_sequencer.configure(m));
  CHECK(run_until(10));
  CHECK(g_sequencer.finished());
  LONGS_EQUAL(3, g_sequencer.records());
  CHECK(raised(navigation::kEventMissionEnded, 3));
  CHECK(motion::StepKind::kNone == g_sequencer.last_record().step ||
        g_sequencer.last_record().iteration == 2U);
}

TEST(Sequencer, AGoalUnderTheRoverEndsTheMissionReached) {
  // GIVEN a go-to-goal mission whose goal is the start
  CHECK(g_sequencer.configure(mission(navigation::Mode::kGoToGoal)));
  CHECK(run_until(5));
  // THEN the first iteration declares it reached and nothing moves
  CHECK(g_sequencer.finished());
  CHECK(g_sequencer.goal_reached());
  LONGS_EQUAL(1, g_sequencer.records());
  CHECK(raised(navigation::kEventGoalReached, 0));
  CHECK(raised(navigation::kEventMissionEnded, 1));
}

TEST(Sequencer, NamesAreShortAndLowerCase) {
  STRCMP_EQUAL("thin_map", navigation::vision_failure_name(navigation::VisionFailure::kThinMap));
  STRCMP_EQUAL("rejected", navigation::vision_status_name(navigation::VisionStatus::kRejected));
  STRCMP_EQUAL("go_to_goal", navigation::mode_name(navigation::Mode::kGoToGoal));
  STRCMP_EQUAL("range_map", navigation::stage_name(navigation::Stage::kRangeMap));
}
