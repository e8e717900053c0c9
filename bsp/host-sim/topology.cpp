#include "topology.hpp"

#include "fsw/config/config.hpp"

namespace rovernav::topology {

hostsim::SimFrameGrabber cameras;
hostsim::SimMotorDrive motors;
hostsim::SimWheelEncoders encoders;
hostsim::SimSerialLink link;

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
health::FaultProtection fault_protection;
commanding::KeyTable command_keys;
commanding::CommandQueue command_queue;
commanding::CommandIngest command_ingest;
commanding::CommandDispatcher command_dispatcher;
commanding::Housekeeper housekeeper;
telemetry::TelemetryQueue telemetry_queue;
telemetry::Downlink downlink;

namespace {
// Rate divisors count board ticks (config::kTickPeriodNs); budgets are in ns of the scheduler's
// clock (host time, or the bench's simulated time).
// The ingest runs before motion so that a stop turns the motors off in the tick it arrives.
const sched::TaskEntry kSchedule[] = {
    {"uplink", &command_ingest, 1, 500'000},    {"motion", &step_executor, 1, 200'000},
    {"housekeeping", &housekeeper, 1, 100'000}, {"downlink", &downlink, 1, 500'000},
    {"heartbeat", &heartbeat, 100, 20'000},
};
}  // namespace

bool configure(sim::Simulator* world, sched::ClockFn clock) {
  cameras.attach(world);
  motors.attach(world);
  encoders.attach(world);
  bool ok =
      fault_protection.connect(&step_executor) &&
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
                 &fault_protection,
                 &pipeline_scratch_owner,
             });
  ok = ok && command_ingest.connect(
                 commanding::IngestPorts{&link, &command_keys, &command_queue, &telemetry_queue,
                                         &step_executor, &sequencer, &guidance, &fault_protection});
  ok = ok && command_dispatcher.connect(commanding::DispatcherPorts{
                 &sequencer, &guidance, &estimator, &localiser, &range_map_stage,
                 &registration_stage, &command_ingest, &command_queue, &telemetry_queue});
  telemetry_queue.clear();
  ok = ok && downlink.connect(&link, &telemetry_queue);
  ok = ok && housekeeper.connect(commanding::HousekeeperPorts{
                 &command_dispatcher, &command_ingest, &scheduler, &downlink, &telemetry_queue});
  ok = ok && heartbeat.configure(heartbeat::Config{1});
  ok = ok && step_executor.configure(motion::default_motion_config(&motors, &encoders));
  ok = ok && scheduler.configure(sched::Config{kSchedule, sizeof(kSchedule) / sizeof(kSchedule[0]),
                                               config::kTickPeriodNs, clock, &command_dispatcher});
  return ok;
}

void detach() {
  // A step under way ends now, motors off, so that the next configure() finds the board idle.
  step_executor.abort();
  for (std::uint32_t tick = scheduler.stats().ticks; step_executor.busy(); ++tick) {
    step_executor.run(tick);  // motors off, then the settle ticks (config::kStepSettleTicks)
  }
  // The bench's own stop: an injected motor fault may have refused the step's, and the world
  // must be left still.
  motors.stop();
  cameras.attach(nullptr);
  motors.attach(nullptr);
  encoders.attach(nullptr);
  link.reset();
}

}  // namespace rovernav::topology
