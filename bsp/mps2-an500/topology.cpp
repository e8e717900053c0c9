#include "topology.hpp"

#include "fsw/config/config.hpp"
#include "hal/loopback/loopback_wheels.hpp"
#include "hal/null/null_devices.hpp"
#include "platform/console.hpp"
#include "platform/time.hpp"

namespace rovernav::topology {

// Devices: the emulated board has no cameras (every acquisition times out, so vision falls back
// to dead reckoning) and a loopback drivetrain whose encoders count what the motors command.
hal::NullFrameGrabber frame_grabber;
hal::LoopbackWheels wheels(10'000);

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
bsp::Uart1Link link;
commanding::KeyTable command_keys;
commanding::CommandQueue command_queue;
commanding::CommandIngest command_ingest;
commanding::CommandDispatcher command_dispatcher;
commanding::Housekeeper housekeeper;
telemetry::TelemetryQueue telemetry_queue;
telemetry::Downlink downlink;
camera::Cahvor left_camera;
camera::Cahvor right_camera;

namespace {
// Rate divisors count board ticks (config::kTickPeriodNs); budgets are in ns, which under
// `-icount shift=0` are instructions.
// The ingest runs before motion so that a stop turns the motors off in the tick it arrives.
const sched::TaskEntry kSchedule[] = {
    {"uplink", &command_ingest, 1, 50'000},    {"motion", &step_executor, 1, 20'000},
    {"housekeeping", &housekeeper, 1, 20'000}, {"downlink", &downlink, 1, 50'000},
    {"heartbeat", &heartbeat, 10, 20'000},
};

// Reports a refused step of the boot sequence on the console, so a failed boot says which.
bool report(bool ok, const char* what) {
  if (!ok) {
    platform::console_print("BOOT FAILED: ");
    platform::console_print(what);
    platform::console_print("\n");
  }
  return ok;
}

// Every component's built-in test on its own instance (camera pair, range map on a synthetic
// pair, registration, filter, planning and reactive avoidance).
bool built_in_test() {
  return camera::self_check(left_camera, right_camera) &&
         range_map_stage.self_check(pipeline_scratch.range_map.frame.left,
                                    pipeline_scratch.range_map.frame.right, hal::kFrameWidthPx,
                                    hal::kFrameHeightPx, &range_maps[0]) &&
         registration_stage.self_check() && estimation::self_check(estimator) &&
         guidance.self_check();
}

bool connect() {
  return fault_protection.connect(&step_executor) &&
         range_map_stage.connect(&pipeline_scratch.range_map.generator, &pipeline_scratch_owner) &&
         registration_stage.connect(&pipeline_scratch.registration, &pipeline_scratch_owner) &&
         guidance.connect(
             guidance::GuidancePorts{&planner, &obstacle_extractor, &reactive_avoider}) &&
         sequencer.connect(navigation::SequencerPorts{
             &frame_grabber,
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
         }) &&
         command_ingest.connect(
             commanding::IngestPorts{&link, &command_keys, &command_queue, &telemetry_queue,
                                     &step_executor, &sequencer, &guidance, &fault_protection}) &&
         command_dispatcher.connect(commanding::DispatcherPorts{
             &sequencer, &guidance, &estimator, &localiser, &range_map_stage, &registration_stage,
             &command_ingest, &command_queue, &telemetry_queue}) &&
         downlink.connect(&link, &telemetry_queue) &&
         housekeeper.connect(commanding::HousekeeperPorts{&command_dispatcher, &command_ingest,
                                                          &scheduler, &downlink, &telemetry_queue});
}

}  // namespace

bool configure(navigation::Mode mode) {
  camera::nominal_stereo_pair(&left_camera, &right_camera);
  link.init();
  bool ok = report(connect(), "connections");
  ok = ok && report(built_in_test(), "built-in test");
  ok = ok && report(heartbeat.configure(heartbeat::Config{1}), "heartbeat");
  ok = ok && report(step_executor.configure(motion::default_motion_config(&wheels, &wheels)),
                    "step executor");
  navigation::MissionConfig mission = navigation::default_mission_config(
      left_camera, right_camera, mode, geometry::Pose2{0.0, 0.0, 0.0});
  mission.max_iterations = config::kMaxNavigationIterations;
  ok = ok && report(sequencer.configure(mission), "navigation sequencer");
  ok = ok && report(scheduler.configure(sched::Config{
                        kSchedule, sizeof(kSchedule) / sizeof(kSchedule[0]), config::kTickPeriodNs,
                        platform::monotonic_ns, &command_dispatcher}),
                    "scheduler");
  return ok;
}

}  // namespace rovernav::topology
