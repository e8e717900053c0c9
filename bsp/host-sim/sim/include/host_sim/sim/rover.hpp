#pragma once
// The simulated rover: a six-wheel skid steer on the pit's height field, driven bang-bang per side.
// The wheels turn at a fixed nominal speed while their side is powered; the encoders count the
// wheels' own rotation. The body moves as the wheels say, corrupted by slip (forward slip in soft
// sand, under-rotation in turns, heading and sideways drift, more on slopes and on rocks) and
// projected onto the horizontal. Slip parameters are drawn afresh for every step (each period
// during which both side commands stay constant) from a seeded stream.
#include <array>
#include <cstdint>

#include <Eigen/Geometry>

#include "fsw/config/config.hpp"
#include "fsw/geometry/pose2.hpp"
#include "hal/motor_drive.hpp"
#include "hal/wheel_encoders.hpp"
#include "host_sim/sim/random.hpp"
#include "host_sim/sim/world.hpp"

namespace rovernav::sim {

//! The true pose: planar pose plus height and attitude from the terrain under the wheels.
//! World-from-rover rotation = Rz(theta) * Ry(pitch) * Rx(roll): pitch_rad > 0 is nose DOWN
//! (right hand about the rover's left axis), roll_rad > 0 is right side down.
struct Pose3 {
  double x_m;
  double y_m;
  double z_m;  //!< height of the wheel-contact plane under the rover centre (rover-frame origin)
  double theta_rad;
  double pitch_rad;
  double roll_rad;
};

//! Geometry and drive of the rover (defaults: the flight constants in fsw/config).
struct RoverConfig {
  double wheel_radius_m = config::kWheelRadiusM;       //!< R
  double half_wheel_base_m = config::kHalfWheelBaseM;  //!< B: centre to left/right wheels
  double half_wheel_span_m = 0.20;  //!< centre to front and rear axles (middle axle at 0)
  double half_length_m = config::kRoverHalfLengthM;  //!< body footprint, for collisions
  double half_width_m = config::kRoverHalfWidthM;    //!< body footprint, for collisions
  std::int32_t encoder_counts_per_rev = config::kEncoderCountsPerRev;
  //! Rim speed of a powered wheel, = ground speed without slip (paper's LSR: 35 cm/s top).
  double wheel_speed_m_s = 0.10;
  geometry::Pose2 start{1.0, 1.0, 0.0};  //!< initial planar pose
};

//! The slip model. Fractions are of the wheels' travel (forward) or rotation (turn). The defaults
//! are calibrated so that dead reckoning from the encoders drifts like the paper's (mean error
//! ~1.3 m over an 80-step reactive roam; `bench-sim-check --slip` measures it).
struct SlipConfig {
  bool enabled = true;  //!< false: the body moves exactly as the wheels say
  std::uint64_t seed = 7;
  double forward_slip_mean = 0.30;  //!< travel lost driving straight, soft sand, flat
  double forward_slip_sd = 0.08;
  double turn_slip_mean = 0.50;  //!< rotation lost turning in place
  double turn_slip_sd = 0.12;
  double heading_drift_sd_rad_per_m = 0.15;    //!< yaw while driving, per metre of wheel travel
  double heading_drift_bias_rad_per_m = 0.05;  //!< steady veer (+ = left) per metre of travel
  double lateral_drift_sd = 0.03;              //!< sideways metres per metre of wheel travel
  double turn_drift_sd_m_per_rad = 0.02;       //!< centre drift per radian turned in place
  double uphill_slip_per_grade = 1.0;       //!< extra forward slip per unit uphill grade (rise/run)
  double side_slope_drift_per_grade = 0.5;  //!< downhill drift per unit side grade, per metre
  double rock_slip = 0.25;                  //!< extra slip when all wheels are on rocks
  double rock_heading_drift_sd_rad_per_m = 0.4;  //!< yaw kicks when all wheels are on rocks
  double max_slip = 0.9;                         //!< slip fractions are clamped to [0, max_slip]
  double wheel_speed_sd = 0.01;  //!< per-wheel speed spread per step (encoders see this)

  //! The 'no slip' setting: the body follows the wheels exactly (wheel speeds still spread).
  static SlipConfig none() {
    SlipConfig c;
    c.enabled = false;
    return c;
  }
};

//! The slip parameters drawn for the current step (diagnostics).
struct StepSlip {
  double forward;            //!< forward slip fraction (before terrain terms)
  double turn;               //!< turn slip fraction (before terrain terms)
  double heading_rad_per_m;  //!< yaw drift
  double lateral;            //!< sideways drift per metre
  double turn_drift_x_m_per_rad;
  double turn_drift_y_m_per_rad;
  double rock_heading_rad_per_m;
  std::array<double, hal::kWheelCount> wheel_speed_factor;
};

//! The rover: commands in, encoder counts and true pose out.
class Rover {
 public:
  //! A rover standing at config.start on `world` (which must outlive it).
  Rover(const World& world, const RoverConfig& config, const SlipConfig& slip);

