#pragma once
// HAL backends of the host-sim board on its simulated hardware (host_sim/sim). The flight
// software sees the simulated rover only through these: frames rendered from the true pose, the
// motor commands, the encoder counts. Faults can be injected for tests.
#include <array>
#include <cstdint>

#include "hal/frame_grabber.hpp"
#include "hal/motor_drive.hpp"
#include "hal/serial_link.hpp"
#include "hal/wheel_encoders.hpp"
#include "host_sim/sim/random.hpp"
#include "host_sim/sim/simulator.hpp"

namespace rovernav::hostsim {

//! The stereo cameras: renders the pair from the simulator's current true pose.
class SimFrameGrabber final : public hal::FrameGrabber {
 public:
  //! A grabber on `sim` (which must outlive it, or be detached first; null: no camera).
  explicit SimFrameGrabber(sim::Simulator* sim = nullptr) : sim_(sim), faults_(0) {}
  //! Connects the grabber to `sim` (null detaches it) and clears every injected fault and count.
  void attach(sim::Simulator* sim);

  //! Renders into the caller's buffers; kOk (info: frame id, 256 x 243), kInvalidArgument (null
  //! or small buffers), kTimeout with no simulator attached, or an injected kTimeout (buffers
  //! untouched) / kBadFrame (buffers zeroed). Injected blank (all 0) and saturated (all 255)
  //! frames are kOk: only their contents say they are bad. Frame ids increment with every
  //! exposure, bad, blank and saturated frames included; timeouts expose nothing. Injected faults
  //! are taken in this order: timeouts, bad frames, blank frames, saturated frames, then the
  //! random rates.
  hal::Status acquire(std::uint8_t* left, std::uint8_t* right, std::size_t capacity_bytes,
                      hal::FrameInfo* info) override;

  //! The next `n` acquisitions time out.
  void inject_timeouts(std::uint32_t n) { timeouts_pending_ = n; }
  //! The next `n` acquisitions deliver bad frames (kBadFrame, buffers zeroed).
  void inject_bad_frames(std::uint32_t n) { bad_pending_ = n; }
  //! The next `n` acquisitions deliver blank frames: both images all 0 (a dead sensor or a lens
  //! cap), status kOk.
  void inject_blank_frames(std::uint32_t n) { blank_pending_ = n; }
  //! The next `n` acquisitions deliver saturated frames: both images all 255 (over-exposed, e.g.
  //! the sun in view), status kOk.
  void inject_saturated_frames(std::uint32_t n) { saturated_pending_ = n; }
  //! From now on each acquisition independently times out with p_timeout or is bad with p_bad
  //! (seeded; 0, 0 turns it off).
  void set_fault_rates(double p_timeout, double p_bad, std::uint64_t seed);
  //! Calls to acquire().
  std::uint32_t attempts() const { return attempts_; }
  //! Acquisitions that timed out (injected or drawn; not those with no simulator attached).
  std::uint32_t timeouts() const { return timeouts_; }
  //! Exposures delivered (good or bad); the next frame id.
  std::uint32_t frames() const { return next_frame_id_; }

 private:
  sim::Simulator* sim_;
  sim::Rng faults_;
  double p_timeout_ = 0.0;
  double p_bad_ = 0.0;
  std::uint32_t timeouts_pending_ = 0;
  std::uint32_t bad_pending_ = 0;
  std::uint32_t blank_pending_ = 0;
  std::uint32_t saturated_pending_ = 0;
  std::uint32_t timeouts_ = 0;
  std::uint32_t attempts_ = 0;
  std::uint32_t next_frame_id_ = 0;
};

//! The motor drives: bang-bang commands go to the simulated rover's sides.
class SimMotorDrive final : public hal::MotorDrive {
 public:
  //! A drive of `sim` (which must outlive it, or be detached first; null: no motors).
  explicit SimMotorDrive(sim::Simulator* sim = nullptr) : sim_(sim) {}
  //! Connects the drive to `sim` (null detaches it) and clears the count and injected faults.
  void attach(sim::Simulator* sim) {
    sim_ = sim;
    commands_ = 0;
    faults_pending_ = 0;
    faults_ = 0;
  }
  //! kOk, kInvalidArgument for a value outside the enums (nothing changes then), or kFault when
  //! no simulator is attached or for an injected fault (nothing changes then either).
  hal::Status set(hal::Side side, hal::Drive drive) override;
  //! The next `n` valid commands fail with kFault and leave the drive as it was: a failed driver
  //! fails on any command, turning a side off included.
  void inject_faults(std::uint32_t n) { faults_pending_ = n; }
  //! The bench's own hand on the power: both sides off at once, whatever is injected (not a HAL
  //! call; the flight software cannot make it). Nothing without a simulator.
  void stop();
  //! Commands accepted.
  std::uint32_t commands() const { return commands_; }
  //! Commands that failed with an injected fault.
  std::uint32_t faults() const { return faults_; }

