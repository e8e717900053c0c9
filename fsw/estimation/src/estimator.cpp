#include "fsw/estimation/estimator.hpp"

#include <cmath>
#include <cstdint>

#include "fsw/config/config.hpp"
#include "fsw/config/estimation_config.hpp"
#include "platform/assert.hpp"

namespace rovernav::estimation {

namespace {

using geometry::wrap_angle_rad;

bool finite3(const Vector3& v) {
  return std::isfinite(v(0)) && std::isfinite(v(1)) && std::isfinite(v(2));
}

bool all_at_least(const Vector3& v, double low) {
  return v(0) >= low && v(1) >= low && v(2) >= low;
}

bool all_above(const Vector3& v, double low) {
  return v(0) > low && v(1) > low && v(2) > low;
}

// One wheel step in the paper's variables: the independent variable's change, the travel along
// the heading and the heading change.
struct Increment {
  double dpsi_rad;
  double ds_m;
  double dtheta_rad;
  bool turn_in_place;  // the sides turned opposite ways: skid, no travel
};

Increment wheel_increment(double dphi_left_rad, double dphi_right_rad, double wheel_radius_m,
                          double half_base_m) {
  const double r_over_b = wheel_radius_m / half_base_m;
  const bool opposite = (dphi_left_rad < 0.0 && dphi_right_rad > 0.0) ||
                        (dphi_left_rad > 0.0 && dphi_right_rad < 0.0);
  if (opposite) {
    // Turn in place, eqs. (11)-(12): psi = (phi_r - phi_l) / 2, no translation. A net rotation
    // of the two sides (unequal magnitudes) is skid, not travel, as in the paper's model.
    const double dpsi_rad = 0.5 * (dphi_right_rad - dphi_left_rad);
    return {dpsi_rad, 0.0, r_over_b * dpsi_rad, true};
  }
  // eq. (9): psi = (phi_r + phi_l) / 2. eq. (10): u = (dphi_r - dphi_l) / (dphi_r + dphi_l), so
  // dtheta = (R/B) u dpsi = (R/B) (dphi_r - dphi_l) / 2 without the division.
  const double dpsi_rad = 0.5 * (dphi_right_rad + dphi_left_rad);
  return {dpsi_rad, wheel_radius_m * dpsi_rad, r_over_b * 0.5 * (dphi_right_rad - dphi_left_rad),
          false};
}

// sin(a) / a, exact to double precision near 0.
double sinc(double a) {
  if (std::fabs(a) < 1e-4) {
    return 1.0 - a * a / 6.0;
  }
  return std::sin(a) / a;
}

// World-frame chord of an arc of length ds_m turning dtheta_rad from heading theta_rad: the exact
// integral of eq. (8) at constant u.
void arc_chord(double theta_rad, double ds_m, double dtheta_rad, double* dx_m, double* dy_m) {
  const double half = 0.5 * dtheta_rad;
  const double chord_m = ds_m * sinc(half);
  *dx_m = chord_m * std::cos(theta_rad + half);
  *dy_m = chord_m * std::sin(theta_rad + half);
}

// Phi Q Phi^T for the transition Phi = [1 0 -dy; 0 1 dx; 0 0 1] over a chord (dx, dy).
Matrix3 transported_noise(const Vector3& q, double dx_m, double dy_m) {
  const double a = -dy_m;
  const double b = dx_m;
  Matrix3 m;
  m << q(0) + a * a * q(2), a * b * q(2), a * q(2),  //
      a * b * q(2), q(1) + b * b * q(2), b * q(2),   //
      a * q(2), b * q(2), q(2);
  return m;
}

Matrix3 symmetric_part(const Matrix3& m) {
  return 0.5 * (m + m.transpose());
}

// Cholesky factor L (S = L L^T) of a symmetric 3x3 matrix; false unless positive definite.
// Written out because Eigen's LLT solve with a matrix right-hand side links its blocked kernel,
// which references malloc.
bool cholesky3(const Matrix3& s, Matrix3* l) {
  l->setZero();
  for (int j = 0; j < 3; ++j) {
    double diag = s(j, j);
    for (int k = 0; k < j; ++k) {
      diag -= (*l)(j, k) * (*l)(j, k);
    }
    if (!(diag > 0.0)) {
      return false;
    }
    (*l)(j, j) = std::sqrt(diag);
    for (int i = j + 1; i < 3; ++i) {
      double v = s(i, j);
      for (int k = 0; k < j; ++k) {
        v -= (*l)(i, k) * (*l)(j, k);
      }
      (*l)(i, j) = v / (*l)(j, j);
    }
  }
  return true;
}

// y = L^-1 b for a lower-triangular L (the first half of a Cholesky solve).
Vector3 forward_substitute(const Matrix3& l, const Vector3& b) {
  Vector3 y;
  y(0) = b(0) / l(0, 0);
  y(1) = (b(1) - l(1, 0) * y(0)) / l(1, 1);
  y(2) = (b(2) - l(2, 0) * y(0) - l(2, 1) * y(1)) / l(2, 2);
  return y;
}

}  // namespace

FilterConfig default_filter_config() {
  FilterConfig c{};
  c.wheel_radius_m = config::kWheelRadiusM;
  c.half_base_m = config::kHalfWheelBaseM;
  c.q_per_psi = Vector3(config::kEstimationDefaultQxxPerPsi, config::kEstimationDefaultQyyPerPsi,
                        config::kEstimationDefaultQttPerPsi);
  c.turn_noise_separate = false;
  c.q_turn_per_psi = c.q_per_psi;
  c.drive_slip = 0.0;
  c.turn_slip = 0.0;
  c.veer_rad_per_m = 0.0;
  c.r_spec = MeasurementNoiseSpec::kGains;
  c.r_diag = Vector3::Zero();
  c.gains = Vector3(config::kEstimationDefaultGainX, config::kEstimationDefaultGainY,
                    config::kEstimationDefaultGainTheta);
  c.gate_enabled = true;
  c.gate_chi2 = config::kEstimationDefaultGateChi2;
  c.initial_pose = geometry::Pose2{0.0, 0.0, 0.0};
  c.p0_diag = Vector3::Zero();
  c.max_substep_psi_rad = config::kEstimationDefaultSubstepPsiRad;
  c.update_form = UpdateForm::kReferenceCorrelated;
  return c;
}

Vector3 measurement_noise_of(const FilterConfig& config) {
  if (config.r_spec == MeasurementNoiseSpec::kGains) {
    return config.gains.cwiseProduct(config.gains).cwiseProduct(config.q_per_psi);
  }
  return config.r_diag;
}

ConfigStatus check_config(const FilterConfig& config) {
  if (!std::isfinite(config.wheel_radius_m) || config.wheel_radius_m <= 0.0) {
    return ConfigStatus::kBadWheelRadius;
  }
  if (!std::isfinite(config.half_base_m) || config.half_base_m <= 0.0) {
    return ConfigStatus::kBadHalfBase;
  }
  if (!finite3(config.q_per_psi) || !all_at_least(config.q_per_psi, 0.0) ||
      (config.turn_noise_separate &&
       (!finite3(config.q_turn_per_psi) || !all_at_least(config.q_turn_per_psi, 0.0)))) {
    return ConfigStatus::kBadProcessNoise;
  }
  if (!(config.drive_slip >= 0.0 && config.drive_slip < 1.0) ||
      !(config.turn_slip >= 0.0 && config.turn_slip < 1.0) ||
      !std::isfinite(config.veer_rad_per_m)) {
    return ConfigStatus::kBadMeanSlip;
  }
  if (config.r_spec == MeasurementNoiseSpec::kGains) {
    if (!finite3(config.gains) || !all_above(config.gains, 0.0)) {
      return ConfigStatus::kBadMeasurementNoise;
    }
  } else if (config.r_spec != MeasurementNoiseSpec::kVariances) {
    return ConfigStatus::kBadMeasurementNoise;
  }
  // R must be positive definite: the innovation covariance is inverted.
  const Vector3 r = measurement_noise_of(config);
  if (!finite3(r) || !all_above(r, 0.0)) {
    return ConfigStatus::kBadMeasurementNoise;
  }
  if (!std::isfinite(config.gate_chi2) || config.gate_chi2 <= 0.0) {
    return ConfigStatus::kBadGate;
  }
  const Vector3 pose(config.initial_pose.x_m, config.initial_pose.y_m,
                     config.initial_pose.theta_rad);
  if (!finite3(pose)) {
    return ConfigStatus::kBadInitialPose;
  }
  if (!finite3(config.p0_diag) || !all_at_least(config.p0_diag, 0.0)) {
    return ConfigStatus::kBadInitialCovariance;
  }
  if (!std::isfinite(config.max_substep_psi_rad) || config.max_substep_psi_rad <= 0.0) {
    return ConfigStatus::kBadSubstep;
  }
  if (config.update_form != UpdateForm::kReferenceCorrelated &&
      config.update_form != UpdateForm::kPaper) {
    return ConfigStatus::kBadMeasurementNoise;
  }
  return ConfigStatus::kOk;
}

const char* config_status_name(ConfigStatus status) {
  switch (status) {
    case ConfigStatus::kOk:
      return "ok";
    case ConfigStatus::kBadWheelRadius:
      return "bad wheel radius";
    case ConfigStatus::kBadHalfBase:
      return "bad half base";
    case ConfigStatus::kBadProcessNoise:
      return "bad process noise Q";
    case ConfigStatus::kBadMeanSlip:
      return "bad mean slip";
    case ConfigStatus::kBadMeasurementNoise:
      return "bad measurement noise R or gains";
    case ConfigStatus::kBadGate:
      return "bad gate threshold";
    case ConfigStatus::kBadInitialPose:
      return "bad initial pose";
    case ConfigStatus::kBadInitialCovariance:
      return "bad initial covariance P0";
    case ConfigStatus::kBadSubstep:
      return "bad substep length";
  }
  return "unknown";
}

bool Estimator::retune(const FilterConfig& config) {
  FilterConfig tuned = config;
  tuned.initial_pose = config_.initial_pose;
  tuned.p0_diag = config_.p0_diag;
  if (!configured_ || check_config(tuned) != ConfigStatus::kOk) {
    return false;
  }
  config_ = tuned;
  r_diag_ = measurement_noise_of(tuned);
  return true;
}

bool Estimator::reset_pose(const geometry::Pose2& pose, const Vector3& p0_diag) {
  FilterConfig restarted = config_;
  restarted.initial_pose = pose;
  restarted.p0_diag = p0_diag;
  return configured_ && configure(restarted);
}

bool Estimator::configure(const FilterConfig& config) {
  if (check_config(config) != ConfigStatus::kOk) {
    return false;
  }
  config_ = config;
  r_diag_ = measurement_noise_of(config);
  x_ = Vector3(config.initial_pose.x_m, config.initial_pose.y_m,
               wrap_angle_rad(config.initial_pose.theta_rad));
  p_ = config.p0_diag.asDiagonal();
  dr_ = x_;
  counters_ = Counters{};
  configured_ = true;
  take_reference();
  return true;
}

void Estimator::take_reference() {
  ref_ = x_;
  if (config_.update_form == UpdateForm::kReferenceCorrelated) {
    p_ref_ = p_;
    c_ref_ = p_;  // the reference is the current state: their errors are the same
  } else {
    p_ref_.setZero();
    c_ref_.setZero();
  }
}

void Estimator::set_vision_reference() {
  RN_ASSERT(configured_);
  take_reference();
  ++counters_.reference_resets;
}

void Estimator::propagate(double dphi_left_rad, double dphi_right_rad) {
  RN_ASSERT(configured_);
  const double limit_rad = config::kEstimationMaxWheelRotationPerCallRad;
  if (!std::isfinite(dphi_left_rad) || !std::isfinite(dphi_right_rad) ||
      std::fabs(dphi_left_rad) > limit_rad || std::fabs(dphi_right_rad) > limit_rad) {
    ++counters_.bad_wheel_inputs;
    events::raise(kEventBadWheelInput, platform::Severity::kWarning,
                  static_cast<std::int32_t>(counters_.bad_wheel_inputs));
    return;
  }
  const Increment inc =
      wheel_increment(dphi_left_rad, dphi_right_rad, config_.wheel_radius_m, config_.half_base_m);
  const double travel_psi_rad = std::fabs(inc.dpsi_rad);
  if (travel_psi_rad == 0.0) {
    return;
  }
  ++counters_.propagations;

  // Dead reckoning: the exact arc in one piece.
  double dx_m = 0.0;
  double dy_m = 0.0;
  arc_chord(dr_(kTheta), inc.ds_m, inc.dtheta_rad, &dx_m, &dy_m);
  dr_(kX) += dx_m;
  dr_(kY) += dy_m;
  dr_(kTheta) = wrap_angle_rad(dr_(kTheta) + inc.dtheta_rad);

  // The filter: exact arcs per substep, whose transition Phi is exact too; the noise integral
  // of eq. (13), int Phi(s) Q Phi(s)^T dpsi over the substep, by Simpson's rule (exact for a
  // straight drive and for a turn in place).
  const double wanted = std::ceil(travel_psi_rad / config_.max_substep_psi_rad);
  const std::uint32_t max_substeps = config::kEstimationMaxSubsteps;
  const std::uint32_t n = wanted >= static_cast<double>(max_substeps)
                              ? max_substeps
                              : (wanted < 1.0 ? 1U : static_cast<std::uint32_t>(wanted));
  // The filter predicts what the wheels' motion realises on average on this terrain.
  double step_ds_m = inc.ds_m;
  double step_dtheta_rad = inc.dtheta_rad;
  if (inc.turn_in_place) {
    step_dtheta_rad *= 1.0 - config_.turn_slip;
  } else {
    step_ds_m *= 1.0 - config_.drive_slip;
    step_dtheta_rad += config_.veer_rad_per_m * std::fabs(step_ds_m);
  }
  const double h_psi_rad = travel_psi_rad / static_cast<double>(n);
  const double ds_m = step_ds_m / static_cast<double>(n);
  const double dtheta_rad = step_dtheta_rad / static_cast<double>(n);
  const Vector3& q = (inc.turn_in_place && config_.turn_noise_separate) ? config_.q_turn_per_psi
                                                                        : config_.q_per_psi;
  for (std::uint32_t k = 0; k < n; ++k) {
    const double theta_rad = x_(kTheta);
    arc_chord(theta_rad, ds_m, dtheta_rad, &dx_m, &dy_m);
    double mid_dx_m = 0.0;
    double mid_dy_m = 0.0;
    arc_chord(theta_rad + 0.5 * dtheta_rad, 0.5 * ds_m, 0.5 * dtheta_rad, &mid_dx_m, &mid_dy_m);
    Matrix3 phi = Matrix3::Identity();  // d x_end / d x_start of the arc
    phi(kX, kTheta) = -dy_m;
    phi(kY, kTheta) = dx_m;
    // eq. (13) integrated over the substep: P <- Phi P Phi^T + int Phi Q Phi^T.
    const Matrix3 qd = (h_psi_rad / 6.0) *
                       (transported_noise(q, dx_m, dy_m) +
                        4.0 * transported_noise(q, mid_dx_m, mid_dy_m) + Matrix3(q.asDiagonal()));
    p_ = symmetric_part(phi * p_ * phi.transpose() + qd);
    c_ref_ = phi * c_ref_;  // the reference does not move
    // eq. (8) or (12) integrated exactly at constant u.
    x_(kX) += dx_m;
    x_(kY) += dy_m;
    x_(kTheta) = wrap_angle_rad(theta_rad + dtheta_rad);
  }
  counters_.substeps += n;
  if (!finite()) {
    // Too costly per tick to copy the state first: fall back to the vision reference, the last
    // state the filter vouches for (the wheels' motion since is lost; safe mode follows).
    x_ = ref_;
    p_ = p_ref_;
    c_ref_ = p_ref_;
    dr_ = dr_.allFinite() ? dr_ : ref_;
    ++counters_.non_finite;
    events::raise(kEventNonFinite, platform::Severity::kError,
                  static_cast<std::int32_t>(counters_.non_finite));
  }
}

bool Estimator::finite() const {
  // A NaN or infinity anywhere makes the sum one too (a sum overflowing is a bound exceeded).
  return std::isfinite(x_.sum() + dr_.sum() + p_.sum() + c_ref_.sum());
}

bool Estimator::keep_if_finite(const Saved& before) {
  if (finite()) {
    return true;
  }
  x_ = before.x;
  dr_ = before.dr;
  p_ = before.p;
  c_ref_ = before.c_ref;
  ++counters_.non_finite;
  events::raise(kEventNonFinite, platform::Severity::kError,
                static_cast<std::int32_t>(counters_.non_finite));
  return false;
}

bool Estimator::add_wheel_uncertainty(double sd_left_rad, double sd_right_rad) {
  RN_ASSERT(configured_);
  if (!std::isfinite(sd_left_rad) || !std::isfinite(sd_right_rad) || !(sd_left_rad >= 0.0) ||
      !(sd_right_rad >= 0.0)) {
    return false;
  }
  // d(X, Y, theta) / d(phi) of a short step at heading theta (eqs. 8-10): each side moves the
  // centre by R/2 along the heading and turns it by -+R/(2B).
  const double half_r = 0.5 * config_.wheel_radius_m;
  const double c = half_r * std::cos(x_(kTheta));
  const double s = half_r * std::sin(x_(kTheta));
  const double turn = half_r / config_.half_base_m;
  const Vector3 left(c, s, -turn);
  const Vector3 right(c, s, turn);
  const Saved before = save();
  p_ = symmetric_part(p_ + (sd_left_rad * sd_left_rad) * left * left.transpose() +
                      (sd_right_rad * sd_right_rad) * right * right.transpose());
  if (!keep_if_finite(before)) {
    return false;
  }
  ++counters_.wheel_uncertainties;
  return true;
}

VisionOutcome Estimator::update_vision(const geometry::Pose2& motion_in_reference_frame,
                                       double noise_scale) {
  RN_ASSERT(configured_);
  const Vector3 m(motion_in_reference_frame.x_m, motion_in_reference_frame.y_m,
                  motion_in_reference_frame.theta_rad);
  if (!finite3(m) || !std::isfinite(noise_scale) || !(noise_scale > 0.0)) {
    ++counters_.vision_invalid;
    events::raise(kEventBadVisionInput, platform::Severity::kWarning,
                  static_cast<std::int32_t>(counters_.vision_invalid));
    return {VisionStatus::kInvalidInput, 0.0};
  }
  // eq. (14) less h(x) = x (H = I): the reference moved by the vision motion, rotated into the
  // world frame, minus the state; the heading wrapped once.
  const double c = std::cos(ref_(kTheta));
  const double s = std::sin(ref_(kTheta));
  const double step_x_m = c * m(kX) - s * m(kY);
  const double step_y_m = s * m(kX) + c * m(kY);
  const Vector3 innovation(ref_(kX) + step_x_m - x_(kX), ref_(kY) + step_y_m - x_(kY),
                           wrap_angle_rad(ref_(kTheta) + m(kTheta) - x_(kTheta)));

  // The innovation's error is J e_ref + rot v - e_x with J = d z / d reference = I + u e2^T,
  // u = (-step_y, step_x, 0), and v the vision motion's noise (R, rover frame). Its covariance S
  // and the cross-covariance P_cross = cov(e_x, -innovation error) = P - C J^T, written out
  // (J's one non-trivial column, R's 2 x 2 block): with the reference exact (kPaper: C = P_ref
  // = 0) S is P + R of eq. (16).
  const double u[3] = {-step_y_m, step_x_m, 0.0};
  const double rx = noise_scale * r_diag_(kX);
  const double ry = noise_scale * r_diag_(kY);
  const double r_world[3][3] = {{rx * c * c + ry * s * s, (rx - ry) * c * s, 0.0},
                                {(rx - ry) * c * s, rx * s * s + ry * c * c, 0.0},
                                {0.0, 0.0, noise_scale * r_diag_(kTheta)}};
  Matrix3 p_cross;
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) {
      p_cross(i, k) = p_(i, k) - c_ref_(i, k) - c_ref_(i, 2) * u[k];
    }
  }
  Matrix3 innovation_cov;
  for (int i = 0; i < 3; ++i) {
    for (int k = i; k < 3; ++k) {
      // P - C J^T - J C^T + J P_ref J^T + R, entry (i, k), i <= k.
      const double jpj =
          p_ref_(i, k) + u[i] * p_ref_(2, k) + p_ref_(i, 2) * u[k] + p_ref_(2, 2) * u[i] * u[k];
      innovation_cov(i, k) =
          p_cross(i, k) - c_ref_(k, i) - c_ref_(k, 2) * u[i] + jpj + r_world[i][k];
      innovation_cov(k, i) = innovation_cov(i, k);
    }
  }
  Matrix3 chol;
  if (!cholesky3(innovation_cov, &chol)) {
    ++counters_.vision_invalid;
    events::raise(kEventBadVisionInput, platform::Severity::kWarning,
                  static_cast<std::int32_t>(counters_.vision_invalid));
    return {VisionStatus::kInvalidInput, 0.0};
  }
  // With S = L L^T: the whitened innovation y = L^-1 innovation gives d2 = |y|^2.
  const Vector3 whitened = forward_substitute(chol, innovation);
  const double d2 = whitened.squaredNorm();
  if (!std::isfinite(d2)) {
    ++counters_.vision_invalid;
    events::raise(kEventBadVisionInput, platform::Severity::kWarning,
                  static_cast<std::int32_t>(counters_.vision_invalid));
    return {VisionStatus::kInvalidInput, 0.0};
  }
  if (config_.gate_enabled && d2 > config_.gate_chi2) {
    ++counters_.vision_rejected;
    ++counters_.rejections_in_a_row;
    const double milli = d2 * 1000.0;
    const std::int32_t arg0 = milli >= 2.0e9 ? 2'000'000'000 : static_cast<std::int32_t>(milli);
    events::raise(kEventVisionRejected, platform::Severity::kWarning, arg0,
                  static_cast<std::int32_t>(counters_.rejections_in_a_row));
    return {VisionStatus::kRejected, d2};
  }

  // eqs. (15)-(17) in square-root form: with W = P_cross L^-T, the gain of eq. (16) is
  // K = P_cross S^-1 = W L^-1, so x += K innovation = W y, and P -= K S K^T = W W^T, which is
  // what the Joseph form gives for this optimal gain, symmetric by construction.
  Matrix3 w;
  for (int row = 0; row < 3; ++row) {  // row i of W solves L w_i = (row i of P_cross)^T
    w.row(row) = forward_substitute(chol, p_cross.row(row).transpose()).transpose();
  }
  const Saved before = save();
  x_ += w * whitened;
  x_(kTheta) = wrap_angle_rad(x_(kTheta));
  for (int i = 0; i < 3; ++i) {
    for (int k = i; k < 3; ++k) {
      p_(i, k) -= w.row(i).dot(w.row(k));
      p_(k, i) = p_(i, k);
    }
  }
  if (!keep_if_finite(before)) {
    return {VisionStatus::kInvalidInput, d2};
  }

  ++counters_.vision_used;
  counters_.rejections_in_a_row = 0;
  take_reference();
  return {VisionStatus::kUsed, d2};
}

