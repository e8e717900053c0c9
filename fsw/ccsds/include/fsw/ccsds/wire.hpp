#pragma once
// Big-endian field writer and reader over caller buffers, the byte order CCSDS puts on the wire
// (CCSDS 133.0-B-2 section 1.6). A write past the end or a read past the end sets a sticky flag
// and leaves the buffer alone, so a layout is encoded or decoded with one check at its end.
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace rovernav::ccsds {

//! Appends big-endian fields to `out[0, capacity)`.
class WireWriter {
 public:
  WireWriter(std::uint8_t* out, std::size_t capacity) : out_(out), capacity_(capacity) {}

  void u8(std::uint8_t v) { put(v, 1); }
  void u16(std::uint16_t v) { put(v, 2); }
  void u32(std::uint32_t v) { put(v, 4); }
  void u64(std::uint64_t v) { put(v, 8); }
  void i16(std::int16_t v) { put(static_cast<std::uint16_t>(v), 2); }
  void i32(std::int32_t v) { put(static_cast<std::uint32_t>(v), 4); }
  //! IEEE 754 binary32, its bits big-endian.
  void f32(float v) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    put(bits, 4);
  }
  //! IEEE 754 binary64, its bits big-endian.
  void f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    put(bits, 8);
  }
  //! `size` raw bytes.
  void bytes(const std::uint8_t* data, std::size_t size) {
    if (overflow_ || size > capacity_ - written_) {
      overflow_ = true;
      return;
    }
    std::memcpy(out_ + written_, data, size);
    written_ += size;
  }

  //! Bytes written so far.
  std::size_t written() const { return written_; }
  //! True once a field did not fit (nothing after it was written).
  bool overflow() const { return overflow_; }

 private:
  void put(std::uint64_t v, std::size_t size) {
    if (overflow_ || size > capacity_ - written_) {
      overflow_ = true;
      return;
    }
    for (std::size_t i = 0; i < size; ++i) {
      out_[written_ + i] = static_cast<std::uint8_t>(v >> (8U * (size - 1U - i)));
    }
    written_ += size;
  }

  std::uint8_t* out_;
  std::size_t capacity_;
  std::size_t written_ = 0;
  bool overflow_ = false;
};

//! Takes big-endian fields from `in[0, size)`; a field past the end reads as 0 and sets short().
class WireReader {
 public:
  WireReader(const std::uint8_t* in, std::size_t size) : in_(in), size_(size) {}

  std::uint8_t u8() { return static_cast<std::uint8_t>(get(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(get(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(get(4)); }
  std::uint64_t u64() { return get(8); }
  std::int16_t i16() { return static_cast<std::int16_t>(static_cast<std::uint16_t>(get(2))); }
  std::int32_t i32() { return static_cast<std::int32_t>(static_cast<std::uint32_t>(get(4))); }
  float f32() {
    const auto bits = static_cast<std::uint32_t>(get(4));
    float v = 0.0F;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  double f64() {
    const std::uint64_t bits = get(8);
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  //! Copies `size` raw bytes to `out` (zeros when they are not all there).
  void bytes(std::uint8_t* out, std::size_t size) {
    if (short_ || size > size_ - read_) {
      short_ = true;
      std::memset(out, 0, size);
      return;
    }
    std::memcpy(out, in_ + read_, size);
    read_ += size;
  }

  //! Bytes consumed so far.
  std::size_t consumed() const { return read_; }
  //! Bytes not yet read.
  std::size_t remaining() const { return short_ ? 0U : size_ - read_; }
  //! True once a field ran past the end of the input.
  bool short_read() const { return short_; }

 private:
  std::uint64_t get(std::size_t size) {
    if (short_ || size > size_ - read_) {
      short_ = true;
      return 0;
    }
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < size; ++i) {
      v = (v << 8U) | in_[read_ + i];
    }
    read_ += size;
    return v;
  }

  const std::uint8_t* in_;
  std::size_t size_;
  std::size_t read_ = 0;
  bool short_ = false;
};

}  // namespace rovernav::ccsds
