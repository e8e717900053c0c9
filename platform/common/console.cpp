#include "platform/console.hpp"

#include "platform/event_log.hpp"

namespace rovernav::platform {

void console_print(const char* text) {
  std::size_t length = 0;
  while (text[length] != '\0') {
    ++length;
  }
  console_write(text, length);
}

void console_print_uint(std::uint64_t value) {
  char digits[20];
  std::size_t n = 0;
  do {
    digits[n++] = static_cast<char>('0' + value % 10U);
    value /= 10U;
  } while (value != 0U && n < sizeof(digits));
  char text[20];
  for (std::size_t i = 0; i < n; ++i) {
    text[i] = digits[n - 1U - i];
  }
  console_write(text, n);
}

void console_print_int(std::int64_t value) {
  if (value < 0) {
    console_write("-", 1);
    console_print_uint(static_cast<std::uint64_t>(-(value + 1)) + 1U);
  } else {
    console_print_uint(static_cast<std::uint64_t>(value));
  }
}

const char* severity_name(Severity severity) {
  switch (severity) {
    case Severity::kDebug:
      return "DEBUG";
    case Severity::kInfo:
      return "INFO";
    case Severity::kWarning:
      return "WARNING";
    case Severity::kError:
      return "ERROR";
    case Severity::kFatal:
      return "FATAL";
  }
  return "?";
}

}  // namespace rovernav::platform
