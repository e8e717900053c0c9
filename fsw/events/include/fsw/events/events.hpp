#pragma once
// The system event log and the id ranges of the components. Each component numbers its own
// events from its base (base + 1, base + 2, ...), declared in its own header.
#include <cstdint>

#include "fsw/config/config.hpp"
#include "platform/event_log.hpp"

namespace rovernav::events {

using SystemEventLog = platform::EventLog<config::kEventLogCapacity>;

//! The one event log of the flight software.
SystemEventLog& log();

//! Raises an event in the system log.
inline void raise(std::uint16_t id, platform::Severity severity, std::int32_t arg0 = 0,
                  std::int32_t arg1 = 0) {
  log().raise(id, severity, arg0, arg1);
}

//! Base ids, one block of 256 per component.
enum Base : std::uint16_t {
  kLocalisationBase = 0x0100,
  kSchedulerBase = 0x0200,
  kHeartbeatBase = 0x0300,
  kRangeMapBase = 0x0400,
  kRegistrationBase = 0x0500,
  kEstimationBase = 0x0600,
  kPlanningBase = 0x0700,
  kMotionBase = 0x0800,
  kNavigationBase = 0x0900,
  kCommandBase = 0x0A00,
  kTelemetryBase = 0x0B00,
  kHealthBase = 0x0C00,
  kGuidanceBase = 0x0D00,
};

}  // namespace rovernav::events

namespace rovernav::events {
//! Writes every held event to the platform console, oldest first, one line each:
//! `EVENT seq=<n> t_ns=<time> sev=<SEVERITY> id=0x<id> arg0=<a> arg1=<b>`, then a summary line.
void dump_to_console();
}  // namespace rovernav::events
