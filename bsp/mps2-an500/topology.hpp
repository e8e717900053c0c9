#pragma once
// The mps2-an500 topology: every component instance of the image, static, in one place.
#include "board.hpp"
#include "fsw/camera/cahvor.hpp"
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

namespace rovernav::topology {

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
// The link on UART1: commands in, telemetry out (fsw/commanding, fsw/telemetry).
extern bsp::Uart1Link link;
extern commanding::KeyTable command_keys;  //!< empty until a key is provisioned
extern commanding::CommandQueue command_queue;
extern commanding::CommandIngest command_ingest;
extern commanding::CommandDispatcher command_dispatcher;  //!< the background job
extern commanding::Housekeeper housekeeper;
extern telemetry::TelemetryQueue telemetry_queue;
extern telemetry::Downlink downlink;
extern camera::Cahvor left_camera;  //!< the stereo pair's models (nominal until calibrated)
extern camera::Cahvor right_camera;

//! Runs the built-in tests, then connects and configures every component and the schedule for
//! `mode` (a reactive roam; idle in safe mode); false when a test fails or a configuration is
//! rejected.
bool configure(navigation::Mode mode);

}  // namespace rovernav::topology
