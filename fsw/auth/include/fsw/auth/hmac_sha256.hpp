#pragma once
// HMAC-SHA-256 (RFC 2104, FIPS 198-1) over caller buffers, its 128-bit truncation (RFC 4231
// section 4.6 / RFC 2104 section 5: the leftmost bytes), and a constant-time tag comparison.
#include <cstddef>
#include <cstdint>

#include "fsw/auth/sha256.hpp"
#include "fsw/config/link_config.hpp"

namespace rovernav::auth {

constexpr std::size_t kHmacSha256Bytes = kSha256DigestBytes;       //!< the full 256-bit tag
constexpr std::size_t kTruncatedTagBytes = config::kAuthTagBytes;  //!< the 128-bit command tag
static_assert(kTruncatedTagBytes <= kHmacSha256Bytes, "a truncation cannot lengthen the tag");

//! Incremental HMAC-SHA-256: start(key), update() any number of times, finish() once.
class HmacSha256 {
 public:
  HmacSha256() = default;
  //! Keys the MAC; keys longer than a block are hashed first (RFC 2104 section 2).
  void start(const std::uint8_t* key, std::size_t key_bytes);
  //! Appends message bytes.
  void update(const std::uint8_t* data, std::size_t size) { inner_.update(data, size); }
  //! Writes the 32-byte tag to `out`; start() again before the next message.
  void finish(std::uint8_t* out);

 private:
  Sha256 inner_;
  std::uint8_t outer_pad_[kSha256BlockBytes] = {};
};

//! The 32-byte HMAC-SHA-256 of `message` under `key` into `out`.
void hmac_sha256(const std::uint8_t* key, std::size_t key_bytes, const std::uint8_t* message,
                 std::size_t message_bytes, std::uint8_t* out);

//! The leftmost kTruncatedTagBytes (16) of the HMAC-SHA-256 into `out`.
void hmac_sha256_128(const std::uint8_t* key, std::size_t key_bytes, const std::uint8_t* message,
                     std::size_t message_bytes, std::uint8_t* out);

//! True when `a` and `b` agree in all `size` bytes; its time does not depend on where they differ.
bool tags_equal(const std::uint8_t* a, const std::uint8_t* b, std::size_t size);

}  // namespace rovernav::auth
