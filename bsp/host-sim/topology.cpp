#include "topology.hpp"

#include "fsw/config/config.hpp"
#include "hal/null/null_devices.hpp"

namespace rovernav::topology {

namespace {
hal::NullFrameGrabber null_grabber;
hal::NullMotorDrive null_motors;
hal::NullWheelEncoders null_encoders;
}  // namespace

navigation::StereoFrame stereo_frame;
rangemap::FlightRangeMap range_maps[2];

sched::Scheduler scheduler;
heartbeat::Heartbeat heartbeat;
motion::StepExecutor step_executor;
rangemap::RangeMapStage range_map_stage;
registration::RegistrationStage registration_stage;
estimation::Estimator estimator;
planning::Planner planner;
planning::ObstacleExtractor obstacle_extractor;
reactive::ReactiveAvoider reactive_avoider;
guidance::Guidance guidance;
localisation::Localiser localiser;
navigation::Sequencer sequencer;

namespace {
// Rate divisors count board ticks (config::kTickPeriodNs); budgets are in ns of the scheduler's
// clock (host time, or the bench's simulated time).
const sched::TaskEntry kSchedule[] = {
    {"motion", &step_executor, 1, 200'000},
    {"heartbeat", &heartbeat, 100, 20'000},
};
}  // namespace

Devices null_devices() {
  return Devices{&null_grabber, &null_motors, &null_encoders};
}

bool configure(const Devices& devices, sched::ClockFn clock) {
  bool ok =
      guidance.connect(guidance::GuidancePorts{&planner, &obstacle_extractor, &reactive_avoider});
  ok = ok && sequencer.connect(navigation::SequencerPorts{
                 devices.grabber,
                 &stereo_frame,
                 {&range_maps[0], &range_maps[1]},
                 &range_map_stage,
                 &registration_stage,
                 &estimator,
                 &localiser,
                 &guidance,
                 &step_executor,
             });
  ok = ok && heartbeat.configure(heartbeat::Config{1});
  ok = ok &&
       step_executor.configure(motion::default_motion_config(devices.motors, devices.encoders));
  ok = ok && scheduler.configure(sched::Config{kSchedule, sizeof(kSchedule) / sizeof(kSchedule[0]),
                                               config::kTickPeriodNs, clock, &sequencer});
  return ok;
}

}  // namespace rovernav::topology
