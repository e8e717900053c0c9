#include "hal/status.hpp"

namespace rovernav::hal {

const char* status_name(Status status) {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kTimeout:
      return "timeout";
    case Status::kBadFrame:
      return "bad_frame";
    case Status::kFault:
      return "fault";
    case Status::kInvalidArgument:
      return "invalid_argument";
  }
  return "?";
}

}  // namespace rovernav::hal
