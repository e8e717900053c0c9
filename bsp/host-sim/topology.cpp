#include "topology.hpp"

#include "fsw/config/config.hpp"

namespace rovernav::topology {

hostsim::SimFrameGrabber cameras;
hostsim::SimMotorDrive motors;
hostsim::SimWheelEncoders encoders;

rangemap::FlightRangeMap range_maps[2];
navigation::PipelineScratch pipeline_scratch;
platform::ScratchOwner pipeline_scratch_owner;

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

bool configure(sim::Simulator* world, sched::ClockFn clock) {
  cameras.attach(world);
  motors.attach(world);
  encoders.attach(world);
  bool ok =
      range_map_stage.connect(&pipeline_scratch.range_map.generator, &pipeline_scratch_owner) &&
      registration_stage.connect(&pipeline_scratch.registration, &pipeline_scratch_owner);
  ok = ok &&
       guidance.connect(guidance::GuidancePorts{&planner, &obstacle_extractor, &reactive_avoider});
  ok = ok && sequencer.connect(navigation::SequencerPorts{
                 &cameras,
                 &pipeline_scratch.range_map.frame,
                 {&range_maps[0], &range_maps[1]},
                 &range_map_stage,
                 &registration_stage,
                 &estimator,
                 &localiser,
                 &guidance,
                 &step_executor,
                 &pipeline_scratch_owner,
             });
  ok = ok && heartbeat.configure(heartbeat::Config{1});
  ok = ok && step_executor.configure(motion::default_motion_config(&motors, &encoders));
  ok = ok && scheduler.configure(sched::Config{kSchedule, sizeof(kSchedule) / sizeof(kSchedule[0]),
                                               config::kTickPeriodNs, clock, &sequencer});
  return ok;
}

void detach() {
  cameras.attach(nullptr);
  motors.attach(nullptr);
  encoders.attach(nullptr);
}

}  // namespace rovernav::topology
