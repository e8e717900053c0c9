#pragma once
// A non-blocking byte link (commands in, telemetry out).
#include <cstddef>
#include <cstdint>

namespace rovernav::hal {

//! Device interface; backends are static objects chosen by the board.
class SerialLink {
 public:
  //! Queues up to `length` bytes for sending; returns how many were accepted (maybe 0).
  virtual std::size_t write(const std::uint8_t* data, std::size_t length) = 0;
  //! Takes up to `capacity` received bytes; returns how many (0 when none are waiting).
  virtual std::size_t read(std::uint8_t* data, std::size_t capacity) = 0;

 protected:
  ~SerialLink() = default;
};

}  // namespace rovernav::hal
