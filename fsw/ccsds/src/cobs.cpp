#include "fsw/ccsds/cobs.hpp"

namespace rovernav::ccsds {

Status cobs_encode(const std::uint8_t* data, std::size_t size, std::uint8_t* out,
                   std::size_t capacity, std::size_t& written) {
  written = 0;
  if (size > config::kMaxPacketBytes) {
    return Status::kTooLong;
  }
  if (data == nullptr && size != 0U) {
    return Status::kFieldOutOfRange;
  }
  if (out == nullptr || capacity < cobs_max_encoded_bytes(size)) {
    return Status::kBufferTooSmall;
  }
  std::size_t code_at = 0;  // where the open block's code byte goes
  std::size_t next = 1;
  std::uint8_t code = 1;  // 1 + data bytes in the open block
  bool open = true;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] != 0U) {
      out[next++] = data[i];
      ++code;
    }
    if (data[i] == 0U || code == 0xFFU) {
      out[code_at] = code;
      code = 1;
      // A full block that ends the input needs no empty block after it.
      open = data[i] == 0U || i + 1U < size;
      code_at = next;
      if (open) {
        ++next;
      }
    }
  }
  if (open) {
    out[code_at] = code;
  }
  out[next++] = kFrameDelimiter;
  written = next;
  return Status::kOk;
}

void CobsDecoder::reset() {
  size_ = 0;
  frame_bytes_ = 0;
  remaining_ = 0;
  zero_pending_ = false;
  started_ = false;
  discarding_ = false;
}

bool CobsDecoder::append(std::uint8_t byte) {
  if (size_ >= config::kMaxPacketBytes) {
    discarding_ = true;
    return false;
  }
  buffer_[size_++] = byte;
  return true;
}

CobsDecoder::Feed CobsDecoder::end_frame() {
  const bool bad = discarding_ || remaining_ != 0U;
  const std::size_t decoded = size_;
  reset();
  if (bad) {
    ++bad_frames_;
    return Feed::kBadFrame;
  }
  frame_bytes_ = decoded;
  ++frames_;
  return Feed::kFrame;
}

CobsDecoder::Feed CobsDecoder::feed(std::uint8_t byte) {
  frame_bytes_ = 0;
  if (byte == kFrameDelimiter) {
    return started_ ? end_frame() : Feed::kPending;
  }
  started_ = true;
  if (discarding_) {
    return Feed::kPending;
  }
  if (remaining_ == 0U) {
    // A code byte: the previous block's implied zero is real now that another block follows.
    if (zero_pending_ && !append(0U)) {
      return Feed::kPending;
    }
    remaining_ = static_cast<std::uint8_t>(byte - 1U);
    zero_pending_ = byte != 0xFFU;
    return Feed::kPending;
  }
  if (append(byte)) {
    --remaining_;
  }
  return Feed::kPending;
}

}  // namespace rovernav::ccsds