namespace {

// Completes an innovation whose h, innovation are set: S = H P H^T + diag(r0, r1), its inverse
// written out (no LU kernels in flight code) and the squared Mahalanobis distance.
void finish_innovation(const Matrix3& covariance, double r0, double r1, LandmarkInnovation* r) {
  Eigen::Matrix2d cov = r->h * covariance * r->h.transpose();
  cov(0, 0) += r0;
  cov(1, 1) += r1;
  const double off = 0.5 * (cov(0, 1) + cov(1, 0));
  const double det = cov(0, 0) * cov(1, 1) - off * off;
  r->valid = det > 0.0 && cov(0, 0) > 0.0 && std::isfinite(det);
  if (!r->valid) {
    r->mahalanobis_sq = HUGE_VAL;
    return;
  }
  r->inverse_cov << cov(1, 1) / det, -off / det,  //
      -off / det, cov(0, 0) / det;
  r->mahalanobis_sq = r->innovation.dot(r->inverse_cov * r->innovation);
}

}  // namespace

LandmarkInnovation landmark_innovation(const Vector3& state, const Matrix3& covariance,
                                       const LandmarkSighting& sighting) {
  LandmarkInnovation r{};
  const double c = std::cos(state(kTheta));
  const double s = std::sin(state(kTheta));
  const double dx_m = sighting.landmark_x_m - state(kX);
  const double dy_m = sighting.landmark_y_m - state(kY);
  const double hx_m = c * dx_m + s * dy_m;
  const double hy_m = -s * dx_m + c * dy_m;
  r.h << -c, -s, hy_m,  //
      s, -c, -hx_m;
  r.innovation << sighting.seen_x_m - hx_m, sighting.seen_y_m - hy_m;
  const double r_m2 = sighting.sigma_m * sighting.sigma_m;
  finish_innovation(covariance, r_m2, r_m2, &r);
  return r;
}