 private:
  sim::Simulator* sim_;
  std::uint32_t commands_ = 0;
  std::uint32_t faults_pending_ = 0;
  std::uint32_t faults_ = 0;
};

//! The wheel encoders: the simulated wheels' own rotation (they cannot see slip).
class SimWheelEncoders final : public hal::WheelEncoders {
 public:
  //! Encoders of `sim` (which must outlive it, or be detached first; null: no encoders).
  explicit SimWheelEncoders(sim::Simulator* sim = nullptr) : sim_(sim) {}
  //! Connects the encoders to `sim` (null detaches them) and clears the injected faults.
  void attach(sim::Simulator* sim) {
    sim_ = sim;
    timeouts_pending_ = 0;
    stuck_reads_ = 0;
    reads_ = 0;
    timeouts_ = 0;
  }
  //! kOk with the cumulative counts, kInvalidArgument for a null sample, or a kTimeout (injected,
  //! or no simulator attached). A stuck side's three counts are those latched when the fault was
  //! injected.
  hal::Status read(hal::EncoderSample* sample) override;
  //! The next `n` reads time out (0 clears).
  void inject_timeouts(std::uint32_t n) { timeouts_pending_ = n; }
  //! For the next `reads` successful reads the counts of `side`'s three wheels (hal's wheel order:
  //! left 0..2, right 3..5) stay at their value now, while the wheels still turn; 0 clears, and
  //! the counts are the wheels' own again. A timed-out read does not use one up. Nothing
  //! without a simulator.
  void inject_stuck_side(hal::Side side, std::uint32_t reads);
  //! Calls to read() with a sample, on a simulator.
  std::uint32_t reads() const { return reads_; }
  //! Reads that timed out (injected).
  std::uint32_t timeouts() const { return timeouts_; }

 private:
  sim::Simulator* sim_;
  std::uint32_t timeouts_pending_ = 0;
  hal::Side stuck_side_ = hal::Side::kLeft;
  std::uint32_t stuck_reads_ = 0;
  std::array<std::int32_t, hal::kWheelsPerSide> stuck_counts_{};
  std::uint32_t reads_ = 0;
  std::uint32_t timeouts_ = 0;
};

//! The software-in-the-loop link: an in-process byte pipe each way, bounded like a UART's
//! buffers. The flight software sees a hal::SerialLink; the ground side (the bench or the ground
//! tool, in the same process) writes uplink bytes and reads downlink bytes.
class SimSerialLink final : public hal::SerialLink {
 public:
  //! Bytes each direction holds: a second of a 115,200 baud link and more than a frame.
  static constexpr std::size_t kPipeBytes = 16384;

  std::size_t write(const std::uint8_t* data, std::size_t length) override;  // rover -> ground
  std::size_t read(std::uint8_t* data, std::size_t capacity) override;       // ground -> rover
  //! The ground's end: queues uplink bytes; returns how many fit.
  std::size_t ground_write(const std::uint8_t* data, std::size_t length);
  //! The ground's end: takes downlink bytes; returns how many.
  std::size_t ground_read(std::uint8_t* data, std::size_t capacity);
  //! Empties both directions.
  void reset();

 private:
  struct Pipe {
    std::uint8_t bytes[kPipeBytes];
    std::size_t head = 0;
    std::size_t size = 0;
    std::size_t put(const std::uint8_t* data, std::size_t length);
    std::size_t take(std::uint8_t* data, std::size_t capacity);
  };
  Pipe up_{};
  Pipe down_{};
};

}  // namespace rovernav::hostsim
