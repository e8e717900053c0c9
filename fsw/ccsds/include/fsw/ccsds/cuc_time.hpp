#pragma once
// CCSDS unsegmented time code (CUC, CCSDS 301.0-B-4 section 3.2) as the packet secondary header:
// 4 bytes of coarse seconds and 2 bytes of fine time in units of 1/65536 s, big-endian, epoch the
// board's time zero. The P-field is implicit (agency-defined, fixed for every packet).
#include <cstddef>
#include <cstdint>

#include "fsw/ccsds/status.hpp"

namespace rovernav::ccsds {

constexpr std::size_t kCucBytes = 6;  //!< 4 coarse + 2 fine bytes

//! A CUC time: whole seconds and the fraction of the next second in 1/65536 s.
struct CucTime {
  std::uint32_t coarse_s = 0;   //!< whole seconds since the board's epoch
  std::uint16_t fine_2e16 = 0;  //!< fraction of a second, 1/65536 s units
};

//! Truncates nanosecond board time to CUC; kTimeOutOfRange past 2^32 s.
Status cuc_from_board_ns(std::uint64_t board_ns, CucTime& out);

//! The earliest nanosecond that maps back to `time` (rounds the fine part up to whole ns).
std::uint64_t cuc_to_board_ns(const CucTime& time);

//! Writes the 6 bytes of `time` to `out`; kBufferTooSmall below kCucBytes.
Status encode_cuc(const CucTime& time, std::uint8_t* out, std::size_t capacity);

//! Reads 6 CUC bytes; kTooShort below kCucBytes.
Status decode_cuc(const std::uint8_t* bytes, std::size_t size, CucTime& out);

}  // namespace rovernav::ccsds
