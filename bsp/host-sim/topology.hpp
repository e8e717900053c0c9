#pragma once
// The host-sim topology: the flight components as one host process, every instance static. The
// devices are whatever the host gives (null backends, or the bench simulator's backends).
#include "fsw/heartbeat/heartbeat.hpp"
#include "fsw/motion/step.hpp"
#include "fsw/navigation/executive.hpp"
#include "fsw/sched/scheduler.hpp"
#include "hal/frame_grabber.hpp"
#include "hal/motor_drive.hpp"
#include "hal/wheel_encoders.hpp"

namespace rovernav::topology {

extern sched::Scheduler scheduler;
extern heartbeat::Heartbeat heartbeat;
extern motion::StepExecutor step_executor;  //!< bang-bang steps, every tick
extern navigation::Executive executive;     //!< the scheduler's background job

//! The devices the board wires.
struct Devices {
  hal::FrameGrabber* grabber;
  hal::MotorDrive* motors;
  hal::WheelEncoders* encoders;
};

//! Null backends (no camera, no motors, still wheels).
Devices null_devices();

//! Configures the tick components on `devices` and the schedule, measured with `clock`. The
//! executive is configured per mission by the caller (its devices must be these).
bool configure(const Devices& devices, sched::ClockFn clock);

}  // namespace rovernav::topology
