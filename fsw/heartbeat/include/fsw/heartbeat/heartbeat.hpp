#pragma once
// Heartbeat: proves the tick is alive by raising an event every `period_runs` runs.
#include <cstdint>

#include "fsw/events/events.hpp"
#include "fsw/sched/scheduler.hpp"

namespace rovernav::heartbeat {

enum EventId : std::uint16_t {
  kEventBeat = events::kHeartbeatBase + 1,  //!< arg0 beat number, arg1 tick
};

struct Config {
  std::uint32_t period_runs;  //!< runs between beats, >= 1
};

class Heartbeat final : public sched::Task {
 public:
  Heartbeat() = default;
  //! False (and unconfigured) when period_runs is 0.
  bool configure(const Config& config);
  void run(std::uint32_t tick) override;
  std::uint32_t beats() const { return beats_; }

 private:
  Config config_{0};
  bool configured_ = false;
  std::uint32_t runs_ = 0;
  std::uint32_t beats_ = 0;
};

}  // namespace rovernav::heartbeat
