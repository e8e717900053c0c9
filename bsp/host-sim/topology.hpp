#pragma once
// The host-sim topology: the flight components as one host process, every instance static. The
// devices are whatever the host gives (null backends, or the bench simulator's backends).
#include "fsw/estimation/estimator.hpp"
#include "fsw/guidance/guidance.hpp"
#include "fsw/heartbeat/heartbeat.hpp"
#include "fsw/localisation/localiser.hpp"
#include "fsw/motion/step.hpp"
#include "fsw/navigation/sequencer.hpp"
#include "fsw/planning/obstacle_extractor.hpp"
#include "fsw/planning/planner.hpp"
#include "fsw/rangemap/range_map.hpp"
#include "fsw/rangemap/range_map_stage.hpp"
#include "fsw/reactive/reactive.hpp"
#include "fsw/registration/registration_stage.hpp"
#include "fsw/sched/scheduler.hpp"
#include "hal/frame_grabber.hpp"
#include "hal/motor_drive.hpp"
#include "hal/wheel_encoders.hpp"

namespace rovernav::topology {

// Buffers the stages share.
extern navigation::StereoFrame stereo_frame;    //!< the acquired pair
extern rangemap::FlightRangeMap range_maps[2];  //!< the latest map and the vision reference

// Components.
extern sched::Scheduler scheduler;
extern heartbeat::Heartbeat heartbeat;
extern motion::StepExecutor step_executor;  //!< bang-bang steps, every tick
extern rangemap::RangeMapStage range_map_stage;
extern registration::RegistrationStage registration_stage;
extern estimation::Estimator estimator;
extern planning::Planner planner;
extern planning::ObstacleExtractor obstacle_extractor;
extern reactive::ReactiveAvoider reactive_avoider;
extern guidance::Guidance guidance;
extern localisation::Localiser localiser;
extern navigation::Sequencer sequencer;  //!< the iteration's state machine: the background job

//! The devices the board wires.
struct Devices {
  hal::FrameGrabber* grabber;
  hal::MotorDrive* motors;
  hal::WheelEncoders* encoders;
};

//! Null backends (no camera, no motors, still wheels).
Devices null_devices();

//! Connects every component to `devices` and configures the tick components and the schedule,
//! measured with `clock`. The sequencer is configured per mission by the caller.
bool configure(const Devices& devices, sched::ClockFn clock);

}  // namespace rovernav::topology
