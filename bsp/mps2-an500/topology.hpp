#pragma once
// The mps2-an500 topology: every component instance of the image, static, in one place.
#include "fsw/camera/cahvor.hpp"
#include "fsw/heartbeat/heartbeat.hpp"
#include "fsw/motion/step.hpp"
#include "fsw/navigation/executive.hpp"
#include "fsw/sched/scheduler.hpp"

namespace rovernav::topology {

extern sched::Scheduler scheduler;
extern heartbeat::Heartbeat heartbeat;
extern motion::StepExecutor step_executor;  //!< bang-bang steps, every tick
extern navigation::Executive executive;     //!< the vision pipeline: the background job
extern camera::Cahvor left_camera;          //!< the stereo pair's models (nominal until calibrated)
extern camera::Cahvor right_camera;

//! Runs the built-in tests, then configures every component and the schedule for a reactive
//! roam; false when a test fails or a configuration is rejected.
bool configure();

}  // namespace rovernav::topology
