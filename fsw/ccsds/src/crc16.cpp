#include "fsw/ccsds/crc16.hpp"

namespace rovernav::ccsds {

namespace {
constexpr std::array<std::uint16_t, 256> kTable = make_crc16_table();
static_assert(kTable[1] == 0x1021, "the table is of polynomial 0x1021");
}  // namespace

std::uint16_t crc16_ccitt(const std::uint8_t* data, std::size_t size, std::uint16_t crc) {
  for (std::size_t i = 0; i < size; ++i) {
    const auto index = static_cast<std::uint8_t>((crc >> 8) ^ data[i]);
    crc = static_cast<std::uint16_t>((crc << 8) ^ kTable[index]);
  }
  return crc;
}

}  // namespace rovernav::ccsds
