#include "fsw/heartbeat/heartbeat.hpp"

#include "platform/assert.hpp"

namespace rovernav::heartbeat {

bool Heartbeat::configure(const Config& config) {
  configured_ = config.period_runs >= 1U;
  if (configured_) {
    config_ = config;
  }
  return configured_;
}

void Heartbeat::run(std::uint32_t tick) {
  RN_ASSERT(configured_);
  ++runs_;
  if (runs_ % config_.period_runs == 0U) {
    ++beats_;
    events::raise(kEventBeat, platform::Severity::kInfo, static_cast<std::int32_t>(beats_),
                  static_cast<std::int32_t>(tick));
  }
}

}  // namespace rovernav::heartbeat
