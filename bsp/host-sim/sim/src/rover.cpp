#include "host_sim/sim/rover.hpp"

#include <algorithm>
#include <cmath>

namespace rovernav::sim {

namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kMaxSubStepS = 0.01;

double direction(hal::Drive drive) {
  switch (drive) {
    case hal::Drive::kForward:
      return 1.0;
    case hal::Drive::kReverse:
      return -1.0;
    case hal::Drive::kOff:
    default:
      return 0.0;
  }
}

double clamp(double v, double lo, double hi) {
  return std::min(hi, std::max(lo, v));
}

}  // namespace

Rover::Rover(const World& world, const RoverConfig& config, const SlipConfig& slip)
    : world_(world), config_(config), slip_(slip), rng_(slip.seed) {
  pose_.x_m = config_.start.x_m;
  pose_.y_m = config_.start.y_m;
  pose_.theta_rad = config_.start.theta_rad;
  settle();
  colliding_ = world_.rover_collides(true_pose2(), config_.half_width_m, config_.half_length_m);
  slip_now_.wheel_speed_factor.fill(1.0);
}

void Rover::set_drive(hal::Side side, hal::Drive drive) {
  auto& current = drive_[static_cast<int>(side)];
  if (current != drive) {
    current = drive;
    step_pending_ = true;
  }
}

void Rover::draw_step_slip() {
  // Every parameter is drawn every step (even with slip off) so the stream does not depend on
  // which terms are used.
  StepSlip s{};
  s.forward =
      clamp(rng_.normal(slip_.forward_slip_mean, slip_.forward_slip_sd), 0.0, slip_.max_slip);
  s.turn = clamp(rng_.normal(slip_.turn_slip_mean, slip_.turn_slip_sd), 0.0, slip_.max_slip);
  s.heading_rad_per_m =
      rng_.normal(slip_.heading_drift_bias_rad_per_m, slip_.heading_drift_sd_rad_per_m);
  s.lateral = rng_.normal(0.0, slip_.lateral_drift_sd);
  s.turn_drift_x_m_per_rad = rng_.normal(0.0, slip_.turn_drift_sd_m_per_rad);
  s.turn_drift_y_m_per_rad = rng_.normal(0.0, slip_.turn_drift_sd_m_per_rad);
  s.rock_heading_rad_per_m = rng_.normal(0.0, slip_.rock_heading_drift_sd_rad_per_m);
  for (double& f : s.wheel_speed_factor) {
    f = std::max(0.5, 1.0 + rng_.normal(0.0, slip_.wheel_speed_sd));
  }
  slip_now_ = s;
  ++steps_;
}

double Rover::wheels_on_rocks() const {
  const double c = std::cos(pose_.theta_rad);
  const double s = std::sin(pose_.theta_rad);
  int on = 0;
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? config_.half_wheel_base_m : -config_.half_wheel_base_m;
    for (int axle = 0; axle < 3; ++axle) {
      const double x = config_.half_wheel_span_m * (1 - axle);
      on += world_.rock_index_at(pose_.x_m + c * x - s * y, pose_.y_m + s * x + c * y) >= 0;
    }
  }
  return on / 6.0;
}

void Rover::settle() {
  // Least-squares plane through the six contact points; the layout is symmetric, so the fit
  // separates into mean height and two slopes.
  const double c = std::cos(pose_.theta_rad);
  const double s = std::sin(pose_.theta_rad);
  const double l = config_.half_wheel_span_m;
  const double b = config_.half_wheel_base_m;
  double sum = 0.0;
  double sum_x = 0.0;
  double sum_y = 0.0;
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? b : -b;
    for (int axle = 0; axle < 3; ++axle) {
      const double x = l * (1 - axle);
      const double h = world_.height_m(pose_.x_m + c * x - s * y, pose_.y_m + s * x + c * y);
      sum += h;
      sum_x += x * h;
      sum_y += y * h;
    }
  }
  grade_forward_ = sum_x / (4.0 * l * l);
  grade_left_ = sum_y / (6.0 * b * b);
  pose_.z_m = sum / 6.0;
  pose_.pitch_rad = -std::atan(grade_forward_);
  pose_.roll_rad = std::asin(
      grade_left_ / std::sqrt(1.0 + grade_forward_ * grade_forward_ + grade_left_ * grade_left_));
}

