#pragma once
// Why a space-packet encoder or decoder refused its input; every refusal has its own value.
#include <cstdint>

namespace rovernav::ccsds {

//! Outcome of an encode or decode; kOk is the only success.
enum class Status : std::uint8_t {
  kOk = 0,             //!< done
  kBufferTooSmall,     //!< the caller's output buffer cannot hold the result
  kFieldOutOfRange,    //!< a header field exceeds its bit width (APID, count, flags, length)
  kTooLong,            //!< larger than config::kMaxPacketBytes
  kTooShort,           //!< fewer bytes than the headers and trailer need
  kBadVersion,         //!< packet version number is not 0
  kLengthMismatch,     //!< the packet data length field disagrees with the bytes received
  kNoSecondaryHeader,  //!< secondary-header flag clear: no time, so not one of ours
  kSegmented,          //!< sequence flags other than 0b11 (segmentation is not supported)
  kBadCrc,             //!< the CRC-16 trailer does not match the packet
  kTimeOutOfRange,     //!< board time beyond the 32-bit coarse seconds of CUC
};

}  // namespace rovernav::ccsds
