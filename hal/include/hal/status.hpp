#pragma once
#include <cstdint>

namespace rovernav::hal {

//! Result of every device call; callers must use it.
enum class Status : std::uint8_t {
  kOk = 0,
  kTimeout = 1,          //!< the device did not answer in time
  kBadFrame = 2,         //!< the data arrived but failed its checks
  kFault = 3,            //!< the device reports a hardware fault
  kInvalidArgument = 4,  //!< the caller's request cannot be met (e.g. buffer too small)
};

//! Short lower-case name of a status ("ok").
const char* status_name(Status status);

}  // namespace rovernav::hal
