// Writes the command fuzzer's seed corpus into a directory: for every function code a valid
// command (the unit tests' valid_command) signed with the first test key, framed with COBS,
// under each repair selector; a command under the second key; a replay; garbage and a truncated
// frame before a valid one; every function in one input. Each seed's commands are checked to
// decode as valid first, so that the fuzzer starts past the MAC.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fsw/ccsds/cobs.hpp"
#include "fsw/commanding/command_test_support.hpp"
#include "fuzz_command.hpp"

namespace {

using namespace rovernav;
using Bytes = std::vector<std::uint8_t>;

//! The frame of `c` signed under its key id's test key; exits when it is not valid.
Bytes frame_of(const commanding::Command& c, std::uint16_t sequence) {
  std::uint8_t key[config::kAuthKeyBytes];
  fuzz::test_key(c.key_id, key);
  std::uint8_t packet[config::kMaxPacketBytes];
  const std::size_t size = commanding::encode_command(c, sequence, ccsds::CucTime{7U, 0x8000U}, key,
                                                      packet, sizeof packet);
  commanding::KeyTable keys;
  fuzz::load_keys(keys);
  auth::ReplayWindow replay = fuzz::initial_window();
  commanding::Command out{};
  const commanding::DecodeResult r = commanding::decode_command(packet, size, keys, replay, out);
  if (size == 0U || r.reason != commanding::Reason::kNone) {
    std::fprintf(stderr, "fuzz_command_seeds: %s does not decode (%s)\n",
                 commanding::function_name(c.function), commanding::reason_name(r.reason));
    std::exit(1);
  }
  std::uint8_t frame[config::kMaxFrameBytes];
  std::size_t written = 0;
  (void)ccsds::cobs_encode(packet, size, frame, sizeof frame, written);
  return Bytes(frame, frame + written);
}

void append(Bytes& to, const Bytes& from) {
  to.insert(to.end(), from.begin(), from.end());
}

void write_seed(const std::string& dir, const std::string& name, fuzz::Repair mode,
                const Bytes& link) {
  const std::string path = dir + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    std::fprintf(stderr, "fuzz_command_seeds: cannot write %s\n", path.c_str());
    std::exit(1);
  }
  const auto selector = static_cast<std::uint8_t>(mode);
  const bool ok = std::fwrite(&selector, 1, 1, f) == 1U &&
                  std::fwrite(link.data(), 1, link.size(), f) == link.size();
  if (std::fclose(f) != 0 || !ok) {
    std::fprintf(stderr, "fuzz_command_seeds: cannot write %s\n", path.c_str());
    std::exit(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_command_seeds DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  using commanding::test::valid_command;
  const std::uint32_t first = fuzz::kLastAccepted + 1U;
  std::size_t seeds = 0;
  Bytes all;
  std::uint16_t sequence = 0;
  for (commanding::Function f : commanding::test::kAllFunctions) {
    const Bytes frame = frame_of(valid_command(f, first), sequence);
    for (unsigned mode = 0; mode < 4U; ++mode) {
      write_seed(dir, std::string(commanding::function_name(f)) + "_" + std::to_string(mode),
                 static_cast<fuzz::Repair>(mode), frame);
      ++seeds;
    }
    append(all, frame_of(valid_command(f, first + sequence), sequence));
    ++sequence;
  }
  write_seed(dir, "every_function", fuzz::Repair::kNone, all);
  commanding::Command second = valid_command(commanding::Function::kSetGoal, 1);
  second.key_id = fuzz::kSecondKeyId;
  write_seed(dir, "second_key", fuzz::Repair::kMacCrc, frame_of(second, 1));
  const Bytes goal = frame_of(valid_command(commanding::Function::kSetGoal, first), 2);
  Bytes replay = goal;
  append(replay, goal);
  write_seed(dir, "replay", fuzz::Repair::kNone, replay);
  Bytes noisy = {0x05, 0x11, 0x22, 0x00, 0x13, 0x37};
  noisy.insert(noisy.end(), goal.begin(), goal.begin() + 9);
  noisy.push_back(0x00);
  append(noisy, goal);
  write_seed(dir, "garbage_then_valid", fuzz::Repair::kNone, noisy);
  seeds += 4;
  std::printf("fuzz_command_seeds: %zu seeds in %s\n", seeds, dir.c_str());
  return 0;
}
