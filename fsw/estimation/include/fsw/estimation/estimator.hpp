#pragma once
// State estimation (paper section 3): an extended Kalman filter that integrates wheel odometry
// (eqs. (8)-(13)) and corrects it with the rover motion measured by range-map registration
// (eqs. (14)-(17)). Dead reckoning alone is carried beside the filter.
//
// State x = [X, Y, theta] in the world frame (metres, radians CCW from +X); theta is wrapped
// into [-pi, pi) after every change.
//
// Noise model and the operator's gains:
//   Q = diag(q_X, q_Y, q_theta) is the process noise (wheel slip) per unit of psi, the wheel
//   rotation of eq. (9) or (11) in radians: X, Y in m^2/rad, theta in rad^2/rad. It accumulates
//   with |dpsi| whichever way the wheels turn (driving backwards adds noise too).
//   The mean slip (FilterConfig::drive_slip, turn_slip, veer_rad_per_m; zero by default) is
//   taken out of the prediction before Q applies: soft soil loses a steady share of every step.
//   R = diag(R_X, R_Y, R_theta) is the variance of one vision motion (m^2, m^2, rad^2), in the
//   rover frame at the vision reference (x forward, y left), where registration measures it; it
//   is rotated into the world frame for the update (equal R_X and R_Y make that a no-op).
//   The gains G_j = sqrt(R_jj / Q_jj) of section 3.2 are the operator's knob: the operator sets Q
//   (how much the wheels slip on this terrain) and G, and R = G_j^2 Q_jj follows. G_j^2 is the
//   wheel rotation psi (rad) after which dead reckoning has gathered as much variance as one
//   vision motion carries (the heading's coupling into position aside): a larger G trusts the
//   wheels more and vision less.
//
// The vision reference (the contract with the navigation sequencer):
//   A vision motion is the rover's motion since the moment the reference range map was taken,
//   expressed in the rover frame at that moment. The filter keeps the pose (and covariance) it
//   had at that moment, the "vision reference", and forms eq. (14)'s measurement from it:
//   z = reference moved by the motion (rotated by the reference heading into the world frame).
//   - configure() makes the initial pose the reference (the first map is taken there).
//   - A USED update makes the updated state the new reference: the map just registered is taken
//     where the rover stands, so it is the next reference map.
//   - A REJECTED (or invalid) update leaves the reference unchanged: the next motion may still be
//     measured against the old reference map.
//   - set_vision_reference() makes the current state the reference without an update. Call it
//     when the sequencer starts a new reference map (the first map, or a new one after
//     registration failed or was rejected), at the pose where that map was taken, i.e. before the
//     next propagate(). After a rejection the sequencer normally does exactly this.
//   - Both rely on the rover standing still from taking a map to fusing its motion (stop, look,
//     think, move): wheel rotations in between would be attributed to the wrong reference.
//
// Consistency beyond the paper: the measurement z is built from the reference estimate, whose
// error is correlated with the current state's (the state is the reference propagated by the
// wheels). UpdateForm::kReferenceCorrelated carries that cross-covariance (as a stochastic clone
// of the reference), so the innovation covariance is the noise gathered since the reference plus
// R and the covariance stays consistent over many updates. UpdateForm::kPaper uses eqs. (15)-(17)
// literally (the reference taken as exact); it is identical to kReferenceCorrelated while the
// reference's covariance is zero (the first update from a surveyed start) and overconfident after.
//
// Also beyond the paper: a Mahalanobis gate (chi-square, 3 dof) rejects a vision motion that is
// inconsistent with the prediction; the filter then runs on dead reckoning alone until the next
// accepted update. Rejections are counted and raised as kEventVisionRejected.
#include <cstdint>

#include <Eigen/Core>

#include "fsw/events/events.hpp"
#include "fsw/geometry/pose2.hpp"

