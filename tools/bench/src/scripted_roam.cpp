#include "tools/bench/scripted_roam.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "fsw/config/config.hpp"
#include "host_sim/sim/random.hpp"

namespace rovernav::bench {

namespace {

constexpr double kTickS = config::kTickPeriodNs * 1e-9;

double mean_abs_side_change(const hal::EncoderSample& a, const hal::EncoderSample& b) {
  double left = 0.0;
  double right = 0.0;
  for (std::size_t i = 0; i < hal::kWheelCount; ++i) {
    (i < hal::kWheelsPerSide ? left : right) += b.counts[i] - a.counts[i];
  }
  return (std::fabs(left) + std::fabs(right)) / (2.0 * hal::kWheelsPerSide);
}

}  // namespace

int run_step(sim::Rover& rover, StepKind kind, DeadReckoner* dr) {
  const sim::RoverConfig& c = rover.config();
  // Nominal wheel rotation per side, in counts.
  const double wheel_travel_m = kind == StepKind::kForward
                                    ? config::kForwardStepM
                                    : config::kTurnStepRad * c.half_wheel_base_m;
  const double target_counts =
      wheel_travel_m / c.wheel_radius_m * c.encoder_counts_per_rev / 6.283185307179586;
  const hal::Drive left = kind == StepKind::kTurnLeft ? hal::Drive::kReverse : hal::Drive::kForward;
  const hal::Drive right =
      kind == StepKind::kTurnRight ? hal::Drive::kReverse : hal::Drive::kForward;
  const hal::EncoderSample start = rover.encoders();
  const int max_ticks = static_cast<int>(20.0 * wheel_travel_m / c.wheel_speed_m_s / kTickS) + 10;
  rover.set_drive(hal::Side::kLeft, left);
  rover.set_drive(hal::Side::kRight, right);
  int ticks = 0;
  while (ticks < max_ticks) {
    rover.advance(kTickS);
    ++ticks;
    const hal::EncoderSample now = rover.encoders();
    if (dr != nullptr) {
      dr->update(now);
    }
    if (mean_abs_side_change(start, now) >= target_counts) {
      break;
    }
  }
  rover.set_drive(hal::Side::kLeft, hal::Drive::kOff);
  rover.set_drive(hal::Side::kRight, hal::Drive::kOff);
  return ticks;
}

RoamResult scripted_roam(sim::Rover& rover, int iterations, double forward_probability,
                         std::uint64_t script_seed) {
  sim::Rng rng(script_seed);
  const sim::RoverConfig& c = rover.config();
  DeadReckoner dr(rover.true_pose2(), rover.encoders(), c.wheel_radius_m, c.half_wheel_base_m,
                  c.encoder_counts_per_rev);
  RoamResult result{};
  const std::uint32_t collisions_before = rover.rock_collisions();
  const double distance_before = rover.distance_m();
  int avoid_direction = 0;  // 0: not avoiding; +1 left, -1 right
  double error_sum = 0.0;
  // The world is reached through the rover's collision check on the true pose.
  for (int it = 0; it < iterations; ++it) {
    const geometry::Pose2 p = rover.true_pose2();
    bool blocked = false;
    for (double ahead_m = 0.2; ahead_m <= 0.41 && !blocked; ahead_m += 0.1) {
      const geometry::Pose2 probe = geometry::compose_pose(p, geometry::Pose2{ahead_m, 0.0, 0.0});
      const double margin_m = c.half_length_m + 0.05;
      blocked = probe.x_m < margin_m || probe.y_m < margin_m ||
                probe.x_m > rover.world().size_x_m() - margin_m ||
                probe.y_m > rover.world().size_y_m() - margin_m ||
                rover.world().rover_collides(probe, c.half_width_m, c.half_length_m);
    }
    StepKind kind = StepKind::kForward;
    if (blocked) {
      if (avoid_direction == 0) {
        avoid_direction = rng.uniform01() < 0.5 ? 1 : -1;
      }
      kind = avoid_direction > 0 ? StepKind::kTurnLeft : StepKind::kTurnRight;
    } else if (avoid_direction != 0) {
      avoid_direction = 0;  // just cleared: drive out before wandering again
    } else if (rng.uniform01() >= forward_probability) {
      kind = rng.uniform01() < 0.5 ? StepKind::kTurnLeft : StepKind::kTurnRight;
    }
    run_step(rover, kind, &dr);
    (kind == StepKind::kForward ? result.forward_steps : result.turn_steps)++;
    const geometry::Pose2 truth = rover.true_pose2();
    const double e = std::hypot(dr.pose().x_m - truth.x_m, dr.pose().y_m - truth.y_m);
    error_sum += e;
    result.dr_max_error_m = std::max(result.dr_max_error_m, e);
    result.dr_final_error_m = e;
    result.samples.push_back(RoamSample{kind, truth, dr.pose()});
  }
  result.dr_mean_error_m = iterations > 0 ? error_sum / iterations : 0.0;
  result.distance_m = rover.distance_m() - distance_before;
  result.rock_collisions = rover.rock_collisions() - collisions_before;
  return result;
}

}  // namespace rovernav::bench
