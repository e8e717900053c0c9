// libFuzzer target: arbitrary link bytes through the COBS decoder, each frame it completes
// (repaired as the input's selector says, fuzz_command.hpp) through decode_command with the test
// keys loaded, as the command ingest does. Asserted for every frame:
// - a refusal changes nothing: the anti-replay window's and the key table's bytes and the output
//   command are as before, and the reason is one decode_command can give;
// - an acceptance records its number (the same packet is then a replay, changing nothing), every
//   double argument is finite, and the packet is byte for byte what the encoder writes for the
//   decoded command (one encoding per command: nothing the codec ignores is accepted);
// - the decoder's frames re-encode with COBS to frames that decode to the same bytes, and its
//   counters agree with what feed() returned.
// A failed assertion aborts, which libFuzzer reports as a crash with the input.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "fsw/ccsds/cobs.hpp"
#include "fsw/ccsds/packet.hpp"
#include "fuzz_command.hpp"

namespace {

using namespace rovernav;
using commanding::Command;
using commanding::DecodeResult;
using commanding::Reason;

#define FUZZ_REQUIRE(cond)                                                          \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      std::fprintf(stderr, "fuzz_command: %s:%d: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                 \
    }                                                                               \
  } while (0)

bool all_finite(const Command& c) {
  bool finite = true;
  for (double v : c.values) {
    finite = finite && std::isfinite(v);
  }
  const commanding::FilterArgs& f = c.filter;
  for (int i = 0; i < 3; ++i) {
    finite = finite && std::isfinite(f.q_per_psi[i]) && std::isfinite(f.q_turn_per_psi[i]) &&
             std::isfinite(f.r_diag[i]) && std::isfinite(f.gains[i]);
  }
  return finite && std::isfinite(f.drive_slip) && std::isfinite(f.turn_slip) &&
         std::isfinite(f.veer_rad_per_m) && std::isfinite(f.gate_chi2);
}

//! The refusal reasons decode_command can give (the ingest and dispatcher add the others).
bool decode_reason(Reason r) {
  return r >= Reason::kBadPacket && r <= Reason::kOutOfRange;
}

void check_refusal(const DecodeResult& r) {
  FUZZ_REQUIRE(decode_reason(r.reason));
  if (r.reason == Reason::kUnknownFunction) {
    FUZZ_REQUIRE(!commanding::function_known(r.function_code));
  }
  if (r.reason == Reason::kBadLength && r.function_code != 0U) {
    FUZZ_REQUIRE(commanding::function_known(r.function_code));
  }
  if (r.reason == Reason::kNotFinite || r.reason == Reason::kOutOfRange) {
    // An argument takes at least one byte of its function's layout.
    FUZZ_REQUIRE(commanding::function_known(r.function_code));
    FUZZ_REQUIRE(r.argument_index <
                 commanding::argument_bytes(static_cast<commanding::Function>(r.function_code)));
  }
}

void check_acceptance(const std::uint8_t* packet, std::size_t size, const Command& c,
                      const auth::ReplayWindow& before, auth::ReplayWindow& replay,
                      const commanding::KeyTable& keys) {
  FUZZ_REQUIRE(commanding::function_known(static_cast<std::uint8_t>(c.function)));
  FUZZ_REQUIRE(before.check(c.key_id, c.auth_sequence) == auth::ReplayStatus::kFresh);
  FUZZ_REQUIRE(replay.check(c.key_id, c.auth_sequence) == auth::ReplayStatus::kReplayed);
  FUZZ_REQUIRE(all_finite(c));
  // The one encoding of this command (its time from the packet, the rest from the command).
  ccsds::ParsedPacket parsed;
  FUZZ_REQUIRE(ccsds::parse_packet(packet, size, parsed) == ccsds::Status::kOk);
  std::uint8_t again[config::kMaxPacketBytes];
  const std::size_t n = commanding::encode_command(c, c.packet_sequence, parsed.time,
                                                   keys.key(c.key_id), again, sizeof again);
  FUZZ_REQUIRE(n == size);
  FUZZ_REQUIRE(std::memcmp(again, packet, size) == 0);
  // The same packet again is a replay and changes nothing.
  std::uint8_t window[sizeof replay];
  std::memcpy(window, &replay, sizeof replay);
  Command out = c;
  const DecodeResult r = commanding::decode_command(packet, size, keys, replay, out);
  FUZZ_REQUIRE(r.reason == Reason::kReplayed);
  FUZZ_REQUIRE(std::memcmp(window, &replay, sizeof replay) == 0);
}

