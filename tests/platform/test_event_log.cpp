#include <CppUTest/TestHarness.h>

#include "platform/event_log.hpp"

using rovernav::platform::Event;
using rovernav::platform::EventLog;
using rovernav::platform::Severity;

TEST_GROUP(EventLog){};

TEST(EventLog, HoldsEventsOldestFirstWithSequenceAndTime) {
  // GIVEN an empty log of four
  EventLog<4> log;
  // WHEN three events are raised
  log.raise(0x101, Severity::kInfo, 1, -1);
  log.raise(0x102, Severity::kWarning, 2, -2);
  log.raise(0x103, Severity::kError, 3, -3);
  // THEN they come back in order with their fields and non-decreasing time
  LONGS_EQUAL(3, log.size());
  LONGS_EQUAL(0, log.lost());
  for (std::size_t i = 0; i < 3; ++i) {
    const Event e = log.at(i);
    LONGS_EQUAL(0x101 + i, e.id);
    LONGS_EQUAL(i, e.sequence);
    LONGS_EQUAL(static_cast<long>(i + 1), e.arg0);
    LONGS_EQUAL(-static_cast<long>(i + 1), e.arg1);
    if (i > 0) {
      CHECK(e.time_ns >= log.at(i - 1).time_ns);
    }
  }
  CHECK(log.at(1).severity == Severity::kWarning);
}

TEST(EventLog, WrapsAroundOverwritingTheOldestAndCountsTheLoss) {
  // GIVEN a log of four
  EventLog<4> log;
  // WHEN ten events are raised
  for (int i = 0; i < 10; ++i) {
    log.raise(static_cast<std::uint16_t>(i), Severity::kDebug, i);
  }
  // THEN the last four remain, oldest first, and six are counted lost
  LONGS_EQUAL(4, log.size());
  LONGS_EQUAL(6, log.lost());
  LONGS_EQUAL(10, log.raised());
  for (std::size_t i = 0; i < 4; ++i) {
    LONGS_EQUAL(6 + i, log.at(i).arg0);
    LONGS_EQUAL(6 + i, log.at(i).sequence);
  }
}

TEST(EventLog, CountsEventsOfOneIdAndClears) {
  EventLog<8> log;
  log.raise(7, Severity::kInfo);
  log.raise(9, Severity::kInfo);
  log.raise(7, Severity::kInfo);
  LONGS_EQUAL(2, log.count_of(7));
  LONGS_EQUAL(1, log.count_of(9));
  LONGS_EQUAL(0, log.count_of(8));
  log.clear();
  LONGS_EQUAL(0, log.size());
  LONGS_EQUAL(0, log.raised());
}

TEST(EventLog, SeverityNames) {
  STRCMP_EQUAL("INFO", rovernav::platform::severity_name(Severity::kInfo));
  STRCMP_EQUAL("FATAL", rovernav::platform::severity_name(Severity::kFatal));
}