void Rover::tick(double dt_s) {
  if (step_pending_) {
    draw_step_slip();
    step_pending_ = false;
  }
  // Wheels: each turns at the nominal speed (with its per-step spread) while its side is on.
  const double omega_rad_s = config_.wheel_speed_m_s / config_.wheel_radius_m;
  double side_rad[2] = {0.0, 0.0};
  for (std::size_t i = 0; i < hal::kWheelCount; ++i) {
    const int side = i < hal::kWheelsPerSide ? 0 : 1;
    if (stall_s_[side] > 0.0) {
      continue;  // blocked: the wheels do not turn
    }
    const double d = direction(drive_[side]) * omega_rad_s * slip_now_.wheel_speed_factor[i] * dt_s;
    wheel_rad_[i] += d;
    side_rad[side] += d / hal::kWheelsPerSide;
  }
  for (double& stall : stall_s_) {
    stall = std::max(0.0, stall - dt_s);
  }
  // What the wheels say (no slip): centre travel and rotation.
  const double r = config_.wheel_radius_m;
  const double ds_m = r * (side_rad[1] + side_rad[0]) / 2.0;
  const double dtheta_rad = r * (side_rad[1] - side_rad[0]) / (2.0 * config_.half_wheel_base_m);

  double travel_m = ds_m;
  double turn_rad = dtheta_rad;
  double extra_forward_m = 0.0;
  double lateral_m = 0.0;
  if (slip_.enabled) {
    const double rocks = wheels_on_rocks();
    const double uphill = ds_m >= 0.0 ? grade_forward_ : -grade_forward_;
    const double s_forward =
        clamp(slip_now_.forward + slip_.uphill_slip_per_grade * uphill + slip_.rock_slip * rocks,
              0.0, slip_.max_slip);
    const double s_turn = clamp(slip_now_.turn + slip_.rock_slip * rocks, 0.0, slip_.max_slip);
    const double wheel_travel_m = std::fabs(ds_m);
    travel_m = ds_m * (1.0 - s_forward);
    turn_rad =
        dtheta_rad * (1.0 - s_turn) +
        (slip_now_.heading_rad_per_m + slip_now_.rock_heading_rad_per_m * rocks) * wheel_travel_m;
    lateral_m =
        (slip_now_.lateral - slip_.side_slope_drift_per_grade * grade_left_) * wheel_travel_m +
        slip_now_.turn_drift_y_m_per_rad * std::fabs(dtheta_rad);
    extra_forward_m = slip_now_.turn_drift_x_m_per_rad * std::fabs(dtheta_rad);
  }
  // Along the ground, then onto the horizontal; an arc at constant curvature over the tick.
  const double horizontal_m = travel_m * std::cos(pose_.pitch_rad);
  double fx = horizontal_m;
  double fy = 0.0;
  if (std::fabs(turn_rad) > 1e-12) {
    fx = horizontal_m * std::sin(turn_rad) / turn_rad;
    fy = horizontal_m * (1.0 - std::cos(turn_rad)) / turn_rad;
  }
  fx += extra_forward_m;
  fy += lateral_m;
  const double c = std::cos(pose_.theta_rad);
  const double s = std::sin(pose_.theta_rad);
  const Pose3 before = pose_;
  pose_.x_m += c * fx - s * fy;
  pose_.y_m += s * fx + c * fy;
  pose_.theta_rad = geometry::wrap_angle_rad(pose_.theta_rad + turn_rad);

  // Walls stop the rover: refuse a move that would put a footprint corner outside the pit.
  if (!footprint_inside(pose_)) {
    pose_ = before;
    if (!blocked_) {
      ++wall_contacts_;
    }
    blocked_ = true;
  } else {
    blocked_ = false;
    distance_m_ += std::hypot(pose_.x_m - before.x_m, pose_.y_m - before.y_m);
    settle();
  }
  count_collision();
  time_s_ += dt_s;
}

bool Rover::footprint_inside(const Pose3& pose) const {
  bool inside = true;
  const double cn = std::cos(pose.theta_rad);
  const double sn = std::sin(pose.theta_rad);
  for (int corner = 0; corner < 4; ++corner) {
    const double x = (corner & 1) ? config_.half_length_m : -config_.half_length_m;
    const double y = (corner & 2) ? config_.half_width_m : -config_.half_width_m;
    inside = inside && world_.inside(pose.x_m + cn * x - sn * y, pose.y_m + sn * x + cn * y);
  }
  return inside;
}

void Rover::count_collision() {
  const bool now = world_.rover_collides(true_pose2(), config_.half_width_m, config_.half_length_m);
  if (now && !colliding_) {
    ++rock_collisions_;
  }
  colliding_ = now;
}

void Rover::stall_side(hal::Side side, double seconds) {
  stall_s_[static_cast<int>(side)] = std::max(0.0, seconds);
}

double Rover::slide(double dx_m, double dy_m, double dtheta_rad) {
  const double c = std::cos(pose_.theta_rad);
  const double s = std::sin(pose_.theta_rad);
  const auto displaced = [&](double f) {
    Pose3 p = pose_;
    p.x_m += f * (c * dx_m - s * dy_m);
    p.y_m += f * (s * dx_m + c * dy_m);
    p.theta_rad = geometry::wrap_angle_rad(p.theta_rad + f * dtheta_rad);
    return p;
  };
  // The largest k / 64 of the slide that keeps the footprint in the pit (bounded: 65 checks).
  constexpr int kParts = 64;
  int parts = kParts;
  while (parts > 0 && !footprint_inside(displaced(static_cast<double>(parts) / kParts))) {
    --parts;
  }
  if (parts < kParts) {
    ++wall_contacts_;
  }
  if (parts == 0) {
    return 0.0;
  }
  const double fraction = static_cast<double>(parts) / kParts;
  const Pose3 before = pose_;
  pose_ = displaced(fraction);
  distance_m_ += std::hypot(pose_.x_m - before.x_m, pose_.y_m - before.y_m);
  settle();
  count_collision();
  return fraction;
}

void Rover::advance(double dt_s) {
  double remaining_s = dt_s;
  // Bounded: at most dt_s / 10 ms + 1 sub-steps.
  while (remaining_s > 1e-12) {
    const double h = std::min(remaining_s, kMaxSubStepS);
    tick(h);
    remaining_s -= h;
  }
}

hal::EncoderSample Rover::encoders() const {
  hal::EncoderSample sample{};
  const double counts_per_rad = config_.encoder_counts_per_rev / kTwoPi;
  for (std::size_t i = 0; i < hal::kWheelCount; ++i) {
    sample.counts[i] = static_cast<std::int32_t>(std::floor(wheel_rad_[i] * counts_per_rad));
  }
  return sample;
}

Eigen::Isometry3d Rover::world_from_rover() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(pose_.theta_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pose_.pitch_rad, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(pose_.roll_rad, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose_.x_m, pose_.y_m, pose_.z_m);
  return t;
}

}  // namespace rovernav::sim
