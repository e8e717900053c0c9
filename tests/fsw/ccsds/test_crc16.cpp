#include "fsw/ccsds/crc16.hpp"

#include <cstddef>
#include <cstdint>

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;

TEST_GROUP(Crc16){};

TEST(Crc16, MatchesTheCheckValueOfCcittFalse) {
  // GIVEN the catalogue's check string
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  // WHEN its CRC is computed
  // THEN it is the CRC-16/CCITT-FALSE check value
  LONGS_EQUAL(0x29B1, ccsds::crc16_ccitt(check, sizeof(check)));
}

TEST(Crc16, OfNothingIsTheInitialValue) {
  // GIVEN no bytes THEN the register is untouched
  LONGS_EQUAL(0xFFFF, ccsds::crc16_ccitt(nullptr, 0));
}

TEST(Crc16, ContinuesAcrossSplitBuffers) {
  // GIVEN the check string in two parts
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  // WHEN the second part continues from the first's CRC
  const std::uint16_t first = ccsds::crc16_ccitt(check, 4);
  // THEN the result is the CRC of the whole
  LONGS_EQUAL(0x29B1, ccsds::crc16_ccitt(check + 4, 5, first));
}

TEST(Crc16, DetectsEverySingleBitFlip) {
  // GIVEN a 64-byte message with a mix of values
  std::uint8_t message[64];
  for (std::size_t i = 0; i < sizeof(message); ++i) {
    message[i] = static_cast<std::uint8_t>(i * 37U + 11U);
  }
  const std::uint16_t good = ccsds::crc16_ccitt(message, sizeof(message));
  // WHEN each of its 512 bits is flipped in turn
  std::size_t undetected = 0;
  for (std::size_t bit = 0; bit < sizeof(message) * 8U; ++bit) {
    message[bit / 8U] ^= static_cast<std::uint8_t>(1U << (bit % 8U));
    undetected += ccsds::crc16_ccitt(message, sizeof(message)) == good ? 1U : 0U;
    message[bit / 8U] ^= static_cast<std::uint8_t>(1U << (bit % 8U));
  }
  // THEN every flip changes the CRC
  LONGS_EQUAL(0, undetected);
}
