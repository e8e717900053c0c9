#include "topology.hpp"

#include "fsw/config/config.hpp"
#include "hal/loopback/loopback_wheels.hpp"
#include "hal/null/null_devices.hpp"
#include "platform/time.hpp"

namespace rovernav::topology {

// Devices: the emulated board has no cameras (every acquisition times out, so vision falls back
// to dead reckoning) and a loopback drivetrain whose encoders count what the motors command.
hal::NullFrameGrabber frame_grabber;
hal::LoopbackWheels wheels(10'000);

sched::Scheduler scheduler;
heartbeat::Heartbeat heartbeat;
motion::StepExecutor step_executor;
navigation::Executive executive;
camera::Cahvor left_camera;
camera::Cahvor right_camera;

namespace {
// Rate divisors count board ticks (config::kTickPeriodNs); budgets are in ns, which under
// `-icount shift=0` are instructions.
const sched::TaskEntry kSchedule[] = {
    {"motion", &step_executor, 1, 20'000},
    {"heartbeat", &heartbeat, 10, 20'000},
};
}  // namespace

bool configure() {
  camera::nominal_stereo_pair(&left_camera, &right_camera);
  bool ok = executive.self_check(left_camera, right_camera);
  ok = ok && heartbeat.configure(heartbeat::Config{1});
  ok = ok && step_executor.configure(motion::default_motion_config(&wheels, &wheels));
  navigation::ExecutiveConfig mission = navigation::default_executive_config(
      &frame_grabber, &step_executor, left_camera, right_camera, navigation::Mode::kReactive,
      geometry::Pose2{0.0, 0.0, 0.0});
  mission.max_iterations = config::kMaxNavigationIterations;
  ok = ok && executive.configure(mission);
  ok = ok &&
       scheduler.configure(sched::Config{kSchedule, sizeof(kSchedule) / sizeof(kSchedule[0]),
                                         config::kTickPeriodNs, platform::monotonic_ns, &executive});
  return ok;
}

}  // namespace rovernav::topology
