#pragma once
// The closed-form minimiser of eq. (6) over matched pairs: the rotation R and translation T that
// minimise sum |R x_i + T - y_i|^2, from the SVD of the 3x3 cross-covariance (Arun, Huang and
// Blostein 1987), with the sign of the last singular vector fixed so that R is a rotation, never
// a reflection (Umeyama 1991). Fixed-size Eigen: no heap.
#include <cstdint>

#include <Eigen/Core>

namespace rovernav::registration {

//! What a closed-form solve found.
enum class SolveStatus : std::uint8_t {
  kOk,           //!< R and T written
  kTooFewPairs,  //!< fewer than 3 pairs
  kDegenerate,   //!< pairs (nearly) collinear or coincident: the rotation is not determined
};

//! Accumulates matched pairs (x_i in the source frame, y_i in the target frame) in one pass.
class RigidMotionAccumulator {
 public:
  RigidMotionAccumulator() = default;
  //! Empties the sums; the origins are subtracted from every point to keep the sums well
  //! conditioned (any fixed points near the clouds, e.g. their centroids).
  void reset(const Eigen::Vector3d& source_origin, const Eigen::Vector3d& target_origin);
  //! Adds the pair (x, y): R x + T should land on y.
  void add(const Eigen::Vector3d& x, const Eigen::Vector3d& y);
  //! Number of pairs added since reset.
  std::uint32_t count() const { return count_; }
  //! The least-squares rigid motion of the pairs; R and T are untouched unless kOk.
  SolveStatus solve(Eigen::Matrix3d* rotation, Eigen::Vector3d* translation) const;

 private:
  Eigen::Vector3d source_origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_x_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_y_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_xy_ = Eigen::Matrix3d::Zero();  // sum of x y^T
  std::uint32_t count_ = 0;
};

//! The rotation angle of R in radians, in [0, pi] (robust near 0 and pi).
double rotation_angle_rad(const Eigen::Matrix3d& rotation);

//! The heading change of R about z, CCW, in (-pi, pi]: the angle of the rotation about z nearest
//! to R, atan2(R10 - R01, R00 + R11), which stays right when small roll and pitch remain.
double yaw_rad(const Eigen::Matrix3d& rotation);

//! True when R is a rotation: R^T R = I and det R = +1 within `tolerance` (entry-wise).
bool is_rotation(const Eigen::Matrix3d& rotation, double tolerance);

}  // namespace rovernav::registration