void check_decode(const std::uint8_t* packet, std::size_t size, const commanding::KeyTable& keys,
                  auth::ReplayWindow& replay) {
  std::uint8_t keys_before[sizeof keys];
  std::memcpy(keys_before, &keys, sizeof keys);
  const auth::ReplayWindow before = replay;
  std::uint8_t window_before[sizeof replay];
  std::memcpy(window_before, &replay, sizeof replay);
  Command out;
  std::memset(&out, 0xA5, sizeof out);
  std::uint8_t out_before[sizeof out];
  std::memcpy(out_before, &out, sizeof out);

  const DecodeResult r = commanding::decode_command(packet, size, keys, replay, out);

  FUZZ_REQUIRE(std::memcmp(keys_before, &keys, sizeof keys) == 0);
  if (r.reason != Reason::kNone) {
    check_refusal(r);
    FUZZ_REQUIRE(std::memcmp(window_before, &replay, sizeof replay) == 0);
    FUZZ_REQUIRE(std::memcmp(out_before, &out, sizeof out) == 0);
    return;
  }
  check_acceptance(packet, size, out, before, replay, keys);
}

//! The decoder's frame re-encoded and decoded again is the same frame.
void check_cobs_round_trip(const std::uint8_t* frame, std::size_t size) {
  static std::uint8_t encoded[config::kMaxFrameBytes];
  std::size_t written = 0;
  FUZZ_REQUIRE(ccsds::cobs_encode(frame, size, encoded, sizeof encoded, written) ==
               ccsds::Status::kOk);
  static ccsds::CobsDecoder decoder;
  decoder.reset();
  for (std::size_t i = 0; i + 1U < written; ++i) {
    FUZZ_REQUIRE(encoded[i] != 0U);
    FUZZ_REQUIRE(decoder.feed(encoded[i]) == ccsds::CobsDecoder::Feed::kPending);
  }
  FUZZ_REQUIRE(decoder.feed(encoded[written - 1U]) == ccsds::CobsDecoder::Feed::kFrame);
  FUZZ_REQUIRE(decoder.frame_bytes() == size);
  FUZZ_REQUIRE(std::memcmp(decoder.frame(), frame, size) == 0);
}

commanding::KeyTable g_keys;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  fuzz::load_keys(g_keys);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0U) {
    return 0;
  }
  const auto mode = static_cast<fuzz::Repair>(data[0] & 0x03U);
  auth::ReplayWindow replay = fuzz::initial_window();
  static ccsds::CobsDecoder decoder;
  decoder = ccsds::CobsDecoder{};
  std::uint32_t frames = 0;
  std::uint32_t bad_frames = 0;
  static std::uint8_t packet[config::kMaxPacketBytes];
  for (std::size_t i = 1; i < size; ++i) {
    switch (decoder.feed(data[i])) {
      case ccsds::CobsDecoder::Feed::kFrame: {
        ++frames;
        const std::size_t n = decoder.frame_bytes();
        FUZZ_REQUIRE(n <= config::kMaxPacketBytes);  // 0: "01 00", the frame of no bytes
        check_cobs_round_trip(decoder.frame(), n);
        std::memcpy(packet, decoder.frame(), n);
        fuzz::repair(packet, n, mode, g_keys);
        check_decode(packet, n, g_keys, replay);
        break;
      }
      case ccsds::CobsDecoder::Feed::kBadFrame:
        ++bad_frames;
        FUZZ_REQUIRE(decoder.frame_bytes() == 0U);
        break;
      case ccsds::CobsDecoder::Feed::kPending:
        FUZZ_REQUIRE(decoder.frame_bytes() == 0U);
        break;
    }
  }
  FUZZ_REQUIRE(decoder.frames() == frames);
  FUZZ_REQUIRE(decoder.bad_frames() == bad_frames);
  return 0;
}
