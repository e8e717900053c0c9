#pragma once
// The host-sim topology: the flight components as one host process. Devices are null backends
// until a simulator (tools/bench) supplies its own.
#include "fsw/heartbeat/heartbeat.hpp"
#include "fsw/sched/scheduler.hpp"

namespace rovernav::topology {

extern sched::Scheduler scheduler;
extern heartbeat::Heartbeat heartbeat;

//! Configures every component and the schedule; false when any configuration is rejected.
bool configure();

}  // namespace rovernav::topology
