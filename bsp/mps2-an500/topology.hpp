#pragma once
// The mps2-an500 topology: every component instance of the image, static, in one place.
#include "fsw/camera/cahvor.hpp"
#include "fsw/estimation/estimator.hpp"
#include "fsw/heartbeat/heartbeat.hpp"
#include "fsw/motion/step.hpp"
#include "fsw/planning/planner.hpp"
#include "fsw/rangemap/camera_rig.hpp"
#include "fsw/rangemap/generator.hpp"
#include "fsw/registration/self_check.hpp"
#include "fsw/sched/scheduler.hpp"

namespace rovernav::topology {

extern sched::Scheduler scheduler;
extern heartbeat::Heartbeat heartbeat;
extern estimation::Estimator estimator;
extern camera::Cahvor left_camera;  //!< the stereo pair's models (nominal until calibrated)
extern camera::Cahvor right_camera;
extern rangemap::FlightRangeMapGenerator range_map_generator;
extern rangemap::FlightRangeMap range_map;
extern rangemap::CameraRig camera_rig;             //!< the pair's search geometry and triangulation
extern std::uint8_t left_frame[hal::kFrameBytes];  //!< the stereo pair the range map reads
extern std::uint8_t right_frame[hal::kFrameBytes];
extern planning::Planner planner;
extern motion::StepExecutor step_executor;
extern registration::RangeMapIcp registration_icp;

//! Configures every component and the schedule; false when any configuration is rejected.
bool configure();

}  // namespace rovernav::topology
