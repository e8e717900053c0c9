#include "fsw/auth/replay_window.hpp"

namespace rovernav::auth {

ReplayStatus ReplayWindow::check(std::uint16_t key_id, std::uint32_t sequence) const {
  if (key_id >= config::kMaxAuthKeyIds) {
    return ReplayStatus::kUnknownKey;
  }
  if (seen_[key_id] && sequence <= last_[key_id]) {
    return ReplayStatus::kReplayed;
  }
  return ReplayStatus::kFresh;
}

ReplayStatus ReplayWindow::accept(std::uint16_t key_id, std::uint32_t sequence) {
  const ReplayStatus status = check(key_id, sequence);
  if (status != ReplayStatus::kFresh) {
    ++refusals_;
    return status;
  }
  last_[key_id] = sequence;
  seen_[key_id] = true;
  return status;
}

bool ReplayWindow::forget(std::uint16_t key_id) {
  if (key_id >= config::kMaxAuthKeyIds) {
    return false;
  }
  last_[key_id] = 0;
  seen_[key_id] = false;
  return true;
}

}  // namespace rovernav::auth
