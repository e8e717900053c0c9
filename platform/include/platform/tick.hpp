#pragma once
// The periodic tick that drives the scheduler.
#include <cstdint>

namespace rovernav::platform {

//! Called once per tick, in tick (interrupt) context on the board.
using TickHandler = void (*)(void* context);

//! Starts the tick with the given period; false when the period cannot be made.
bool tick_start(std::uint32_t period_ns, TickHandler handler, void* context);

//! Stops the tick; the handler is not called again.
void tick_stop();

//! Sleeps until the next interrupt. On posix the pending tick is delivered from here, so the
//! host runs tick work and background work on one thread, deterministically.
void wait_for_interrupt();

}  // namespace rovernav::platform