LineInnovation line_innovation(const Vector3& state, const Matrix3& covariance,
                               const LineSighting& sighting) {
  LineInnovation r{};
  const double nx = std::cos(sighting.normal_rad);
  const double ny = std::sin(sighting.normal_rad);
  const double c = std::cos(state(kTheta));
  const double s = std::sin(state(kTheta));
  // The seen point in the world, and its derivative by the heading.
  const double wx_m = state(kX) + c * sighting.seen_x_m - s * sighting.seen_y_m;
  const double wy_m = state(kY) + s * sighting.seen_x_m + c * sighting.seen_y_m;
  const double dwx_m = -s * sighting.seen_x_m - c * sighting.seen_y_m;
  const double dwy_m = c * sighting.seen_x_m - s * sighting.seen_y_m;
  r.h << nx, ny, nx * dwx_m + ny * dwy_m;
  r.innovation_m = sighting.distance_m - (nx * wx_m + ny * wy_m);
  r.variance_m2 = (r.h * covariance * r.h.transpose())(0, 0) + sighting.sigma_m * sighting.sigma_m;
  r.valid = r.variance_m2 > 0.0 && std::isfinite(r.variance_m2);
  r.mahalanobis_sq = r.valid ? r.innovation_m * r.innovation_m / r.variance_m2 : HUGE_VAL;
  return r;
}

