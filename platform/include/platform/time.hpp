#pragma once
// Monotonic time, the one clock every component reads.
#include <cstdint>

namespace rovernav::platform {

//! Nanoseconds since boot; never goes backwards. On the emulated board under
//! `-icount shift=0` one virtual nanosecond is one instruction.
std::uint64_t monotonic_ns();

}  // namespace rovernav::platform
