#include "fsw/auth/sha256.hpp"
#include "hex.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using auth::test::from_hex;

namespace {

void check_digest(const char* message, const char* expected_hex) {
  std::uint8_t expected[auth::kSha256DigestBytes];
  from_hex(expected_hex, expected);
  std::uint8_t digest[auth::kSha256DigestBytes] = {};
  auth::sha256(reinterpret_cast<const std::uint8_t*>(message), std::strlen(message), digest);
  MEMCMP_EQUAL(expected, digest, sizeof(digest));
}

}  // namespace

TEST_GROUP(Sha256){};

TEST(Sha256, OneBlockMessageAbc) {
  // GIVEN FIPS 180-4's one-block example "abc" WHEN hashed THEN its published digest
  check_digest("abc", "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, TwoBlockMessageOf56Bytes) {
  // GIVEN the 448-bit example, whose padding needs a second block WHEN hashed THEN its digest
  check_digest("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq",
               "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, EmptyMessage) {
  // GIVEN no bytes WHEN hashed THEN the well-known digest of the empty string
  check_digest("", "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, IncrementalUpdatesEqualOneShot) {
  // GIVEN 200 bytes fed in uneven pieces across block boundaries
  std::uint8_t message[200];
  for (std::size_t i = 0; i < sizeof(message); ++i) {
    message[i] = static_cast<std::uint8_t>(i * 13U + 1U);
  }
  std::uint8_t one_shot[auth::kSha256DigestBytes];
  auth::sha256(message, sizeof(message), one_shot);
  auth::Sha256 hash;
  const std::size_t pieces[] = {1, 62, 1, 64, 65, 7};
  std::size_t at = 0;
  for (const std::size_t piece : pieces) {
    hash.update(message + at, piece);
    at += piece;
  }
  LONGS_EQUAL(sizeof(message), at);
  // WHEN finished THEN the digest is the one-shot digest
  std::uint8_t pieced[auth::kSha256DigestBytes];
  hash.finish(pieced);
  MEMCMP_EQUAL(one_shot, pieced, sizeof(pieced));
}
