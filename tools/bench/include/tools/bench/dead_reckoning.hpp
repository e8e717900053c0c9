#pragma once
// A reference dead reckoner for the bench (host only): the paper's eqs. (8)-(12) integrated from
// wheel encoder counts, one constant-curvature arc per encoder interval. The flight filter's
// propagation lives in fsw/estimation; this one checks the simulator and calibrates its slip.
#include "fsw/geometry/pose2.hpp"
#include "hal/wheel_encoders.hpp"

namespace rovernav::bench {

//! Dead reckoning from cumulative encoder counts (side averages of the three wheels).
class DeadReckoner {
 public:
  //! Starts at `start` with `first` as the reference sample; R, B and counts per turn as given.
  DeadReckoner(const geometry::Pose2& start, const hal::EncoderSample& first, double wheel_radius_m,
               double half_wheel_base_m, int counts_per_rev);

  //! Integrates the wheel rotation between the previous sample and `sample`.
  void update(const hal::EncoderSample& sample);
  //! Integrates exact wheel angles (radians since the start) instead of counts.
  void update_angles(const double* wheel_rad);
  //! The dead-reckoned pose.
  const geometry::Pose2& pose() const { return pose_; }

 private:
  void integrate(double dphi_left_rad, double dphi_right_rad);

  geometry::Pose2 pose_;
  double last_rad_[hal::kWheelCount];
  double wheel_radius_m_;
  double half_wheel_base_m_;
  double rad_per_count_;
};

}  // namespace rovernav::bench
