#pragma once
// SHA-256 (FIPS 180-4 section 6.2) over caller buffers, incremental, with no heap.
#include <cstddef>
#include <cstdint>

namespace rovernav::auth {

constexpr std::size_t kSha256DigestBytes = 32;  //!< 256-bit digest
constexpr std::size_t kSha256BlockBytes = 64;   //!< 512-bit message block

//! Incremental SHA-256: reset(), update() any number of times, finish() once.
class Sha256 {
 public:
  Sha256() { reset(); }
  //! Starts a new message (the initial hash value H(0) of section 5.3.3).
  void reset();
  //! Appends `size` bytes of message; `data` may be null only when `size` is 0.
  void update(const std::uint8_t* data, std::size_t size);
  //! Pads (section 5.1.1), writes the 32-byte digest to `out`, and resets.
  void finish(std::uint8_t* out);

 private:
  void compress(const std::uint8_t* block);

  std::uint32_t state_[8] = {};
  std::uint8_t block_[kSha256BlockBytes] = {};
  std::size_t block_bytes_ = 0;
  std::uint64_t message_bytes_ = 0;
};

//! The digest of `data[0, size)` into the 32 bytes at `out`.
void sha256(const std::uint8_t* data, std::size_t size, std::uint8_t* out);

}  // namespace rovernav::auth