VisionOutcome Estimator::refuse_sighting() {
  ++counters_.landmarks_invalid;
  events::raise(kEventBadVisionInput, platform::Severity::kWarning,
                static_cast<std::int32_t>(counters_.landmarks_invalid));
  return {VisionStatus::kInvalidInput, 0.0};
}

template <int N>
VisionOutcome Estimator::fuse_sighting(const Eigen::Matrix<double, 3, N>& gain,
                                       const Eigen::Matrix<double, N, 3>& h,
                                       const Eigen::Matrix<double, N, 1>& innovation, double r_m2,
                                       double d2, double gate_chi2, std::int32_t kind) {
  if (d2 > gate_chi2) {
    ++counters_.landmarks_rejected;
    const double milli = d2 * 1000.0;
    const std::int32_t arg0 = milli >= 2.0e9 ? 2'000'000'000 : static_cast<std::int32_t>(milli);
    events::raise(kEventLandmarkRejected, platform::Severity::kInfo, arg0, kind);
    return {VisionStatus::kRejected, d2};
  }
  const Saved before = save();
  x_ += gain * innovation;
  x_(kTheta) = wrap_angle_rad(x_(kTheta));
  // Joseph form; the updated error is (I - K H) e + K v, so the cross-covariance with the
  // reference's error becomes (I - K H) C.
  const Matrix3 keep = Matrix3::Identity() - gain * h;
  p_ = symmetric_part(keep * p_ * keep.transpose() + r_m2 * gain * gain.transpose());
  if (config_.update_form == UpdateForm::kReferenceCorrelated) {
    c_ref_ = keep * c_ref_;
  }
  if (!keep_if_finite(before)) {
    return {VisionStatus::kInvalidInput, d2};
  }
  ++counters_.landmarks_used;
  return {VisionStatus::kUsed, d2};
}

