#include <CppUTest/TestHarness.h>

#include "fsw/events/events.hpp"
#include "fsw/heartbeat/heartbeat.hpp"

using namespace rovernav;

TEST_GROUP(Heartbeat){void setup() override{events::log().clear();
}
}
;

TEST(Heartbeat, BeatsEveryPeriodRuns) {
  heartbeat::Heartbeat beat;
  CHECK(beat.configure({3}));
  for (std::uint32_t t = 0; t < 10; ++t) {
    beat.run(t);
  }
  LONGS_EQUAL(3, beat.beats());
  LONGS_EQUAL(3, events::log().count_of(heartbeat::kEventBeat));
  LONGS_EQUAL(3, events::log().at(2).arg0);
  LONGS_EQUAL(8, events::log().at(2).arg1);  // the ninth run was tick 8
}

TEST(Heartbeat, RejectsAZeroPeriod) {
  heartbeat::Heartbeat beat;
  CHECK_FALSE(beat.configure({0}));
}
