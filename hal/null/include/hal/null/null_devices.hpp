#pragma once
// Null backends: devices that are absent. They answer every call with a defined, harmless result
// so that a board or a test can run without the hardware.
#include "hal/frame_grabber.hpp"
#include "hal/motor_drive.hpp"
#include "hal/serial_link.hpp"
#include "hal/wheel_encoders.hpp"

namespace rovernav::hal {

//! No camera: every acquisition times out and leaves the buffers untouched.
class NullFrameGrabber final : public FrameGrabber {
 public:
  Status acquire(std::uint8_t* left, std::uint8_t* right, std::size_t capacity_bytes,
                 FrameInfo* info) override;
  std::uint32_t attempts() const { return attempts_; }

 private:
  std::uint32_t attempts_ = 0;
};

//! No motors: accepts every command and remembers the last one per side.
class NullMotorDrive final : public MotorDrive {
 public:
  Status set(Side side, Drive drive) override;
  Drive last(Side side) const { return last_[static_cast<int>(side)]; }
  std::uint32_t commands() const { return commands_; }

 private:
  Drive last_[2] = {Drive::kOff, Drive::kOff};
  std::uint32_t commands_ = 0;
};

//! No encoders: the wheels never turn (all counts zero), status ok.
class NullWheelEncoders final : public WheelEncoders {
 public:
  Status read(EncoderSample* sample) override;
};

//! No link: writes are discarded (and counted), nothing is ever received.
class NullSerialLink final : public SerialLink {
 public:
  std::size_t write(const std::uint8_t* data, std::size_t length) override;
  std::size_t read(std::uint8_t* data, std::size_t capacity) override;
  std::size_t bytes_discarded() const { return discarded_; }

 private:
  std::size_t discarded_ = 0;
};

}  // namespace rovernav::hal
