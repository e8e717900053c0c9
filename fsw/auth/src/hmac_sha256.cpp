#include "fsw/auth/hmac_sha256.hpp"

namespace rovernav::auth {

void HmacSha256::start(const std::uint8_t* key, std::size_t key_bytes) {
  std::uint8_t block_key[kSha256BlockBytes] = {};
  if (key_bytes > kSha256BlockBytes) {
    sha256(key, key_bytes, block_key);
  } else if (key != nullptr) {
    for (std::size_t i = 0; i < key_bytes; ++i) {
      block_key[i] = key[i];
    }
  }
  std::uint8_t inner_pad[kSha256BlockBytes];
  for (std::size_t i = 0; i < kSha256BlockBytes; ++i) {
    inner_pad[i] = static_cast<std::uint8_t>(block_key[i] ^ 0x36U);
    outer_pad_[i] = static_cast<std::uint8_t>(block_key[i] ^ 0x5CU);
  }
  inner_.reset();
  inner_.update(inner_pad, sizeof(inner_pad));
}

void HmacSha256::finish(std::uint8_t* out) {
  std::uint8_t inner_digest[kSha256DigestBytes];
  inner_.finish(inner_digest);
  Sha256 outer;
  outer.update(outer_pad_, sizeof(outer_pad_));
  outer.update(inner_digest, sizeof(inner_digest));
  outer.finish(out);
}

void hmac_sha256(const std::uint8_t* key, std::size_t key_bytes, const std::uint8_t* message,
                 std::size_t message_bytes, std::uint8_t* out) {
  HmacSha256 mac;
  mac.start(key, key_bytes);
  mac.update(message, message_bytes);
  mac.finish(out);
}

void hmac_sha256_128(const std::uint8_t* key, std::size_t key_bytes, const std::uint8_t* message,
                     std::size_t message_bytes, std::uint8_t* out) {
  std::uint8_t full[kHmacSha256Bytes];
  hmac_sha256(key, key_bytes, message, message_bytes, full);
  for (std::size_t i = 0; i < kTruncatedTagBytes; ++i) {
    out[i] = full[i];
  }
}

bool tags_equal(const std::uint8_t* a, const std::uint8_t* b, std::size_t size) {
  // Accumulate every difference; no early exit, so timing says nothing about the tag.
  std::uint8_t diff = 0;
  for (std::size_t i = 0; i < size; ++i) {
    diff = static_cast<std::uint8_t>(diff | (a[i] ^ b[i]));
  }
  return diff == 0U;
}

}  // namespace rovernav::auth
