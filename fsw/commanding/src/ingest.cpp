#include "fsw/commanding/ingest.hpp"

#include "fsw/config/health_config.hpp"

namespace rovernav::commanding {
namespace {
using platform::Severity;
using telemetry::AckOutcome;
}  // namespace

bool CommandQueue::push(const Command& command) {
  const std::size_t tail = tail_.load(std::memory_order_relaxed);
  const std::size_t next = (tail + 1U) % kSlots;
  if (next == head_.load(std::memory_order_acquire)) {
    return false;
  }
  ring_[tail] = command;
  tail_.store(next, std::memory_order_release);
  return true;
}

bool CommandQueue::pop(Command* command) {
  const std::size_t head = head_.load(std::memory_order_relaxed);
  if (head == tail_.load(std::memory_order_acquire)) {
    return false;
  }
  *command = ring_[head];
  head_.store((head + 1U) % kSlots, std::memory_order_release);
  return true;
}

std::size_t CommandQueue::size() const {
  const std::size_t head = head_.load(std::memory_order_acquire);
  const std::size_t tail = tail_.load(std::memory_order_acquire);
  return (tail + kSlots - head) % kSlots;
}

void acknowledge(telemetry::TelemetryQueue* telemetry, const Command& command, AckOutcome outcome,
                 Reason reason) {
  telemetry::Ack ack{command.packet_sequence,
                     command.key_id,
                     command.auth_sequence,
                     static_cast<std::uint8_t>(command.function),
                     static_cast<std::uint8_t>(outcome),
                     static_cast<std::uint8_t>(reason),
                     0};
  (void)telemetry->send(telemetry::PacketClass::kAck, config::kApidAck, ack);
}

Reason mode_check(const Command& command, const navigation::Sequencer& sequencer,
                  const guidance::Guidance& guidance) {
  const bool idle = sequencer.finished();
  switch (command.function) {
    case Function::kSetPose:
      return idle ? Reason::kNone : Reason::kWrongMode;  // the filter restarts: not mid-mission
    case Function::kSetMode:
      if (command.mode == static_cast<std::uint8_t>(guidance::Mode::kIdle)) {
        return Reason::kNone;
      }
      if (!idle || sequencer.safe_mode()) {
        return Reason::kWrongMode;  // one mission at a time, none in safe mode
      }
      if (command.mode == static_cast<std::uint8_t>(guidance::Mode::kGoToGoal) &&
          !guidance.planner().has_goal()) {
        return Reason::kWrongMode;  // go-to-goal needs a goal
      }
      return Reason::kNone;
    case Function::kClearSafeMode:
      return (idle && sequencer.safe_mode()) ? Reason::kNone : Reason::kWrongMode;
    default:
      return Reason::kNone;
  }
}

bool CommandIngest::connect(const IngestPorts& ports) {
  connected_ = ports.link != nullptr && ports.keys != nullptr && ports.queue != nullptr &&
               ports.telemetry != nullptr && ports.motion != nullptr &&
               ports.sequencer != nullptr && ports.guidance != nullptr;
  ports_ = connected_ ? ports : IngestPorts{};
  decoder_.reset();
  replay_ = auth::ReplayWindow{};
  stats_ = IngestStats{};
  heard_ = false;
  silence_reported_ = false;
  stop_latched_.store(false);
  Command stale{};
  while (connected_ && ports_.queue->pop(&stale)) {
  }
  return connected_;
}

void CommandIngest::run(std::uint32_t tick) {
  if (!connected_) {
    return;
  }
  tick_ = tick;
  watch_link();
  std::uint8_t* const bytes = rx_bytes_;
  const std::size_t n = ports_.link->read(bytes, sizeof rx_bytes_);
  stats_.bytes += static_cast<std::uint32_t>(n);
  for (std::size_t i = 0; i < n; ++i) {
    switch (decoder_.feed(bytes[i])) {
      case ccsds::CobsDecoder::Feed::kFrame:
        ++stats_.frames;
        handle_packet(decoder_.frame(), decoder_.frame_bytes());
        break;
      case ccsds::CobsDecoder::Feed::kBadFrame:
        ++stats_.frames_bad;
        events::raise(kEventBadFrame, Severity::kWarning,
                      static_cast<std::int32_t>(stats_.frames_bad));
        break;
      case ccsds::CobsDecoder::Feed::kPending:
        break;
    }
  }
}

void CommandIngest::watch_link() {
  // Watched once a ground has spoken: the board's own boot mission, before any, is not a lost link.
  if (ports_.health == nullptr || !heard_ || silence_reported_ ||
      tick_ - last_command_tick_ <= config::kLinkSilenceBoundTicks) {
    return;
  }
  silence_reported_ = true;
  (void)ports_.health->report(health::Fault::kLinkSilent, ports_.sequencer->iteration());
}

void CommandIngest::reject(const DecodeResult& result, const Command* command) {
  ++stats_.rejected;
  ++stats_.rejected_by[static_cast<std::size_t>(result.reason)];
  telemetry::Ack ack{result.packet_sequence,
                     command != nullptr ? command->key_id : result.key_id,
                     command != nullptr ? command->auth_sequence : result.auth_sequence,
                     result.function_code,
                     static_cast<std::uint8_t>(AckOutcome::kRejected),
                     static_cast<std::uint8_t>(result.reason),
                     result.argument_index};
  (void)ports_.telemetry->send(telemetry::PacketClass::kAck, config::kApidAck, ack);
  events::raise(kEventCommandRejected, Severity::kWarning, static_cast<std::int32_t>(result.reason),
                static_cast<std::int32_t>(result.function_code));
}

void CommandIngest::handle_packet(const std::uint8_t* bytes, std::size_t size) {
  if (!connected_) {
    return;
  }
  Command command{};
  DecodeResult result = decode_command(bytes, size, *ports_.keys, replay_, command);
  if (result.reason != Reason::kNone) {
    reject(result, nullptr);
    return;
  }
  // Commands still queued may change what the mode allows (a goal before go-to-goal); the
  // dispatcher checks again when it executes, so only an empty queue lets the ingest refuse.
  if (ports_.queue->size() == 0U) {
    result.reason = mode_check(command, *ports_.sequencer, *ports_.guidance);
  }
  if (result.reason == Reason::kNone && command.function != Function::kStop &&
      !ports_.queue->push(command)) {
    result.reason = Reason::kQueueFull;
  }
  if (result.reason != Reason::kNone) {
    reject(result, &command);
    return;
  }
  ++stats_.accepted;
  heard_ = true;
  last_command_tick_ = tick_;
  silence_reported_ = false;
  acknowledge(ports_.telemetry, command, AckOutcome::kAccepted, Reason::kNone);
  events::raise(kEventCommandAccepted, Severity::kInfo, static_cast<std::int32_t>(command.function),
                static_cast<std::int32_t>(command.packet_sequence));
  if (command.function == Function::kStop) {
    // Motors off now; the dispatcher ends the mission at its next boundary.
    ports_.motion->abort();
    ++stats_.stops;
    stop_latched_.store(true);
    events::raise(kEventStop, Severity::kInfo,
                  static_cast<std::int32_t>(ports_.sequencer->phase()));
    acknowledge(ports_.telemetry, command, AckOutcome::kCompleted, Reason::kNone);
  }
}

}  // namespace rovernav::commanding
