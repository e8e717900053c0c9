#include "topology.hpp"

#include "fsw/config/config.hpp"
#include "fsw/planning/obstacle_extractor.hpp"
#include "fsw/planning/range_map_adaptor.hpp"
#include "fsw/rangemap/camera_rig.hpp"
#include "fsw/rangemap/self_check.hpp"
#include "fsw/reactive/reactive.hpp"
#include "fsw/registration/self_check.hpp"
#include "hal/null/null_devices.hpp"
#include "platform/time.hpp"

namespace rovernav::topology {

// Devices this board does not have yet: null backends.
hal::NullFrameGrabber frame_grabber;
hal::NullMotorDrive motor_drive;
hal::NullWheelEncoders wheel_encoders;

sched::Scheduler scheduler;
heartbeat::Heartbeat heartbeat;
estimation::Estimator estimator;
camera::Cahvor left_camera;
camera::Cahvor right_camera;
rangemap::FlightRangeMapGenerator range_map_generator;
rangemap::FlightRangeMap range_map;
rangemap::CameraRig camera_rig;
std::uint8_t left_frame[hal::kFrameBytes];
std::uint8_t right_frame[hal::kFrameBytes];
planning::Planner planner;
planning::ObstacleExtractor obstacle_extractor;
reactive::ReactiveAvoider reactive_avoider;
motion::StepExecutor step_executor;
registration::RangeMapIcp registration_icp;  // range-map registration at flight capacity

namespace {
// Rate divisors count board ticks (config::kTickPeriodNs); budgets are in ns, which under
// `-icount shift=0` are instructions.
const sched::TaskEntry kSchedule[] = {
    {"heartbeat", &heartbeat, 10, 20'000},
    {"motion", &step_executor, 1, 20'000},
};

// Until the navigation component wires the range map, the boot self-check runs planning,
// range-map obstacles and reactive avoidance once on an empty map.
bool planning_self_check() {
  const geometry::Pose2 origin{0.0, 0.0, 0.0};
  const planning::EmptyRangeMap none;
  obstacle_extractor.extract(none, origin, &planner.obstacles());
  const bool ok = planner.set_goal(1.0, 0.0) &&
                  planner.plan(origin).status == planning::PlanStatus::kSteer &&
                  reactive_avoider.decide(none).step == motion::StepKind::kForward;
  planner.clear_goal();
  return ok;
}
}  // namespace

bool configure() {
  bool ok = heartbeat.configure(heartbeat::Config{1});
  ok = ok && estimation::self_check(estimator);  // leaves it configured with the defaults
  camera::nominal_stereo_pair(&left_camera, &right_camera);
  ok = ok && camera::self_check(left_camera, right_camera);
  ok = ok && planner.configure(planning::default_planner_config()) &&
       obstacle_extractor.configure(planning::default_extractor_config()) &&
       reactive_avoider.configure(reactive::default_reactive_config()) &&
       step_executor.configure(motion::default_motion_config(&motor_drive, &wheel_encoders)) &&
       planning_self_check();
  ok = ok && registration::self_check(registration_icp);  // leaves it configured with the defaults
  ok = ok &&
       scheduler.configure(sched::Config{kSchedule, sizeof(kSchedule) / sizeof(kSchedule[0]),
                                         config::kTickPeriodNs, platform::monotonic_ns, nullptr});
  // Range-map built-in test on a synthetic pair, then the flight configuration.
  ok = ok &&
       rangemap::self_check(&range_map_generator, &range_map, left_frame, right_frame,
                            hal::kFrameWidthPx, hal::kFrameHeightPx) &&
       range_map_generator.configure(
           rangemap::default_generator_config(hal::kFrameWidthPx, hal::kFrameHeightPx)) &&
       camera_rig.configure(rangemap::default_camera_rig_config(left_camera, right_camera));
  return ok;
}

}  // namespace rovernav::topology