namespace rovernav::estimation {

//! Column vector of the state's size.
using Vector3 = Eigen::Matrix<double, 3, 1>;
//! Matrix of the state's size.
using Matrix3 = Eigen::Matrix<double, 3, 3>;

//! Indices of the state vector.
enum StateIndex : int { kX = 0, kY = 1, kTheta = 2, kStateSize = 3 };
static_assert(static_cast<int>(kStateSize) == static_cast<int>(Vector3::RowsAtCompileTime),
              "state is [X, Y, theta]");

//! Events of this component.
enum EventId : std::uint16_t {
  kEventVisionRejected =
      events::kEstimationBase + 1,                    //!< arg0 d^2 x 1000, arg1 rejections in a row
  kEventBadWheelInput = events::kEstimationBase + 2,  //!< arg0 bad wheel inputs so far
  kEventBadVisionInput = events::kEstimationBase + 3,  //!< arg0 bad vision inputs so far
  kEventLandmarkRejected =
      events::kEstimationBase + 4,  //!< arg0 d^2 x 1000, arg1 0 rock, 1 row, 2 heading
  //! A computation produced a NaN or infinity; the state before it was kept. arg0 so far.
  kEventNonFinite = events::kEstimationBase + 5,
};

//! How R is given.
enum class MeasurementNoiseSpec : std::uint8_t {
  kVariances,  //!< r_diag is R
  kGains,      //!< gains are G; R_jj = G_j^2 Q_jj
};

//! Which form of the vision update (see the file comment).
enum class UpdateForm : std::uint8_t {
  kReferenceCorrelated,  //!< carries the reference's cross-covariance (consistent; the default)
  kPaper,                //!< eqs. (15)-(17) with the reference taken as exact
};

//! Everything the filter needs; default_filter_config() gives the flight defaults.
struct FilterConfig {
  double wheel_radius_m;  //!< R of eq. (8), > 0
  double half_base_m;     //!< B of eq. (8), half the wheel base, > 0
  Vector3 q_per_psi;      //!< diag Q per unit psi (m^2/rad, m^2/rad, rad^2/rad), >= 0
  //! Turns in place slip differently from drives (a skid steer's wheels scrub sideways): with
  //! turn_noise_separate, a turn in place integrates q_turn_per_psi instead of q_per_psi.
  bool turn_noise_separate;
  Vector3 q_turn_per_psi;  //!< diag Q per unit psi turning in place, >= 0 (when separate)
  //! The terrain's mean slip, which the filter's prediction takes out and dead reckoning keeps
  //! (an operator's calibration, like Q): a drive realises (1 - drive_slip) of the wheels'
  //! travel and veers by veer_rad_per_m per metre realised; a turn in place realises
  //! (1 - turn_slip) of the wheels' rotation. Q then models the slip about this mean.
  double drive_slip;             //!< [0, 1)
  double turn_slip;              //!< [0, 1)
  double veer_rad_per_m;         //!< finite, + = left
  MeasurementNoiseSpec r_spec;   //!< whether r_diag or gains define R
  Vector3 r_diag;                //!< diag R (m^2, m^2, rad^2), rover frame, > 0 (kVariances)
  Vector3 gains;                 //!< G (sqrt(rad)), > 0 with Q_jj > 0 (kGains)
  bool gate_enabled;             //!< reject vision motions beyond gate_chi2
  double gate_chi2;              //!< Mahalanobis distance squared threshold, > 0
  geometry::Pose2 initial_pose;  //!< start pose, world frame
  Vector3 p0_diag;               //!< diag of the initial covariance (m^2, m^2, rad^2), >= 0
  double max_substep_psi_rad;    //!< longest covariance integration substep, > 0
  UpdateForm update_form;        //!< form of the vision update
};

//! Why a configuration is refused (kOk when it is accepted).
enum class ConfigStatus : std::uint8_t {
  kOk,
  kBadWheelRadius,
  kBadHalfBase,
  kBadProcessNoise,
  kBadMeanSlip,
  kBadMeasurementNoise,
  kBadGate,
  kBadInitialPose,
  kBadInitialCovariance,
  kBadSubstep,
};

//! The flight defaults (fsw/config/estimation_config.hpp), starting at the origin with P0 = 0.
FilterConfig default_filter_config();

//! Checks a configuration without applying it.
ConfigStatus check_config(const FilterConfig& config);

//! Short name of a configuration status ("bad wheel radius").
const char* config_status_name(ConfigStatus status);

//! R (m^2, m^2, rad^2) that a configuration defines; meaningful when check_config() is kOk.
Vector3 measurement_noise_of(const FilterConfig& config);

//! What happened to one vision motion.
enum class VisionStatus : std::uint8_t {
  kUsed,          //!< fused; the updated state is the new vision reference
  kRejected,      //!< failed the gate; state and reference unchanged
  kInvalidInput,  //!< not finite or numerically unusable; state and reference unchanged
};

//! The outcome of update_vision().
struct VisionOutcome {
  VisionStatus status;    //!< used, rejected or invalid
  double mahalanobis_sq;  //!< innovation' S^-1 innovation (0 for kInvalidInput)
};

//! Counts since configure().
struct Counters {
  std::uint32_t propagations;         //!< propagate() calls that moved the state
  std::uint32_t substeps;             //!< covariance substeps integrated
  std::uint32_t bad_wheel_inputs;     //!< propagate() calls ignored (not finite or too large)
  std::uint32_t vision_used;          //!< vision motions fused
  std::uint32_t vision_rejected;      //!< vision motions rejected by the gate
  std::uint32_t vision_invalid;       //!< vision motions not finite or numerically unusable
  std::uint32_t rejections_in_a_row;  //!< rejections since the last used update
  std::uint32_t reference_resets;     //!< set_vision_reference() calls
  std::uint32_t landmarks_used;       //!< landmark sightings fused
  std::uint32_t landmarks_rejected;   //!< landmark sightings rejected by their gate
  std::uint32_t landmarks_invalid;    //!< landmark sightings not finite or unusable
  std::uint32_t non_finite;           //!< results not finite: undone (kEventNonFinite)
  std::uint32_t wheel_uncertainties;  //!< add_wheel_uncertainty() calls that widened P
};

//! One sighting of a landmark whose world position is known (e.g. a rock the operator designated
//! from orbital or descent imagery): where the rover saw it, in the rover frame now.
struct LandmarkSighting {
  double landmark_x_m;  //!< world frame
  double landmark_y_m;
  double seen_x_m;  //!< rover frame (x forward, y left)
  double seen_y_m;
  double sigma_m;    //!< standard deviation of the sighting per axis, > 0
  double gate_chi2;  //!< Mahalanobis distance squared threshold (2 dof), > 0
};

//! A sighting's innovation against a state and covariance: the measurement h(x) = Rot(theta)^T
//! (L - p), its Jacobian, the innovation covariance's inverse (H P H^T + sigma^2 I, written out:
//! no LU kernels in flight code) and the squared Mahalanobis distance. valid is false when that
//! covariance is not positive definite.
struct LandmarkInnovation {
  bool valid;
  Eigen::Matrix<double, 2, 3> h;
  Eigen::Matrix<double, 2, 1> innovation;
  Eigen::Matrix<double, 2, 2> inverse_cov;
  double mahalanobis_sq;
};
LandmarkInnovation landmark_innovation(const Vector3& state, const Matrix3& covariance,
                                       const LandmarkSighting& sighting);

//! One sighting of a straight landmark whose world line is known (e.g. a row of rocks the
//! operator designated): a point the rover saw on it, in the rover frame now. The measurement is
//! that the point lies on the line: n . (p + Rot(theta) s) = d, one number, which fixes the
//! position across the line and, through the point's offset along it, the heading a little; the
//! direction of the seen points is not used (a row's cluster gives it poorly).
struct LineSighting {
  double normal_rad;  //!< world frame: the line's normal direction
  double distance_m;  //!< world frame: n . q, the same for every point q of the line
  double seen_x_m;    //!< rover frame (x forward, y left): a point seen on the line
  double seen_y_m;
  double sigma_m;    //!< standard deviation of the point across the line, > 0
  double gate_chi2;  //!< Mahalanobis distance squared threshold (1 dof), > 0
};

//! A line sighting's innovation against a state and covariance: d - n . (p + Rot(theta) s), the
//! measurement's Jacobian [n^T, n . dRot/dtheta s], the innovation variance H P H^T + sigma^2
//! and the squared Mahalanobis distance; valid is false when the variance is not positive.
struct LineInnovation {
  bool valid;
  Eigen::Matrix<double, 1, 3> h;
  double innovation_m;
  double variance_m2;
  double mahalanobis_sq;
};
LineInnovation line_innovation(const Vector3& state, const Matrix3& covariance,
                               const LineSighting& sighting);

//! A world heading the rover saw directly (beyond the paper): e.g. a wall's direction, from the
//! principal axis of its points.
struct HeadingSighting {
  double heading_rad;  //!< world frame, CCW from +X
  double sigma_rad;    //!< standard deviation, > 0
  double gate_chi2;    //!< Mahalanobis distance squared threshold (1 dof), > 0
};

//! The extended Kalman filter of section 3 with dead reckoning beside it.
//! Wheel rotations that are not finite or exceed config::kEstimationMaxWheelRotationPerCallRad
//! are ignored, counted and raised (kEventBadWheelInput); so are non-finite vision motions
//! (kEventBadVisionInput). Not reentrant: propagate() and update_vision() must not preempt each
//! other (call them from one context, or under a platform::CriticalSection).
class Estimator {
 public:
  Estimator() = default;