VisionOutcome Estimator::update_landmark(const LandmarkSighting& sighting) {
  RN_ASSERT(configured_);
  const bool finite = std::isfinite(sighting.landmark_x_m) &&
                      std::isfinite(sighting.landmark_y_m) && std::isfinite(sighting.seen_x_m) &&
                      std::isfinite(sighting.seen_y_m) && std::isfinite(sighting.sigma_m) &&
                      std::isfinite(sighting.gate_chi2);
  if (!finite || !(sighting.sigma_m > 0.0) || !(sighting.gate_chi2 > 0.0)) {
    return refuse_sighting();
  }
  const LandmarkInnovation in = landmark_innovation(x_, p_, sighting);
  if (!in.valid) {
    return refuse_sighting();
  }
  const Eigen::Matrix<double, 3, 2> gain = p_ * in.h.transpose() * in.inverse_cov;
  return fuse_sighting<2>(gain, in.h, in.innovation, sighting.sigma_m * sighting.sigma_m,
                          in.mahalanobis_sq, sighting.gate_chi2, 0);
}

VisionOutcome Estimator::update_line(const LineSighting& sighting) {
  RN_ASSERT(configured_);
  const bool finite = std::isfinite(sighting.normal_rad) && std::isfinite(sighting.distance_m) &&
                      std::isfinite(sighting.seen_x_m) && std::isfinite(sighting.seen_y_m) &&
                      std::isfinite(sighting.sigma_m) && std::isfinite(sighting.gate_chi2);
  const LineInnovation in = line_innovation(x_, p_, sighting);
  if (!finite || !(sighting.sigma_m > 0.0) || !(sighting.gate_chi2 > 0.0) || !in.valid) {
    return refuse_sighting();
  }
  const Vector3 gain = p_ * in.h.transpose() / in.variance_m2;
  return fuse_sighting<1>(gain, in.h, Eigen::Matrix<double, 1, 1>(in.innovation_m),
                          sighting.sigma_m * sighting.sigma_m, in.mahalanobis_sq,
                          sighting.gate_chi2, 1);
}

