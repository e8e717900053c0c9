#pragma once
// The host-sim topology: the flight components as one host process, every instance static, on
// the HAL backends of the simulated hardware (host_sim/sim_devices.hpp). The simulated world
// itself is outside the board: whoever runs it (the bench) attaches it with configure().
#include "fsw/commanding/command.hpp"
#include "fsw/commanding/dispatcher.hpp"
#include "fsw/commanding/ingest.hpp"
#include "fsw/estimation/estimator.hpp"
#include "fsw/guidance/guidance.hpp"
#include "fsw/health/fault_protection.hpp"
#include "fsw/heartbeat/heartbeat.hpp"
#include "fsw/localisation/localiser.hpp"
#include "fsw/motion/step.hpp"
#include "fsw/navigation/scratch.hpp"
#include "fsw/navigation/sequencer.hpp"
#include "fsw/planning/obstacle_extractor.hpp"
#include "fsw/planning/planner.hpp"
#include "fsw/rangemap/range_map.hpp"
#include "fsw/rangemap/range_map_stage.hpp"
#include "fsw/reactive/reactive.hpp"
#include "fsw/registration/registration_stage.hpp"
#include "fsw/sched/scheduler.hpp"
#include "fsw/telemetry/downlink.hpp"
#include "host_sim/sim/simulator.hpp"
#include "host_sim/sim_devices.hpp"

namespace rovernav::topology {

// Devices: the simulated stereo cameras, motor drives and wheel encoders.
extern hostsim::SimFrameGrabber cameras;
extern hostsim::SimMotorDrive motors;
extern hostsim::SimWheelEncoders encoders;
extern hostsim::SimSerialLink link;  //!< commands in, telemetry out: the ground is in-process

// Buffers the stages share.
extern rangemap::FlightRangeMap range_maps[2];  //!< the latest map and the vision reference
//! The acquired pair and the range-map and registration stages' working arrays, overlaid.
extern navigation::PipelineScratch pipeline_scratch;
extern platform::ScratchOwner pipeline_scratch_owner;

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
extern navigation::Sequencer sequencer;           //!< the iteration's state machine
extern health::FaultProtection fault_protection;  //!< the fault table and safe mode
// The link: commands in, telemetry out (fsw/commanding, fsw/telemetry).
extern commanding::KeyTable command_keys;  //!< loaded by whoever runs the board
extern commanding::CommandQueue command_queue;
extern commanding::CommandIngest command_ingest;
extern commanding::CommandDispatcher command_dispatcher;  //!< the background job
extern commanding::Housekeeper housekeeper;
extern telemetry::TelemetryQueue telemetry_queue;
extern telemetry::Downlink downlink;

//! Attaches the devices to `world` (null: none, the hardware is absent), connects every
//! component and configures the tick components and the schedule, measured with `clock`. The
//! sequencer is configured per mission by the caller.
bool configure(sim::Simulator* world, sched::ClockFn clock);

//! Detaches the devices from the world (before the world goes).
//! The link is emptied too.
void detach();

}  // namespace rovernav::topology
