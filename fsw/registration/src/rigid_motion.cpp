#include "fsw/registration/rigid_motion.hpp"

#include <cmath>

#include <Eigen/LU>
#include <Eigen/SVD>

namespace rovernav::registration {

void RigidMotionAccumulator::reset(const Eigen::Vector3d& source_origin,
                                   const Eigen::Vector3d& target_origin) {
  source_origin_ = source_origin;
  target_origin_ = target_origin;
  sum_x_.setZero();
  sum_y_.setZero();
  sum_xy_.setZero();
  count_ = 0;
}

void RigidMotionAccumulator::add(const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
  const Eigen::Vector3d xs = x - source_origin_;
  const Eigen::Vector3d ys = y - target_origin_;
  sum_x_ += xs;
  sum_y_ += ys;
  sum_xy_.noalias() += xs * ys.transpose();
  ++count_;
}

SolveStatus RigidMotionAccumulator::solve(Eigen::Matrix3d* rotation,
                                          Eigen::Vector3d* translation) const {
  if (count_ < 3U) {
    return SolveStatus::kTooFewPairs;
  }
  const double n = static_cast<double>(count_);
  const Eigen::Vector3d mean_x = sum_x_ / n;
  const Eigen::Vector3d mean_y = sum_y_ / n;
  // Cross-covariance of the centred pairs.
  const Eigen::Matrix3d h = sum_xy_ / n - mean_x * mean_y.transpose();
  if (!h.allFinite()) {
    return SolveStatus::kDegenerate;
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d s = svd.singularValues();
  // A rotation is determined by the pairs' spread in at least two directions.
  if (!(s(0) > 0.0) || s(1) <= 1.0e-9 * s(0)) {
    return SolveStatus::kDegenerate;
  }
  const Eigen::Matrix3d& u = svd.matrixU();
  const Eigen::Matrix3d& v = svd.matrixV();
  Eigen::Vector3d d(1.0, 1.0, (v * u.transpose()).determinant() < 0.0 ? -1.0 : 1.0);
  const Eigen::Matrix3d r = v * d.asDiagonal() * u.transpose();
  *rotation = r;
  *translation = (target_origin_ + mean_y) - r * (source_origin_ + mean_x);
  return SolveStatus::kOk;
}

double rotation_angle_rad(const Eigen::Matrix3d& rotation) {
  // atan2 of sin and cos of the angle: accurate at small angles, unlike acos of the trace.
  const double sin_part =
      0.5 * std::sqrt((rotation(2, 1) - rotation(1, 2)) * (rotation(2, 1) - rotation(1, 2)) +
                      (rotation(0, 2) - rotation(2, 0)) * (rotation(0, 2) - rotation(2, 0)) +
                      (rotation(1, 0) - rotation(0, 1)) * (rotation(1, 0) - rotation(0, 1)));
  const double cos_part = 0.5 * (rotation.trace() - 1.0);
  return std::atan2(sin_part, cos_part);
}

double yaw_rad(const Eigen::Matrix3d& rotation) {
  return std::atan2(rotation(1, 0) - rotation(0, 1), rotation(0, 0) + rotation(1, 1));
}

bool is_rotation(const Eigen::Matrix3d& rotation, double tolerance) {
  if (!rotation.allFinite()) {
    return false;
  }
  const Eigen::Matrix3d e = rotation.transpose() * rotation - Eigen::Matrix3d::Identity();
  return e.cwiseAbs().maxCoeff() <= tolerance &&
         std::fabs(rotation.determinant() - 1.0) <= tolerance;
}

}  // namespace rovernav::registration
