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

namespace {
// Reports a refused step of the boot sequence on the console, so a failed boot says which.
bool report(bool ok, const char* what) {
  if (!ok) {
    platform::console_print("BOOT FAILED: ");
    platform::console_print(what);
    platform::console_print("\n");
  }
  return ok;
}
}  // namespace

bool configure() {
  camera::nominal_stereo_pair(&left_camera, &right_camera);
  bool ok = report(executive.self_check(left_camera, right_camera), "built-in test");
  ok = ok && report(heartbeat.configure(heartbeat::Config{1}), "heartbeat");
  ok = ok && report(step_executor.configure(motion::default_motion_config(&wheels, &wheels)),
                    "step executor");
  navigation::ExecutiveConfig mission = navigation::default_executive_config(
      &frame_grabber, &step_executor, left_camera, right_camera, navigation::Mode::kReactive,
      geometry::Pose2{0.0, 0.0, 0.0});
  mission.max_iterations = config::kMaxNavigationIterations;
  ok = ok && report(executive.configure(mission), "navigation executive");
  ok = ok && report(scheduler.configure(
                        sched::Config{kSchedule, sizeof(kSchedule) / sizeof(kSchedule[0]),
                                      config::kTickPeriodNs, platform::monotonic_ns, &executive}),
                    "scheduler");
  return ok;
}

}  // namespace rovernav::topology
