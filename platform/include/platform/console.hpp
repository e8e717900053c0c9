#pragma once
// The diagnostic console: the board's UART, or stdout on the host.
#include <cstddef>
#include <cstdint>

namespace rovernav::platform {

//! Writes bytes to the console, blocking until they are accepted.
void console_write(const char* text, std::size_t length);

//! Writes a NUL-terminated string.
void console_print(const char* text);

//! Writes a signed decimal integer.
void console_print_int(std::int64_t value);

//! Writes an unsigned decimal integer.
void console_print_uint(std::uint64_t value);

}  // namespace rovernav::platform
