#include "fsw/auth/replay_window.hpp"
#include "fsw/config/link_config.hpp"

#include <cstdint>

// CppUTest last: its leak detector redefines new, which the standard headers use.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using auth::ReplayStatus;

TEST_GROUP(ReplayWindow) {
  auth::ReplayWindow window;
};

TEST(ReplayWindow, AcceptsOnlyIncreasingNumbers) {
  // GIVEN a fresh window: the first number of a key is accepted, even 0
  CHECK(window.accept(0, 0) == ReplayStatus::kFresh);
  // WHEN numbers arrive increasing with gaps, then a duplicate and an older one
  CHECK(window.accept(0, 1) == ReplayStatus::kFresh);
  CHECK(window.accept(0, 10) == ReplayStatus::kFresh);
  // THEN the duplicate and the older one are refused and counted
  CHECK(window.accept(0, 10) == ReplayStatus::kReplayed);
  CHECK(window.accept(0, 5) == ReplayStatus::kReplayed);
  CHECK(window.accept(0, 11) == ReplayStatus::kFresh);
  LONGS_EQUAL(2, window.refusals());
}

TEST(ReplayWindow, CheckDoesNotConsumeANumber) {
  // GIVEN a key that accepted 7 WHEN 8 is only checked THEN 8 is still accepted afterwards
  CHECK(window.accept(3, 7) == ReplayStatus::kFresh);
  CHECK(window.check(3, 8) == ReplayStatus::kFresh);
  CHECK(window.check(3, 7) == ReplayStatus::kReplayed);
  CHECK(window.accept(3, 8) == ReplayStatus::kFresh);
  LONGS_EQUAL(0, window.refusals());
}

TEST(ReplayWindow, KeysAreIndependent) {
  // GIVEN key 1 far ahead WHEN key 2 starts low THEN key 2 is accepted, key 1 keeps its history
  CHECK(window.accept(1, 1000) == ReplayStatus::kFresh);
  CHECK(window.accept(2, 1) == ReplayStatus::kFresh);
  CHECK(window.accept(1, 999) == ReplayStatus::kReplayed);
}

TEST(ReplayWindow, DoesNotWrap) {
  // GIVEN a key that accepted the last 32-bit number
  CHECK(window.accept(0, 0xFFFF'FFFEU) == ReplayStatus::kFresh);
  CHECK(window.accept(0, 0xFFFF'FFFFU) == ReplayStatus::kFresh);
  // WHEN the count wraps to 0, or repeats the last THEN refused: a wrap would re-open old numbers
  CHECK(window.accept(0, 0) == ReplayStatus::kReplayed);
  CHECK(window.accept(0, 1) == ReplayStatus::kReplayed);
  CHECK(window.accept(0, 0xFFFF'FFFFU) == ReplayStatus::kReplayed);
  // AND once the key is renewed (forgotten) numbering starts again
  CHECK(window.forget(0));
  CHECK(window.accept(0, 0) == ReplayStatus::kFresh);
}

TEST(ReplayWindow, RefusesUnknownKeyIds) {
  // GIVEN a key id beyond the configured slots WHEN used THEN refused, and forget() says no
  const auto beyond = static_cast<std::uint16_t>(config::kMaxAuthKeyIds);
  CHECK(window.accept(beyond, 1) == ReplayStatus::kUnknownKey);
  CHECK(window.check(0xFFFF, 1) == ReplayStatus::kUnknownKey);
  CHECK_FALSE(window.forget(beyond));
  LONGS_EQUAL(1, window.refusals());
}
