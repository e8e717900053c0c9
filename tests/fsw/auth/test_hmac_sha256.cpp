#include "fsw/auth/hmac_sha256.hpp"
#include "hex.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using auth::test::from_hex;

namespace {

//! One RFC 4231 test case: key and data as hex, the expected HMAC-SHA-256 as hex.
void check_case(const char* key_hex, const char* data_hex, const char* expected_hex) {
  static std::uint8_t key[256];
  static std::uint8_t data[256];
  std::uint8_t expected[auth::kHmacSha256Bytes];
  const std::size_t key_bytes = from_hex(key_hex, key);
  const std::size_t data_bytes = from_hex(data_hex, data);
  const std::size_t expected_bytes = from_hex(expected_hex, expected);
  std::uint8_t tag[auth::kHmacSha256Bytes] = {};
  auth::hmac_sha256(key, key_bytes, data, data_bytes, tag);
  MEMCMP_EQUAL(expected, tag, expected_bytes);
}

//! `count` copies of the byte `hex2` as a hex string in `out`.
const char* repeat(const char* hex2, std::size_t count, char* out) {
  for (std::size_t i = 0; i < count; ++i) {
    out[2 * i] = hex2[0];
    out[2 * i + 1] = hex2[1];
  }
  out[2 * count] = '\0';
  return out;
}

const char* ascii_hex(const char* text, char* out) {
  const char* digits = "0123456789abcdef";
  const std::size_t n = std::strlen(text);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    out[2 * i] = digits[c >> 4];
    out[2 * i + 1] = digits[c & 0x0F];
  }
  out[2 * n] = '\0';
  return out;
}

char g_key_hex[600];
char g_data_hex[600];

}  // namespace

TEST_GROUP(HmacSha256){};

TEST(HmacSha256, Rfc4231Case1) {
  // GIVEN a 20-byte key of 0x0b and "Hi There" WHEN MACed THEN RFC 4231's tag
  check_case(repeat("0b", 20, g_key_hex), ascii_hex("Hi There", g_data_hex),
             "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7");
}

TEST(HmacSha256, Rfc4231Case2ShortKey) {
  // GIVEN the key "Jefe", shorter than the tag WHEN MACed THEN RFC 4231's tag
  check_case(ascii_hex("Jefe", g_key_hex), ascii_hex("what do ya want for nothing?", g_data_hex),
             "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
}

TEST(HmacSha256, Rfc4231Case3) {
  // GIVEN 20 bytes of 0xaa and 50 bytes of 0xdd WHEN MACed THEN RFC 4231's tag
  check_case(repeat("aa", 20, g_key_hex), repeat("dd", 50, g_data_hex),
             "773ea91e36800e46854db8ebd09181a72959098b3ef8c122d9635514ced565fe");
}

TEST(HmacSha256, Rfc4231Case4) {
  // GIVEN the key 0x01..0x19 and 50 bytes of 0xcd WHEN MACed THEN RFC 4231's tag
  check_case("0102030405060708090a0b0c0d0e0f10111213141516171819", repeat("cd", 50, g_data_hex),
             "82558a389a443c0ea4cc819899f2083a85f0faa3e578f8077a2e3ff46729665b");
}

TEST(HmacSha256, Rfc4231Case5TruncatedTo128Bits) {
  // GIVEN 20 bytes of 0x0c and "Test With Truncation"
  std::uint8_t key[20];
  const std::size_t key_bytes = from_hex(repeat("0c", 20, g_key_hex), key);
  const char* data = "Test With Truncation";
  std::uint8_t expected[auth::kTruncatedTagBytes];
  from_hex("a3b6167473100ee06e0c796c2955552b", expected);
  // WHEN the 128-bit tag is computed
  std::uint8_t tag[auth::kTruncatedTagBytes + 1] = {};
  tag[auth::kTruncatedTagBytes] = 0x5A;
  auth::hmac_sha256_128(key, key_bytes, reinterpret_cast<const std::uint8_t*>(data),
                        std::strlen(data), tag);
  // THEN it is RFC 4231's truncated tag, and not a byte more is written
  MEMCMP_EQUAL(expected, tag, auth::kTruncatedTagBytes);
  LONGS_EQUAL(0x5A, tag[auth::kTruncatedTagBytes]);
}

TEST(HmacSha256, Rfc4231Case6KeyLongerThanABlock) {
  // GIVEN a 131-byte key, which is hashed first WHEN MACed THEN RFC 4231's tag
  check_case(repeat("aa", 131, g_key_hex),
             ascii_hex("Test Using Larger Than Block-Size Key - Hash Key First", g_data_hex),
             "60e431591ee0b67f0d8a26aacbf5b77f8e0bc6213728c5140546040f0ee37f54");
}

TEST(HmacSha256, Rfc4231Case7LongKeyAndLongData) {
  // GIVEN a 131-byte key and 152 bytes of data WHEN MACed THEN RFC 4231's tag
  check_case(repeat("aa", 131, g_key_hex),
             ascii_hex("This is a test using a larger than block-size key and a larger than "
                       "block-size data. The key needs to be hashed before being used by the "
                       "HMAC algorithm.",
                       g_data_hex),
             "9b09ffa71b942fcb27635fbcd5b0e944bfdc63644f0713938a7f51535c3a35e2");
}

TEST(HmacSha256, IncrementalMacEqualsOneShot) {
  // GIVEN case 2 fed in two pieces
  const char* key = "Jefe";
  const char* data = "what do ya want for nothing?";
  auth::HmacSha256 mac;
  mac.start(reinterpret_cast<const std::uint8_t*>(key), 4);
  mac.update(reinterpret_cast<const std::uint8_t*>(data), 10);
  mac.update(reinterpret_cast<const std::uint8_t*>(data) + 10, std::strlen(data) - 10);
  std::uint8_t tag[auth::kHmacSha256Bytes];
  mac.finish(tag);
  // WHEN compared with the published tag THEN equal
  std::uint8_t expected[auth::kHmacSha256Bytes];
  from_hex("5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843", expected);
  MEMCMP_EQUAL(expected, tag, sizeof(tag));
}

TEST(HmacSha256, TagComparisonFindsADifferenceAnywhere) {
  // GIVEN two equal 16-byte tags
  std::uint8_t a[auth::kTruncatedTagBytes];
  std::uint8_t b[auth::kTruncatedTagBytes];
  for (std::size_t i = 0; i < sizeof(a); ++i) {
    a[i] = static_cast<std::uint8_t>(i * 29U);
    b[i] = a[i];
  }
  CHECK(auth::tags_equal(a, b, sizeof(a)));
  // WHEN any one bit of b differs THEN they compare unequal
  std::size_t equal = 0;
  for (std::size_t bit = 0; bit < sizeof(b) * 8U; ++bit) {
    b[bit / 8U] ^= static_cast<std::uint8_t>(1U << (bit % 8U));
    equal += auth::tags_equal(a, b, sizeof(a)) ? 1U : 0U;
    b[bit / 8U] ^= static_cast<std::uint8_t>(1U << (bit % 8U));
  }
  LONGS_EQUAL(0, equal);
}
