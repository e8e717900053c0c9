#include "fsw/events/events.hpp"

#include "platform/console.hpp"

namespace rovernav::events {

SystemEventLog& log() {
  static SystemEventLog system_log;
  return system_log;
}

namespace {
void print_hex16(std::uint16_t value) {
  char text[4];
  for (int i = 0; i < 4; ++i) {
    const unsigned nibble = (value >> (12 - 4 * i)) & 0xFU;
    text[i] = static_cast<char>(nibble < 10U ? '0' + nibble : 'a' + nibble - 10U);
  }
  platform::console_write(text, sizeof(text));
}
}  // namespace

void dump_to_console() {
  using platform::console_print;
  using platform::console_print_int;
  using platform::console_print_uint;
  const SystemEventLog& events = log();
  for (std::size_t i = 0; i < events.size(); ++i) {
    const platform::Event e = events.at(i);
    console_print("EVENT seq=");
    console_print_uint(e.sequence);
    console_print(" t_ns=");
    console_print_uint(e.time_ns);
    console_print(" sev=");
    console_print(platform::severity_name(e.severity));
    console_print(" id=0x");
    print_hex16(e.id);
    console_print(" arg0=");
    console_print_int(e.arg0);
    console_print(" arg1=");
    console_print_int(e.arg1);
    console_print("\n");
  }
  console_print("EVENTS held=");
  console_print_uint(events.size());
  console_print(" raised=");
  console_print_uint(events.raised());
  console_print(" lost=");
  console_print_uint(events.lost());
  console_print("\n");
}

}  // namespace rovernav::events