  //! Applies a configuration and resets everything; false (nothing changed) if check_config()
  //! refuses.
  bool configure(const FilterConfig& config);
  //! Takes the noise, slip and gate of `config` (an operator's retuning) and keeps the state,
  //! covariance, dead reckoning and reference; false (nothing changes) when it is invalid or the
  //! filter is unconfigured.
  bool retune(const FilterConfig& config);
  //! Restarts the filter at `pose` with covariance diag `p0_diag` (and dead reckoning with it);
  //! false (nothing changes) when either is invalid or the filter is unconfigured.
  bool reset_pose(const geometry::Pose2& pose, const Vector3& p0_diag);

  //! Integrates the wheel rotations since the last call (mean per side, rad, forward positive).
  void propagate(double dphi_left_rad, double dphi_right_rad);

  //! Fuses the rover's motion since the vision reference, in the rover frame at the reference,
  //! with R times `noise_scale` (> 0; e.g. larger for a registration of sparse maps).
  VisionOutcome update_vision(const geometry::Pose2& motion_in_reference_frame,
                              double noise_scale = 1.0);

  //! Fuses a landmark sighting (beyond the paper): the measurement is the landmark's position in
  //! the rover frame, h(x) = Rot(theta)^T (L - p), a 2-D EKF update in Joseph form that also
  //! carries the vision reference's cross-covariance (the reference itself is not moved: call
  //! set_vision_reference() after fusing when the next registration should start here). Unlike a
  //! vision motion it measures the heading itself, not its change. kRejected when the sighting
  //! fails its gate; kInvalidInput when it is not finite or sigma or the gate is not positive.
  VisionOutcome update_landmark(const LandmarkSighting& sighting);

