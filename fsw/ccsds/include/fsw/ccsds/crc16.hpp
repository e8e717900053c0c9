#pragma once
// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no xorout): the packet error
// control of ECSS-E-ST-70-41C (PUS) annex B.1, computed over the whole packet before the trailer.
#include <array>
#include <cstddef>
#include <cstdint>

namespace rovernav::ccsds {

constexpr std::uint16_t kCrc16Init = 0xFFFF;  //!< the CCITT-FALSE initial register

//! The 256-entry table of the MSB-first CRC with polynomial 0x1021, built at compile time.
constexpr std::array<std::uint16_t, 256> make_crc16_table() {
  std::array<std::uint16_t, 256> table{};
  for (std::size_t byte = 0; byte < 256; ++byte) {
    auto reg = static_cast<std::uint16_t>(byte << 8);
    for (int bit = 0; bit < 8; ++bit) {
      reg = static_cast<std::uint16_t>((reg & 0x8000U) != 0U ? (reg << 1) ^ 0x1021U : reg << 1);
    }
    table[byte] = reg;
  }
  return table;
}

//! CRC of `size` bytes continuing from `crc` (kCrc16Init for a new message).
std::uint16_t crc16_ccitt(const std::uint8_t* data, std::size_t size,
                          std::uint16_t crc = kCrc16Init);

}  // namespace rovernav::ccsds
