#pragma once
// Wheel encoders: cumulative signed counts of each wheel's own rotation (they cannot see slip).
// Counts per revolution are a rover constant in fsw/config.
#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/status.hpp"

namespace rovernav::hal {

//! Six wheels: indices 0..2 left side front to rear, 3..5 right side front to rear.
constexpr std::size_t kWheelCount = 6;
constexpr std::size_t kWheelsPerSide = kWheelCount / 2;

//! One sample of every wheel.
struct EncoderSample {
  std::array<std::int32_t, kWheelCount> counts;  //!< cumulative since power-on, + = forward
};

//! Device interface; backends are static objects chosen by the board.
class WheelEncoders {
 public:
  //! Latches all wheels at one instant. kOk, kTimeout or kFault (sample undefined then).
  virtual Status read(EncoderSample* sample) = 0;

 protected:
  ~WheelEncoders() = default;
};

}  // namespace rovernav::hal