  //! Fuses a line sighting (beyond the paper): a 1-D EKF update in Joseph form, with the vision
  //! reference's cross-covariance carried as for a landmark. It corrects the position across the
  //! line, never along it. Counted with the landmarks; kRejected and kInvalidInput as there.
  VisionOutcome update_line(const LineSighting& sighting);

  //! Fuses a heading sighting (beyond the paper): a 1-D EKF update of theta in Joseph form, the
  //! vision reference's cross-covariance carried as for a landmark; the innovation is wrapped to
  //! [-pi, pi). Counted with the landmarks; kRejected and kInvalidInput as there.
  VisionOutcome update_heading(const HeadingSighting& sighting);

  //! The filter declares itself lost (beyond the paper): adds `variance` (m^2, m^2, rad^2) to the
  //! diagonal of its covariance, so that a landmark far from where it expects one can pass the
  //! gate; the estimate itself stays. False, and nothing changed, unless every entry is finite
  //! and >= 0.
  bool inflate(const Vector3& variance);

  //! A step whose wheel rotations were partly unknown (an encoder fault): after propagate() with
  //! the best estimate, widens the covariance by each side's rotation deviation (rad) through the
  //! motion's Jacobian at the present heading. False, and nothing changed, unless both are finite
  //! and >= 0.
  bool add_wheel_uncertainty(double sd_left_rad, double sd_right_rad);

