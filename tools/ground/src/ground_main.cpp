// rovernav-ground: the ground tool. Drives the software-in-the-loop board through commands and
// decodes its telemetry (see --help).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "fsw/navigation/sequencer.hpp"
#include "tools/common/file_io.hpp"
#include "tools/common/pcap_writer.hpp"
#include "tools/ground/session.hpp"

namespace {

using namespace rovernav;

const char* const kUsage =
    "usage: rovernav-ground [--script FILE] [--command 'WORDS']... [--duration S]\n"
    "                       [--world reactive|unobstructed|obstructed] [--seed N]\n"
    "                       [--out DIR] [--pcap FILE] [--key FILE] [--quiet]\n"
    "\n"
    "Runs the flight software on the software-in-the-loop board (the host-sim topology on a\n"
    "simulated rover in a simulated 9.1 x 4.5 m sand pit, one of the bench's worlds) and drives "
    "it\n"
    "only through authenticated CCSDS telecommands over its link, watching it only through\n"
    "telemetry. The board boots idle at the world's start pose.\n"
    "\n"
    "  --script FILE  timed commands, one per line: TIME_S COMMAND [ARGS]  (# comments)\n"
    "  --command 'W'  a command sent at time 0, before the script's (repeatable)\n"
    "  --duration S   simulated seconds to run (default 60)\n"
    "  --world W      the bench trial whose pit, rocks and start pose to use (default obstructed)\n"
    "  --seed N       that world's seed (default 1)\n"
    "  --out DIR      output folder (default: a new ground-YYYYmmdd-HHMMSS in the current one)\n"
    "  --pcap FILE    also write the link both ways as a capture: each space packet one UDP\n"
    "                 datagram, telemetry to port 50000, commands to port 50001; decode with\n"
    "                 tshark -r FILE -d udp.port==50000,ccsds -d udp.port==50001,ccsds\n"
    "                 -o ccsds.global_pref_checkword:no -V (our secondary header is a CUC time)\n"
    "  --key FILE     the 32-byte command key (default: the build's generated test key)\n"
    "  --quiet        no live line\n"
    "\n"
    "Commands (units in the names; angles in radians):\n";

const char* const kOutputs =
    "\n"
    "Writes into DIR: acks.csv (every acknowledgement: accepted, rejected with its reason,\n"
    "completed, failed), housekeeping.csv (with the simulator's true pose beside it),\n"
    "navigation.csv (one record per iteration), events.csv, obstacles.csv (answers to\n"
    "list_obstacles), range_map.csv (answers to request_range_map), link.csv (every packet both\n"
    "ways: board_time_s, direction tc|tm, apid, sequence_count, packet_bytes) and commands.csv\n"
    "(what was sent, with its packet sequence count), and trajectory.png (truth, filter and dead\n"
    "reckoning at each record over the pit). Exit status: 0 when the session ran, 1 on\n"
    "a bad option, script or key, or when an output cannot be written.\n";

const char* mode_word(std::uint8_t mode) {
  return guidance::mode_name(static_cast<guidance::Mode>(mode));
}

int fail(const std::string& message) {
  std::fprintf(stderr, "rovernav-ground: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  ground::SessionOptions options;
  std::string script_path;
  std::vector<std::string> command_texts;
  std::string out_dir;
  std::string pcap_path;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::printf("%s%s%s", kUsage, ground::command_usage(), kOutputs);
      return 0;
    }
    if (arg == "--quiet") {
      quiet = true;
      continue;
    }
    if (i + 1 >= argc) {
      return fail("option " + arg + " needs a value (see --help)");
    }
    const std::string value = argv[++i];
    if (arg == "--script") {
      script_path = value;
    } else if (arg == "--command") {
      command_texts.push_back(value);
    } else if (arg == "--duration") {
      char* end = nullptr;
      options.duration_s = std::strtod(value.c_str(), &end);
      if (end == nullptr || *end != '\0' || !std::isfinite(options.duration_s) ||
          options.duration_s <= 0.0 || options.duration_s > 36000.0) {
        return fail("--duration takes seconds in (0, 36000], not '" + value + "'");
      }
    } else if (arg == "--world") {
      if (!bench::parse_scenario(value, &options.world)) {
        return fail("--world takes reactive, unobstructed or obstructed, not '" + value + "'");
      }
    } else if (arg == "--seed") {
      char* end = nullptr;
      const unsigned long long seed = std::strtoull(value.c_str(), &end, 10);
      if (value.empty() || value[0] == '-' || end == nullptr || *end != '\0') {
        return fail("--seed takes a whole number, not '" + value + "'");
      }
      options.seed = seed;
    } else if (arg == "--out") {
      out_dir = value;
    } else if (arg == "--pcap") {
      pcap_path = value;
    } else if (arg == "--key") {
      options.key_path = value;
    } else {
      return fail("unknown option " + arg + " (see --help)");
    }
  }
  std::vector<ground::ScriptedCommand> script;
  std::string error;
  for (const std::string& text : command_texts) {
    std::istringstream in(text);
    std::vector<std::string> words;
    for (std::string w; in >> w;) {
      words.push_back(w);
    }
    ground::ScriptedCommand c;
    c.time_s = 0.0;
    c.text = text;
    if (!ground::parse_command_words(words, &c, &error)) {
      return fail("--command '" + text + "': " + error);
    }
    script.push_back(c);
  }
  if (!script_path.empty()) {
    std::vector<ground::ScriptedCommand> from_file;
    if (!ground::parse_script(script_path, &from_file, &error)) {
      return fail(error);
    }
    script.insert(script.end(), from_file.begin(), from_file.end());
  }
  if (script.empty()) {
    return fail("nothing to send: give --script FILE or --command 'WORDS' (see --help)");
  }
  if (out_dir.empty()) {
    out_dir = rovernav::tools::timestamped_dir_name("ground");
  }
  if (!rovernav::tools::make_output_dir(out_dir, &error)) {
    return fail(error);
  }
  tools::PcapWriter capture;
  if (!pcap_path.empty() && !capture.open(pcap_path, &error)) {
    return fail(error);
  }
  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto observer = [&](double now_s, const ground::Telemetry& t) {
    if (quiet) {
      return;
    }
    if (t.kind == ground::Telemetry::Kind::kAck) {
      const telemetry::Ack& a = t.ack;
      std::fprintf(
          stderr, "%s%8.2f s  ack  %-18s packet %5u  %s%s%s\n", tty ? "\r\033[K" : "", now_s,
          a.function_code == 0U
              ? "(unread)"
              : commanding::function_name(static_cast<commanding::Function>(a.function_code)),
          a.command_sequence,
          telemetry::ack_outcome_name(static_cast<telemetry::AckOutcome>(a.outcome)),
          a.reason != 0U ? ": " : "",
          a.reason != 0U ? commanding::reason_name(static_cast<commanding::Reason>(a.reason)) : "");
    } else if (t.kind == ground::Telemetry::Kind::kHousekeeping) {
      const telemetry::Housekeeping& h = t.housekeeping;
      const bool every_ten_s = std::fmod(now_s + 1e-6, 10.0) < 1.0;
      if (tty || every_ten_s) {
        std::fprintf(stderr,
                     "%s%8.2f s  %-10s %-9s iteration %3u  pose %6.3f %6.3f m %6.3f rad  "
                     "commands %u ok %u refused%s",
                     tty ? "\r\033[K" : "", now_s, mode_word(h.mode),
                     navigation::phase_name(static_cast<navigation::Phase>(h.phase)), h.iteration,
                     h.filtered_x_m, h.filtered_y_m, h.filtered_theta_rad, h.commands_accepted,
                     h.commands_rejected, tty ? "" : "\n");
      }
    }
  };
  ground::SessionLog log;
  const ground::WireTap tap = [&](ground::Direction d, std::uint64_t now_ns,
                                  const std::uint8_t* packet, std::size_t size) {
    if (capture.is_open() &&
        !capture.write_packet(d == ground::Direction::kUplink ? tools::LinkDirection::kTelecommand
                                                              : tools::LinkDirection::kTelemetry,
                              now_ns, packet, size, &error)) {
      std::fprintf(stderr, "rovernav-ground: %s\n", error.c_str());
    }
  };
  if (!ground::run_session(options, script, observer, tap, &log, &error)) {
    return fail(error);
  }
  if (!quiet && tty) {
    std::fprintf(stderr, "\n");
  }
  if (!ground::write_session_csvs(log, out_dir, &error) ||
      (capture.is_open() && !capture.close(&error))) {
    return fail(error);
  }
  std::size_t refused = 0;
  for (const ground::AckSeen& a : log.acks) {
    refused += a.ack.outcome == static_cast<std::uint8_t>(telemetry::AckOutcome::kRejected) ||
                       a.ack.outcome == static_cast<std::uint8_t>(telemetry::AckOutcome::kFailed)
                   ? 1U
                   : 0U;
  }
  std::fprintf(stderr,
               "rovernav-ground: %zu commands sent, %zu acknowledgements (%zu refusals), %zu "
               "navigation records, %zu housekeeping packets; outputs in %s\n",
               log.sent.size(), log.acks.size(), refused, log.navigation.size(),
               log.housekeeping.size(), out_dir.c_str());
  return 0;
}