  //! Switches one side: forward, reverse or off (takes effect for the next advance()).
  void set_drive(hal::Side side, hal::Drive drive);
  //! The current command of one side.
  hal::Drive drive(hal::Side side) const { return drive_[static_cast<int>(side)]; }
  //! Blocks `side`'s three wheels for `seconds` of simulated time from now (a wheel jammed by a
  //! rock or dug in): they do not turn, so their encoders count nothing, while the other side
  //! drives on (the body pivots about the blocked side). A new call replaces the time left; 0
  //! frees the side. Default: no stall.
  void stall_side(hal::Side side, double seconds);
  //! Seconds the side stays blocked.
  double stall_left_s(hal::Side side) const { return stall_s_[static_cast<int>(side)]; }
  //! Displaces the true pose at once by (dx_m forward, dy_m left, dtheta_rad) in the rover frame
  //! (a slide down a slope: a motion the wheels did not make, which the encoders do not see). As a
  //! drive does, a slide passes through rocks (a new overlap counts as a rock collision) and is
  //! stopped by the walls: it is clipped to the largest part of it, in steps of 1/64, that keeps
  //! the footprint in the pit, and refused (a wall contact) when none does. Returns the fraction
  //! made, 0..1; the body's path length grows by the distance moved.
  double slide(double dx_m, double dy_m, double dtheta_rad);
  //! Integrates `dt_s` of motion (the board tick is config::kTickPeriodNs); splits long
  //! intervals into sub-steps of at most 10 ms.
  void advance(double dt_s);

  //! Cumulative encoder counts of the wheels' own rotation (floor of angle x counts/rev / 2 pi).
  hal::EncoderSample encoders() const;
  //! The wheels' exact rotation since the start (ground truth behind the encoders).
  const std::array<double, hal::kWheelCount>& wheel_angles_rad() const { return wheel_rad_; }

  //! The true pose now.
  const Pose3& true_pose() const { return pose_; }
  //! The true planar pose now.
  geometry::Pose2 true_pose2() const { return {pose_.x_m, pose_.y_m, pose_.theta_rad}; }
  //! Rover frame (x forward, y left, z up, origin under the centre) to world.
  Eigen::Isometry3d world_from_rover() const;

  //! Simulated time since the start.
  double time_s() const { return time_s_; }
  //! Horizontal path length of the body since the start.
  double distance_m() const { return distance_m_; }
  //! Times the footprint started to overlap a rock taller than the clearance (the rover is not
  //! stopped by rocks: it drives through them and this counts it).
  std::uint32_t rock_collisions() const { return rock_collisions_; }
  //! True while the footprint overlaps such a rock.
  bool colliding() const { return colliding_; }
  //! Times a move was refused because the footprint would leave the pit (walls stop the rover).
  std::uint32_t wall_contacts() const { return wall_contacts_; }
  //! Slip draws so far: one per period of constant commands that motion was integrated over.
  std::uint32_t steps() const { return steps_; }
  //! The slip parameters of the current step.
  const StepSlip& step_slip() const { return slip_now_; }
  //! The configuration.
  const RoverConfig& config() const { return config_; }
  //! The world it drives on.
  const World& world() const { return world_; }

 private:
  void draw_step_slip();
  void settle();  // z, pitch, roll from the height field under the wheels
  void tick(double dt_s);
  double wheels_on_rocks() const;
  bool footprint_inside(const Pose3& pose) const;  // every footprint corner inside the pit
  void count_collision();                          // a new overlap with a rock counts

  const World& world_;
  RoverConfig config_;
  SlipConfig slip_;
  Rng rng_;
  std::array<hal::Drive, 2> drive_{hal::Drive::kOff, hal::Drive::kOff};
  bool step_pending_ = true;  // commands changed: draw new slip before the next motion
  StepSlip slip_now_{};
  std::array<double, hal::kWheelCount> wheel_rad_{};
  Pose3 pose_{};
  double grade_forward_ = 0.0;  // terrain rise per metre along the heading
  double grade_left_ = 0.0;     // terrain rise per metre to the left
  double time_s_ = 0.0;
  double distance_m_ = 0.0;
  std::uint32_t rock_collisions_ = 0;
  bool colliding_ = false;
  std::uint32_t wall_contacts_ = 0;
  bool blocked_ = false;  // the last move was refused at a wall
  std::uint32_t steps_ = 0;
  std::array<double, 2> stall_s_{0.0, 0.0};  // seconds each side stays blocked
};

}  // namespace rovernav::sim
