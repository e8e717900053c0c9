#pragma once
// Critical sections: short, bounded regions that tick context cannot interrupt.
#include <cstdint>

namespace rovernav::platform {

//! Masks interrupts (board) or takes the global lock (posix); returns the previous state.
std::uint32_t critical_enter();

//! Restores the state returned by the matching critical_enter().
void critical_exit(std::uint32_t state);

//! Scoped critical section; nests.
class CriticalSection {
 public:
  CriticalSection() : state_(critical_enter()) {}
  ~CriticalSection() { critical_exit(state_); }
  CriticalSection(const CriticalSection&) = delete;
  CriticalSection& operator=(const CriticalSection&) = delete;

 private:
  std::uint32_t state_;
};

}  // namespace rovernav::platform
