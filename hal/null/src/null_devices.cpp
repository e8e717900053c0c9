#include "hal/null/null_devices.hpp"

namespace rovernav::hal {

Status NullFrameGrabber::acquire(std::uint8_t* left, std::uint8_t* right,
                                 std::size_t capacity_bytes, FrameInfo* info) {
  ++attempts_;
  if (left == nullptr || right == nullptr || info == nullptr || capacity_bytes < kFrameBytes) {
    return Status::kInvalidArgument;
  }
  return Status::kTimeout;
}

Status NullMotorDrive::set(Side side, Drive drive) {
  last_[static_cast<int>(side)] = drive;
  ++commands_;
  return Status::kOk;
}

Status NullWheelEncoders::read(EncoderSample* sample) {
  if (sample == nullptr) {
    return Status::kInvalidArgument;
  }
  sample->counts.fill(0);
  return Status::kOk;
}

std::size_t NullSerialLink::write(const std::uint8_t* /*data*/, std::size_t length) {
  discarded_ += length;
  return length;
}

std::size_t NullSerialLink::read(std::uint8_t* /*data*/, std::size_t /*capacity*/) {
  return 0;
}

}  // namespace rovernav::hal
