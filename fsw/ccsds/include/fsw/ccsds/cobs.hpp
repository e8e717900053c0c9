#pragma once
// Consistent Overhead Byte Stuffing (Cheshire and Baker, IEEE/ACM ToN 7(2), 1999) for byte
// links: a frame holds no 0x00 but its trailing delimiter, so a receiver that lost or misread a
// byte resynchronises at the next 0x00. One frame carries one space packet.
#include <cstddef>
#include <cstdint>

#include "fsw/ccsds/status.hpp"
#include "fsw/config/link_config.hpp"

namespace rovernav::ccsds {

constexpr std::uint8_t kFrameDelimiter = 0x00;  //!< ends every frame

//! Worst-case encoded bytes of `size` input bytes, the trailing delimiter included.
constexpr std::size_t cobs_max_encoded_bytes(std::size_t size) {
  return size + size / 254U + 2U;
}
static_assert(cobs_max_encoded_bytes(config::kMaxPacketBytes) == config::kMaxFrameBytes,
              "link_config's frame capacity is the COBS bound of a packet");

//! Encodes `data` and its 0x00 delimiter into `out`; sets `written` (0 on refusal).
Status cobs_encode(const std::uint8_t* data, std::size_t size, std::uint8_t* out,
                   std::size_t capacity, std::size_t& written);

//! Streaming decoder fed one received byte at a time; frames up to config::kMaxPacketBytes.
class CobsDecoder {
 public:
  //! What one byte completed.
  enum class Feed : std::uint8_t {
    kPending,   //!< inside a frame, or an idle delimiter
    kFrame,     //!< a frame ended: frame() and frame_bytes() hold it until the next feed()
    kBadFrame,  //!< a frame ended truncated, overlong or malformed; counted in bad_frames()
  };

  CobsDecoder() = default;
  //! Takes the next byte from the link.
  Feed feed(std::uint8_t byte);
  //! Forgets any partial frame (the counters stay).
  void reset();
  //! The last decoded frame, valid only right after feed() returned kFrame.
  const std::uint8_t* frame() const { return buffer_; }
  //! Bytes of the last decoded frame, 0 unless feed() just returned kFrame.
  std::size_t frame_bytes() const { return frame_bytes_; }
  //! Frames decoded since construction.
  std::uint32_t frames() const { return frames_; }
  //! Frames refused since construction.
  std::uint32_t bad_frames() const { return bad_frames_; }

 private:
  bool append(std::uint8_t byte);
  Feed end_frame();

  std::uint8_t buffer_[config::kMaxPacketBytes] = {};
  std::size_t size_ = 0;
  std::size_t frame_bytes_ = 0;
  std::uint8_t remaining_ = 0;  // data bytes left in the current block
  bool zero_pending_ = false;   // the current block ends in an implied 0x00 if another follows
  bool started_ = false;        // a non-delimiter byte arrived since the last delimiter
  bool discarding_ = false;     // this frame is already bad; skip to the next delimiter
  std::uint32_t frames_ = 0;
  std::uint32_t bad_frames_ = 0;
};

}  // namespace rovernav::ccsds
