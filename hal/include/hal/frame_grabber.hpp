#pragma once
// The stereo frame grabber: one synchronised left/right exposure per call.
#include <cstddef>
#include <cstdint>

#include "hal/status.hpp"

namespace rovernav::hal {

//! The flight cameras' format: 8-bit grey, row-major, no padding.
constexpr std::uint16_t kFrameWidthPx = 256;
constexpr std::uint16_t kFrameHeightPx = 243;
constexpr std::size_t kFrameBytes = std::size_t{kFrameWidthPx} * kFrameHeightPx;

//! What one acquisition produced.
struct FrameInfo {
  std::uint32_t frame_id;  //!< increments with every exposure, shared by both images
  std::uint16_t width_px;
  std::uint16_t height_px;
};

//! Device interface; backends are static objects chosen by the board.
class FrameGrabber {
 public:
  //! Exposes both cameras together and copies the pair into caller-owned buffers of
  //! `capacity_bytes` each. kOk, kTimeout (no frame came), kBadFrame (sync or size failed), or
  //! kInvalidArgument (buffers too small); on anything but kOk the buffers' content is undefined.
  virtual Status acquire(std::uint8_t* left, std::uint8_t* right, std::size_t capacity_bytes,
                         FrameInfo* info) = 0;

 protected:
  ~FrameGrabber() = default;
};

}  // namespace rovernav::hal
