#pragma once
// Dual 16-bit arithmetic on words of pixels: the Cortex-M7's DSP instructions where the target has
// them, the same integers by plain arithmetic elsewhere (the host).
#include <cstdint>

#if defined(__ARM_FEATURE_DSP)
#include <arm_acle.h>
#endif

namespace rovernav::stereo::dsp {

//! Pixels p[0..3] as one little-endian word.
inline std::uint32_t load_word(const std::uint8_t* p) {
#if defined(__ARM_FEATURE_DSP)
  std::uint32_t v;
  __builtin_memcpy(&v, p, 4);  // one unaligned load (the M7 allows it on normal memory)
  return v;
#else
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8U | std::uint32_t{p[2]} << 16U |
         std::uint32_t{p[3]} << 24U;
#endif
}

//! Bytes 0 and 2 of v as two halfwords (UXTB16).
inline std::uint32_t even_bytes(std::uint32_t v) {
#if defined(__ARM_FEATURE_DSP)
  return __uxtb16(v);
#else
  return v & 0x00FF00FFU;
#endif
}

//! Bytes 1 and 3 of v as two halfwords: UXTB16 with its built-in rotation, one instruction (GCC
//! does not fold a rotate into the intrinsic).
inline std::uint32_t odd_bytes(std::uint32_t v) {
#if defined(__ARM_FEATURE_DSP)
  std::uint32_t r;
  __asm__("uxtb16 %0, %1, ror #8" : "=r"(r) : "r"(v));
  return r;
#else
  return (v >> 8U) & 0x00FF00FFU;
#endif
}

//! acc + the sum of v's four bytes (USADA8 against zero).
inline std::uint32_t byte_sum(std::uint32_t v, std::uint32_t acc) {
#if defined(__ARM_FEATURE_DSP)
  return __usada8(v, 0U, acc);
#else
  return acc + (v & 0xFFU) + ((v >> 8U) & 0xFFU) + ((v >> 16U) & 0xFFU) + (v >> 24U);
#endif
}

//! acc + the products of the two halfword pairs (SMLAD; every lane here is below 2^15, so the
//! signed and unsigned products agree).
inline std::uint32_t dual_mac(std::uint32_t a, std::uint32_t b, std::uint32_t acc) {
#if defined(__ARM_FEATURE_DSP)
  return static_cast<std::uint32_t>(__smlad(a, b, static_cast<std::int32_t>(acc)));
#else
  return acc + (a & 0xFFFFU) * (b & 0xFFFFU) + (a >> 16U) * (b >> 16U);
#endif
}

//! The high halfwords of lo and hi as one word's low and high halfwords (PKHTB, which GCC does not
//! find by itself).
inline std::uint32_t high_halves(std::uint32_t lo, std::uint32_t hi) {
#if defined(__ARM_FEATURE_DSP)
  std::uint32_t r;
  __asm__("pkhtb %0, %1, %2, asr #16" : "=r"(r) : "r"(hi), "r"(lo));
  return r;
#else
  return (hi & 0xFFFF0000U) | (lo >> 16U);
#endif
}

//! acc + the product of the high halfwords (SMLATT).
inline std::uint32_t mac_high(std::uint32_t a, std::uint32_t b, std::uint32_t acc) {
#if defined(__ARM_FEATURE_DSP)
  return static_cast<std::uint32_t>(__smlatt(
      static_cast<std::int32_t>(a), static_cast<std::int32_t>(b), static_cast<std::int32_t>(acc)));
#else
  return acc + (a >> 16U) * (b >> 16U);
#endif
}

}  // namespace rovernav::stereo::dsp
