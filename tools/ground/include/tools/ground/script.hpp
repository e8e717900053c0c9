#pragma once
// Ground command scripts: one timed command per line,
//   <time_s> <command> [arguments...]      # comment
// where <command> is a function name of fsw/commanding (command.hpp) with its arguments in the
// units the names give, or `malformed <fault> <command> [arguments...]`, which sends that
// command spoiled on purpose (fault: bad_crc, bad_mac, replay, truncated, unknown_function,
// wrong_apid, garbage). The same words are what `rovernav ground --command` takes.
#include <cstdint>
#include <string>
#include <vector>

#include "fsw/commanding/command.hpp"

namespace rovernav::ground {

//! How a scripted command is spoiled (kNone: sent as built).
enum class Fault : std::uint8_t {
  kNone,
  kBadCrc,           //!< a flipped CRC bit
  kBadMac,           //!< signed with another key
  kReplay,           //!< the previous command's anti-replay number again
  kTruncated,        //!< the frame ends 5 bytes early
  kUnknownFunction,  //!< function code 0x7F, correctly signed
  kWrongApid,        //!< sent on an APID that is not the command APID, correctly signed
  kGarbage,          //!< not a packet: 40 random bytes, then a frame delimiter
};

//! "none", "bad_crc", ...
const char* fault_name(Fault fault);

//! One line of a script.
struct ScriptedCommand {
  double time_s;  //!< simulated seconds from the start of the session
  commanding::Command command;
  Fault fault = Fault::kNone;
  std::string text;  //!< the line as written (for logs)
  int line = 0;      //!< 1-based; 0 for --command
};

//! Parses one command's words (no time); false with a message naming the problem.
bool parse_command_words(const std::vector<std::string>& words, ScriptedCommand* out,
                         std::string* error);
//! Parses a whole script; false with "<path>:<line>: <problem>". Times must not decrease.
bool parse_script(const std::string& path, std::vector<ScriptedCommand>* out, std::string* error);
//! Parses script text (as parse_script, `name` in messages).
bool parse_script_text(const std::string& text, const std::string& name,
                       std::vector<ScriptedCommand>* out, std::string* error);

//! The usage text of every command's words (for --help).
const char* command_usage();

}  // namespace rovernav::ground
