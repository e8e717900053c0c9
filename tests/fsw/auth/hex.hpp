#pragma once
// Test helper: bytes from a hexadecimal string literal.
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace rovernav::auth::test {

//! Writes the bytes of `hex` (two digits a byte) to `out`; returns their count.
inline std::size_t from_hex(const char* hex, std::uint8_t* out) {
  const auto nibble = [](char c) {
    return static_cast<std::uint8_t>(c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10);
  };
  const std::size_t n = std::strlen(hex) / 2U;
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = static_cast<std::uint8_t>((nibble(hex[2 * i]) << 4) | nibble(hex[2 * i + 1]));
  }
  return n;
}

}  // namespace rovernav::auth::test
