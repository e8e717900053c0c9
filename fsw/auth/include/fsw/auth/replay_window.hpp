#pragma once
// Anti-replay (CCSDS 355.0-B SDLS, the anti-replay sequence number): per key id, a command's
// 32-bit sequence number must exceed the last one accepted. The number does not wrap: after
// 0xFFFFFFFF the key must be renewed (forget()), since a wrap would re-open old numbers.
#include <cstddef>
#include <cstdint>

#include "fsw/config/link_config.hpp"

namespace rovernav::auth {

//! Verdict on one sequence number.
enum class ReplayStatus : std::uint8_t {
  kFresh = 0,   //!< above the last accepted number (or the first for this key)
  kReplayed,    //!< equal to or below the last accepted number
  kUnknownKey,  //!< key id >= config::kMaxAuthKeyIds
};

//! The last accepted sequence number of each key id.
class ReplayWindow {
 public:
  ReplayWindow() = default;
  //! The verdict on `sequence` for `key_id`, without changing anything.
  ReplayStatus check(std::uint16_t key_id, std::uint32_t sequence) const;
  //! check(), and on kFresh records `sequence` as the last accepted number.
  ReplayStatus accept(std::uint16_t key_id, std::uint32_t sequence);
  //! Clears one key's history (a new key was loaded); false for an unknown key id.
  bool forget(std::uint16_t key_id);
  //! The number of refusals (replayed or unknown key) since construction.
  std::uint32_t refusals() const { return refusals_; }

 private:
  std::uint32_t last_[config::kMaxAuthKeyIds] = {};
  bool seen_[config::kMaxAuthKeyIds] = {};
  std::uint32_t refusals_ = 0;
};

}  // namespace rovernav::auth
