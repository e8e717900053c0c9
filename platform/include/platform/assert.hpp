#pragma once
// Assertions are for programmer errors only; input and device faults return a status.
#include <cstdint>

namespace rovernav::platform {

//! What the fatal handler records before it halts.
struct FatalRecord {
  const char* file;
  std::int32_t line;
  const char* reason;
  std::uint32_t count;  //!< fatal calls since boot (more than one means a fault while halting)
};

//! Records file, line and reason, reports them, then halts (board) or aborts (host).
[[noreturn]] void fatal(const char* file, std::int32_t line, const char* reason);

//! The last record written by fatal(); count is 0 when fatal() was never called.
const FatalRecord& last_fatal();

}  // namespace rovernav::platform

//! Checks a programmer invariant in every build type; on failure calls platform::fatal.
#define RN_ASSERT(cond) \
  ((cond) ? static_cast<void>(0) : ::rovernav::platform::fatal(__FILE__, __LINE__, #cond))