VisionOutcome Estimator::update_heading(const HeadingSighting& sighting) {
  RN_ASSERT(configured_);
  const bool finite = std::isfinite(sighting.heading_rad) && std::isfinite(sighting.sigma_rad) &&
                      std::isfinite(sighting.gate_chi2);
  if (!finite || !(sighting.sigma_rad > 0.0) || !(sighting.gate_chi2 > 0.0)) {
    return refuse_sighting();
  }
  const double r_rad2 = sighting.sigma_rad * sighting.sigma_rad;
  const double variance_rad2 = p_(kTheta, kTheta) + r_rad2;
  if (!(variance_rad2 > 0.0) || !std::isfinite(variance_rad2)) {
    return refuse_sighting();
  }
  const double innovation_rad = wrap_angle_rad(sighting.heading_rad - x_(kTheta));
  Eigen::Matrix<double, 1, 3> h = Eigen::Matrix<double, 1, 3>::Zero();
  h(0, kTheta) = 1.0;
  const Vector3 gain = p_.col(kTheta) / variance_rad2;
  return fuse_sighting<1>(gain, h, Eigen::Matrix<double, 1, 1>(innovation_rad), r_rad2,
                          innovation_rad * innovation_rad / variance_rad2, sighting.gate_chi2, 2);
}

bool Estimator::inflate(const Vector3& variance) {
  RN_ASSERT(configured_);
  if (!variance.allFinite() || (variance.array() < 0.0).any()) {
    return false;
  }
  const Saved before = save();
  p_ += variance.asDiagonal();
  return keep_if_finite(before);
}

}  // namespace rovernav::estimation
