#pragma once
// Command ingest: the tick task that reads the uplink's bytes, takes COBS frames apart, decodes
// and authenticates each packet (command.hpp), checks the command against the rover's mode, and
// acknowledges it. A stop acts at once: the motors are told off before the step executor's next
// run in the same tick. Every other accepted command waits in a static queue for the
// dispatcher, which executes it at the next stage boundary. Refusals change nothing, raise an
// event and are counted.
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "fsw/auth/replay_window.hpp"
#include "fsw/ccsds/cobs.hpp"
#include "fsw/commanding/command.hpp"
#include "fsw/config/link_config.hpp"
#include "fsw/events/events.hpp"
#include "fsw/health/fault_protection.hpp"
#include "fsw/motion/step.hpp"
#include "fsw/navigation/sequencer.hpp"
#include "fsw/sched/scheduler.hpp"
#include "fsw/telemetry/downlink.hpp"
#include "hal/serial_link.hpp"

namespace rovernav::commanding {

//! Event ids.
enum EventId : std::uint16_t {
  kEventCommandRejected = events::kCommandBase + 1,   //!< arg0 Reason, arg1 function code
  kEventCommandAccepted = events::kCommandBase + 2,   //!< arg0 function code, arg1 sequence
  kEventCommandCompleted = events::kCommandBase + 3,  //!< arg0 function code, arg1 sequence
  kEventCommandFailed = events::kCommandBase + 4,     //!< arg0 function code, arg1 Reason
  kEventBadFrame = events::kCommandBase + 5,          //!< arg0 bad frames so far
  kEventStop = events::kCommandBase + 6,              //!< arg0 the phase it stopped in
};

//! Counters since boot.
struct IngestStats {
  std::uint32_t bytes;
  std::uint32_t frames;
  std::uint32_t frames_bad;
  std::uint32_t accepted;
  std::uint32_t rejected;
  std::uint32_t stops;  //!< stops acted on (each completed at once)
  std::uint32_t rejected_by[static_cast<std::size_t>(Reason::kCount)];
};

//! A single-producer (tick), single-consumer (background) ring of accepted commands.
class CommandQueue {
 public:
  bool push(const Command& command);
  bool pop(Command* command);
  std::size_t size() const;

 private:
  // One slot more than the capacity: the ring tells full from empty by one slot left free.
  static constexpr std::size_t kSlots = config::kCommandQueueCapacity + 1U;
  Command ring_[kSlots] = {};
  std::atomic<std::size_t> head_{0};  // next to pop; written by the consumer
  std::atomic<std::size_t> tail_{0};  // next to push; written by the producer
};

//! What the ingest needs from the rest of the flight software.
struct IngestPorts {
  hal::SerialLink* link;
  const KeyTable* keys;
  CommandQueue* queue;
  telemetry::TelemetryQueue* telemetry;
  motion::StepExecutor* motion;            //!< a stop aborts its step
  const navigation::Sequencer* sequencer;  //!< read for the mode checks
  const guidance::Guidance* guidance;      //!< read for the mode checks
  //! Told when the link has been silent for config::kLinkSilenceBoundTicks since the last accepted
  //! command (null: not watched).
  health::FaultProtection* health = nullptr;
};

//! Sends one acknowledgement (shared with the dispatcher).
void acknowledge(telemetry::TelemetryQueue* telemetry, const Command& command,
                 telemetry::AckOutcome outcome, Reason reason);

//! Why `command` cannot run in the rover's present state, or kNone.
Reason mode_check(const Command& command, const navigation::Sequencer& sequencer,
                  const guidance::Guidance& guidance);

class CommandIngest final : public sched::Task {
 public:
  CommandIngest() = default;
  CommandIngest(const CommandIngest&) = delete;
  CommandIngest& operator=(const CommandIngest&) = delete;

  //! Starts afresh (no partial frame, an empty queue and replay window, zero counters); false
  //! when a port is missing.
  bool connect(const IngestPorts& ports);
  //! Reads at most config::kUplinkBytesPerTick bytes and handles every packet they complete.
  void run(std::uint32_t tick) override;
  //! Handles one whole space packet (the frame's content); the unit tests and fuzzer's entry.
  void handle_packet(const std::uint8_t* bytes, std::size_t size);
  //! True once when a stop arrived since the last call (the dispatcher ends the mission).
  bool take_stop() { return stop_latched_.exchange(false); }
  const IngestStats& stats() const { return stats_; }
  //! The anti-replay window (a new key clears its id's history with forget()).
  auth::ReplayWindow& replay() { return replay_; }

 private:
  void reject(const DecodeResult& result, const Command* command);
  //! Reports a link silent too long since the last accepted command, once per silence.
  void watch_link();

  IngestPorts ports_{};
  bool connected_ = false;
  ccsds::CobsDecoder decoder_;
  // run()'s read buffer: a member, not a local, since run() runs in the tick interrupt.
  std::uint8_t rx_bytes_[config::kUplinkBytesPerTick] = {};
  auth::ReplayWindow replay_;
  IngestStats stats_{};
  std::atomic<bool> stop_latched_{false};
  std::uint32_t tick_ = 0;               // the tick run() handles
  std::uint32_t last_command_tick_ = 0;  // when the last command was accepted
  bool heard_ = false;                   // a command has been accepted since connect()
  bool silence_reported_ = false;
};

}  // namespace rovernav::commanding
