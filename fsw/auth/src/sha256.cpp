#include "fsw/auth/sha256.hpp"

namespace rovernav::auth {

namespace {

// Section 4.2.2: the first 32 bits of the fractional parts of the cube roots of the first 64
// primes.
constexpr std::uint32_t kK[64] = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

// Section 5.3.3.
constexpr std::uint32_t kH0[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                  0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};

constexpr std::uint32_t rotr(std::uint32_t x, unsigned n) {
  return (x >> n) | (x << (32U - n));
}

// Section 4.1.2, eqs. (4.2)-(4.7).
constexpr std::uint32_t ch(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return (x & y) ^ (~x & z);
}
constexpr std::uint32_t maj(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return (x & y) ^ (x & z) ^ (y & z);
}
constexpr std::uint32_t big_sigma0(std::uint32_t x) {
  return rotr(x, 2) ^ rotr(x, 13) ^ rotr(x, 22);
}
constexpr std::uint32_t big_sigma1(std::uint32_t x) {
  return rotr(x, 6) ^ rotr(x, 11) ^ rotr(x, 25);
}
constexpr std::uint32_t small_sigma0(std::uint32_t x) {
  return rotr(x, 7) ^ rotr(x, 18) ^ (x >> 3);
}
constexpr std::uint32_t small_sigma1(std::uint32_t x) {
  return rotr(x, 17) ^ rotr(x, 19) ^ (x >> 10);
}

}  // namespace

void Sha256::reset() {
  for (std::size_t i = 0; i < 8; ++i) {
    state_[i] = kH0[i];
  }
  block_bytes_ = 0;
  message_bytes_ = 0;
}

void Sha256::compress(const std::uint8_t* block) {
  // Section 6.2.2: message schedule, then 64 rounds.
  std::uint32_t w[64];
  for (std::size_t t = 0; t < 16; ++t) {
    w[t] = (static_cast<std::uint32_t>(block[4 * t]) << 24) |
           (static_cast<std::uint32_t>(block[4 * t + 1]) << 16) |
           (static_cast<std::uint32_t>(block[4 * t + 2]) << 8) | block[4 * t + 3];
  }
  for (std::size_t t = 16; t < 64; ++t) {
    w[t] = small_sigma1(w[t - 2]) + w[t - 7] + small_sigma0(w[t - 15]) + w[t - 16];
  }
  std::uint32_t v[8];
  for (std::size_t i = 0; i < 8; ++i) {
    v[i] = state_[i];
  }
  for (std::size_t t = 0; t < 64; ++t) {
    const std::uint32_t t1 = v[7] + big_sigma1(v[4]) + ch(v[4], v[5], v[6]) + kK[t] + w[t];
    const std::uint32_t t2 = big_sigma0(v[0]) + maj(v[0], v[1], v[2]);
    v[7] = v[6];
    v[6] = v[5];
    v[5] = v[4];
    v[4] = v[3] + t1;
    v[3] = v[2];
    v[2] = v[1];
    v[1] = v[0];
    v[0] = t1 + t2;
  }
  for (std::size_t i = 0; i < 8; ++i) {
    state_[i] += v[i];
  }
}

void Sha256::update(const std::uint8_t* data, std::size_t size) {
  if (data == nullptr) {
    return;
  }
  message_bytes_ += size;
  for (std::size_t i = 0; i < size; ++i) {
    block_[block_bytes_++] = data[i];
    if (block_bytes_ == kSha256BlockBytes) {
      compress(block_);
      block_bytes_ = 0;
    }
  }
}

void Sha256::finish(std::uint8_t* out) {
  const std::uint64_t bit_length = message_bytes_ * 8U;
  // Section 5.1.1: a 1 bit, zeros to 56 mod 64 bytes, then the 64-bit big-endian bit length.
  block_[block_bytes_++] = 0x80U;
  if (block_bytes_ > kSha256BlockBytes - 8U) {
    while (block_bytes_ < kSha256BlockBytes) {  // at most 7 bytes
      block_[block_bytes_++] = 0U;
    }
    compress(block_);
    block_bytes_ = 0;
  }
  while (block_bytes_ < kSha256BlockBytes - 8U) {  // at most 56 bytes
    block_[block_bytes_++] = 0U;
  }
  for (std::size_t i = 0; i < 8; ++i) {
    block_[kSha256BlockBytes - 1U - i] = static_cast<std::uint8_t>(bit_length >> (8U * i));
  }
  compress(block_);
  for (std::size_t i = 0; i < 8; ++i) {
    out[4 * i] = static_cast<std::uint8_t>(state_[i] >> 24);
    out[4 * i + 1] = static_cast<std::uint8_t>(state_[i] >> 16);
    out[4 * i + 2] = static_cast<std::uint8_t>(state_[i] >> 8);
    out[4 * i + 3] = static_cast<std::uint8_t>(state_[i]);
  }
  reset();
}

void sha256(const std::uint8_t* data, std::size_t size, std::uint8_t* out) {
  Sha256 hash;
  hash.update(data, size);
  hash.finish(out);
}

}  // namespace rovernav::auth
