#pragma once
// The command dispatcher: the board's background job. At every stage boundary of the navigation
// iteration (between two sequencer steps, never inside one) it executes the commands the ingest
// queued, in order, and acknowledges each as completed or failed; then it runs one sequencer
// step and reports what that step produced: a navigation record per iteration, a range map in
// chunks when one was requested (the rover waits, standing, before the next pair until the map
// is out), and a snapshot that the housekeeping tick task sends.
#include <cstddef>
#include <cstdint>

#include "fsw/commanding/command.hpp"
#include "fsw/commanding/ingest.hpp"
#include "fsw/estimation/estimator.hpp"
#include "fsw/guidance/guidance.hpp"
#include "fsw/localisation/localiser.hpp"
#include "fsw/navigation/sequencer.hpp"
#include "fsw/rangemap/range_map_stage.hpp"
#include "fsw/registration/registration_stage.hpp"
#include "fsw/sched/scheduler.hpp"
#include "fsw/telemetry/downlink.hpp"
#include "fsw/telemetry/packets.hpp"

namespace rovernav::commanding {

//! The components commands act on and report from (the topology's instances).
struct DispatcherPorts {
  navigation::Sequencer* sequencer;
  guidance::Guidance* guidance;
  estimation::Estimator* estimator;
  localisation::Localiser* localiser;
  rangemap::RangeMapStage* range_map;
  registration::RegistrationStage* registration;
  CommandIngest* ingest;
  CommandQueue* queue;
  telemetry::TelemetryQueue* telemetry;
};

//! Counters since boot.
struct DispatchStats {
  std::uint32_t completed;
  std::uint32_t failed;
  std::uint32_t records_sent;
  std::uint32_t map_chunks_sent;
};

class CommandDispatcher final : public sched::BackgroundJob {
 public:
  CommandDispatcher() = default;
  CommandDispatcher(const CommandDispatcher&) = delete;
  CommandDispatcher& operator=(const CommandDispatcher&) = delete;

  //! False when a port is missing.
  bool connect(const DispatcherPorts& ports);
  //! Pending commands, then one sequencer step, then its reports; true while more work waits.
  bool step() override;
  //! The latest housekeeping snapshot (navigation fields; the housekeeper adds the counters).
  telemetry::Housekeeping snapshot() const;
  //! True once when the mode or phase changed to idle since the last call: housekeeping is due.
  bool take_housekeeping_due();
  const DispatchStats& stats() const { return stats_; }

 private:
  void execute_pending();
  Reason execute(const Command& command);
  void report_record();
  bool send_map_chunks();
  void publish_snapshot();
  void list_obstacles();

  DispatcherPorts ports_{};
  bool connected_ = false;
  DispatchStats stats_{};
  std::uint32_t records_seen_ = 0;
  bool map_requested_ = false;  // the next record's map goes down
  bool map_streaming_ = false;  // chunks of map_ are going down
  const rangemap::RangeMap* map_ = nullptr;
  std::uint32_t map_iteration_ = 0;
  std::size_t map_next_point_ = 0;
  bool was_idle_ = true;
  bool housekeeping_due_ = false;
  telemetry::Housekeeping snapshot_{};
};

//! Counters the housekeeping packet carries besides the dispatcher's snapshot.
struct HousekeeperPorts {
  CommandDispatcher* dispatcher;
  const CommandIngest* ingest;
  const sched::Scheduler* scheduler;
  const telemetry::Downlink* downlink;
  telemetry::TelemetryQueue* telemetry;
};

//! The tick task that sends housekeeping every config::kHousekeepingPeriodTicks and when the
//! dispatcher says it is due (a mission began or ended).
class Housekeeper final : public sched::Task {
 public:
  bool connect(const HousekeeperPorts& ports);
  void run(std::uint32_t tick) override;

 private:
  HousekeeperPorts ports_{};
  bool connected_ = false;
};

}  // namespace rovernav::commanding
