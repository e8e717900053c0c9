#include "host_sim/sim_devices.hpp"

#include <cstring>

namespace rovernav::hostsim {

void SimFrameGrabber::set_fault_rates(double p_timeout, double p_bad, std::uint64_t seed) {
  p_timeout_ = p_timeout;
  p_bad_ = p_bad;
  faults_ = sim::Rng(seed);
}

void SimFrameGrabber::attach(sim::Simulator* sim) {
  sim_ = sim;
  set_fault_rates(0.0, 0.0, 0);
  timeouts_pending_ = 0;
  bad_pending_ = 0;
  blank_pending_ = 0;
  saturated_pending_ = 0;
  timeouts_ = 0;
  attempts_ = 0;
  next_frame_id_ = 0;
}

hal::Status SimFrameGrabber::acquire(std::uint8_t* left, std::uint8_t* right,
                                     std::size_t capacity_bytes, hal::FrameInfo* info) {
  ++attempts_;
  if (sim_ == nullptr) {
    return hal::Status::kTimeout;
  }
  const std::size_t w = sim_->rig().config().width_px;
  const std::size_t h = sim_->rig().config().height_px;
  if (left == nullptr || right == nullptr || info == nullptr || capacity_bytes < w * h) {
    return hal::Status::kInvalidArgument;
  }
  bool timeout = false;
  bool bad = false;
  bool blank = false;
  bool saturated = false;
  if (timeouts_pending_ > 0) {
    --timeouts_pending_;
    timeout = true;
  } else if (bad_pending_ > 0) {
    --bad_pending_;
    bad = true;
  } else if (blank_pending_ > 0) {
    --blank_pending_;
    blank = true;
  } else if (saturated_pending_ > 0) {
    --saturated_pending_;
    saturated = true;
  } else if (p_timeout_ > 0.0 || p_bad_ > 0.0) {
    const double u = faults_.uniform01();
    timeout = u < p_timeout_;
    bad = !timeout && u < p_timeout_ + p_bad_;
  }
  if (timeout) {
    ++timeouts_;
    return hal::Status::kTimeout;
  }
  info->frame_id = next_frame_id_++;
  info->width_px = static_cast<std::uint16_t>(w);
  info->height_px = static_cast<std::uint16_t>(h);
  if (bad) {
    std::memset(left, 0, w * h);
    std::memset(right, 0, w * h);
    return hal::Status::kBadFrame;
  }
  if (blank || saturated) {  // a frame the camera delivers as good: only its statistics tell
    const int value = saturated ? 255 : 0;
    std::memset(left, value, w * h);
    std::memset(right, value, w * h);
    return hal::Status::kOk;
  }
  sim_->render_pair(left, right);
  return hal::Status::kOk;
}

hal::Status SimMotorDrive::set(hal::Side side, hal::Drive drive) {
  const bool side_ok = side == hal::Side::kLeft || side == hal::Side::kRight;
  const bool drive_ok =
      drive == hal::Drive::kOff || drive == hal::Drive::kForward || drive == hal::Drive::kReverse;
  if (!side_ok || !drive_ok) {
    return hal::Status::kInvalidArgument;
  }
  if (sim_ == nullptr) {
    return hal::Status::kFault;
  }
  if (faults_pending_ > 0) {
    --faults_pending_;
    ++faults_;
    return hal::Status::kFault;
  }
  sim_->rover().set_drive(side, drive);
  ++commands_;
  return hal::Status::kOk;
}

void SimMotorDrive::stop() {
  if (sim_ != nullptr) {
    sim_->rover().set_drive(hal::Side::kLeft, hal::Drive::kOff);
    sim_->rover().set_drive(hal::Side::kRight, hal::Drive::kOff);
  }
}

void SimWheelEncoders::inject_stuck_side(hal::Side side, std::uint32_t reads) {
  stuck_reads_ = 0;
  if (sim_ == nullptr || reads == 0U) {
    return;
  }
  const hal::EncoderSample now = sim_->rover().encoders();
  const std::size_t first = side == hal::Side::kLeft ? 0U : hal::kWheelsPerSide;
  for (std::size_t i = 0; i < hal::kWheelsPerSide; ++i) {
    stuck_counts_[i] = now.counts[first + i];
  }
  stuck_side_ = side;
  stuck_reads_ = reads;
}

hal::Status SimWheelEncoders::read(hal::EncoderSample* sample) {
  if (sample == nullptr) {
    return hal::Status::kInvalidArgument;
  }
  if (sim_ == nullptr) {
    return hal::Status::kTimeout;
  }
  ++reads_;
  if (timeouts_pending_ > 0) {
    --timeouts_pending_;
    ++timeouts_;
    return hal::Status::kTimeout;
  }
  *sample = sim_->rover().encoders();
  if (stuck_reads_ > 0) {
    --stuck_reads_;
    const std::size_t first = stuck_side_ == hal::Side::kLeft ? 0U : hal::kWheelsPerSide;
    for (std::size_t i = 0; i < hal::kWheelsPerSide; ++i) {
      sample->counts[first + i] = stuck_counts_[i];
    }
  }
  return hal::Status::kOk;
}

std::size_t SimSerialLink::Pipe::put(const std::uint8_t* data, std::size_t length) {
  std::size_t n = 0;
  for (; n < length && size < kPipeBytes; ++n, ++size) {
    bytes[(head + size) % kPipeBytes] = data[n];
  }
  return n;
}

std::size_t SimSerialLink::Pipe::take(std::uint8_t* data, std::size_t capacity) {
  std::size_t n = 0;
  for (; n < capacity && size > 0U; ++n, --size) {
    data[n] = bytes[head];
    head = (head + 1U) % kPipeBytes;
  }
  return n;
}

std::size_t SimSerialLink::write(const std::uint8_t* data, std::size_t length) {
  return down_.put(data, length);
}

std::size_t SimSerialLink::read(std::uint8_t* data, std::size_t capacity) {
  return up_.take(data, capacity);
}

std::size_t SimSerialLink::ground_write(const std::uint8_t* data, std::size_t length) {
  return up_.put(data, length);
}

std::size_t SimSerialLink::ground_read(std::uint8_t* data, std::size_t capacity) {
  return down_.take(data, capacity);
}

void SimSerialLink::reset() {
  up_ = Pipe{};
  down_ = Pipe{};
}

}  // namespace rovernav::hostsim