  //! Makes the current state and covariance the vision reference without an update.
  void set_vision_reference();

  //! True once configure() succeeded.
  bool configured() const { return configured_; }
  //! The configuration in use (its initial pose is the last restart's).
  const FilterConfig& config() const { return config_; }
  //! The filtered pose.
  geometry::Pose2 state() const { return to_pose(x_); }
  //! The filtered state [X, Y, theta].
  const Vector3& state_vector() const { return x_; }
  //! The filtered state's covariance (symmetric positive semi-definite).
  const Matrix3& covariance() const { return p_; }
  //! The pose from dead reckoning alone (never corrected by vision).
  geometry::Pose2 dead_reckoning() const { return to_pose(dr_); }
  //! The vision reference pose (see the file comment).
  geometry::Pose2 vision_reference() const { return to_pose(ref_); }
  //! The measurement noise R in use (rover frame).
  const Vector3& measurement_noise() const { return r_diag_; }
  //! Counts since configure().
  const Counters& counters() const { return counters_; }
  //! True when the pose, covariance and dead reckoning are finite. Every operation that would
  //! leave a NaN or infinity undoes itself instead (propagate() falls back to the vision
  //! reference), so this holds unless memory is corrupted.
  bool finite() const;

 private:
  static geometry::Pose2 to_pose(const Vector3& v) { return {v(kX), v(kY), v(kTheta)}; }
  //! What an operation may change, to undo it.
  struct Saved {
    Vector3 x;
    Vector3 dr;
    Matrix3 p;
    Matrix3 c_ref;
  };
  Saved save() const { return Saved{x_, dr_, p_, c_ref_}; }
  //! True when the state is finite; otherwise restores `before`, counts and raises.
  bool keep_if_finite(const Saved& before);
  void take_reference();
  //! Counts and raises a landmark or line sighting that cannot be used.
  VisionOutcome refuse_sighting();
  //! The EKF update in Joseph form of an N-D landmark or line sighting with noise r_m2 I, once
  //! the innovation's squared Mahalanobis distance d2 has passed (or failed) its gate.
  template <int N>
  VisionOutcome fuse_sighting(const Eigen::Matrix<double, 3, N>& gain,
                              const Eigen::Matrix<double, N, 3>& h,
                              const Eigen::Matrix<double, N, 1>& innovation, double r_m2, double d2,
                              double gate_chi2, std::int32_t kind);

  FilterConfig config_{};
  bool configured_ = false;
  Vector3 r_diag_ = Vector3::Zero();
  Vector3 x_ = Vector3::Zero();
  Matrix3 p_ = Matrix3::Zero();
  Vector3 ref_ = Vector3::Zero();
  Matrix3 p_ref_ = Matrix3::Zero();  // the reference's covariance
  Matrix3 c_ref_ = Matrix3::Zero();  // cov(state error, reference error)
  Vector3 dr_ = Vector3::Zero();
  Counters counters_{};
};

//! Built-in test on `scratch` (a known arc and update); leaves it configured with the defaults.
bool self_check(Estimator& scratch);

}  // namespace rovernav::estimation
