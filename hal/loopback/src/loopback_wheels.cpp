#include "hal/loopback/loopback_wheels.hpp"

#include "platform/critical_section.hpp"
#include "platform/time.hpp"

namespace rovernav::hal {

std::int32_t LoopbackWheels::side_counts(int side, std::uint64_t now_ns) const {
  if (drive_[side] == Drive::kOff) {
    return base_counts_[side];
  }
  const std::uint64_t turned = (now_ns - since_ns_[side]) * counts_per_s_ / 1'000'000'000ULL;
  const auto delta = static_cast<std::int32_t>(turned);
  return base_counts_[side] + (drive_[side] == Drive::kForward ? delta : -delta);
}

Status LoopbackWheels::set(Side side, Drive drive) {
  const int s = static_cast<int>(side);
  if (s < 0 || s > 1 || static_cast<int>(drive) > static_cast<int>(Drive::kReverse)) {
    return Status::kInvalidArgument;
  }
  const std::uint64_t now_ns = platform::monotonic_ns();
  platform::CriticalSection lock;
  base_counts_[s] = side_counts(s, now_ns);
  drive_[s] = drive;
  since_ns_[s] = now_ns;
  return Status::kOk;
}

Status LoopbackWheels::read(EncoderSample* sample) {
  if (sample == nullptr) {
    return Status::kInvalidArgument;
  }
  const std::uint64_t now_ns = platform::monotonic_ns();
  platform::CriticalSection lock;
  for (std::size_t w = 0; w < kWheelCount; ++w) {
    sample->counts[w] = side_counts(w < kWheelsPerSide ? 0 : 1, now_ns);
  }
  return Status::kOk;
}

}  // namespace rovernav::hal
