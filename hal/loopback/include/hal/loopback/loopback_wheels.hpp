#pragma once
// Loopback drivetrain: a motor-drive and wheel-encoder backend pair for a board without wheels.
// Each side's encoders count at a fixed rate in the direction its motors are driven, with no slip,
// so that the flight software's bang-bang steps complete on a bare board (the emulated one).
#include <cstdint>

#include "hal/motor_drive.hpp"
#include "hal/wheel_encoders.hpp"

namespace rovernav::hal {

class LoopbackWheels final : public MotorDrive, public WheelEncoders {
 public:
  //! `counts_per_s` is the encoder rate of a driven wheel; time comes from platform::monotonic_ns.
  explicit LoopbackWheels(std::uint32_t counts_per_s) : counts_per_s_(counts_per_s) {}

  Status set(Side side, Drive drive) override;
  Status read(EncoderSample* sample) override;

 private:
  std::int32_t side_counts(int side, std::uint64_t now_ns) const;

  std::uint32_t counts_per_s_;
  Drive drive_[2] = {Drive::kOff, Drive::kOff};
  std::uint64_t since_ns_[2] = {0, 0};
  std::int32_t base_counts_[2] = {0, 0};
};

}  // namespace rovernav::hal
