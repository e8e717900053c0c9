#pragma once
// Bang-bang motor drives: each side of the skid-steer rover is forward, reverse or off.
#include <cstdint>

#include "hal/status.hpp"

namespace rovernav::hal {

enum class Side : std::uint8_t { kLeft = 0, kRight = 1 };
enum class Drive : std::uint8_t { kOff = 0, kForward = 1, kReverse = 2 };

//! Device interface; backends are static objects chosen by the board.
class MotorDrive {
 public:
  //! Switches one side's motors; takes effect at once.
  virtual Status set(Side side, Drive drive) = 0;

 protected:
  ~MotorDrive() = default;
};

}  // namespace rovernav::hal
