#pragma once
// Range-map registration (paper section 2.2): iterative closest points minimising eq. (6) over
// closest-point matches of eq. (7) from a k-d tree, with Zhang's (1994) adaptive maximum match
// distance D_max and a closed-form rigid motion per iteration.
//
// FRAME CONVENTION. source = the CURRENT range map (points in the current rover frame); target =
// the PREVIOUS range map (points in the previous rover frame). The result (R, T) satisfies
//   R * source + T ~ target,
// so (R, T) is the pose of the current rover frame in the previous rover frame: the rover's motion
// since the previous map, expressed in the previous rover frame (x forward, y left, z up; origin
// on the ground under the rover centre). In-plane: dx_m = T.x (forward), dy_m = T.y (left),
// dtheta_rad = the rotation about z nearest to R (CCW positive), which stays right when small
// roll and pitch remain. The initial guess (dead reckoning in flight) uses the same convention.
//
// PAIRING. Matches and Zhang's statistics use the closest target point of eq. (7). With
// Surface::kTangentPlanes the closed-form step pairs each source point with the foot of its
// perpendicular on the tangent plane of that closest point, a closer approximation of d(x, S) in
// eq. (6): on ground-dominated range maps, pairs with the sample points themselves hold the
// in-plane motion to the other map's sampling grid (tests/fsw/registration, synthetic maps, a
// 15-degree turn with 27 cm of travel from a guess 50 % short: 0.5 deg and 2 cm off with points,
// 0.1 deg and 1.4 mm with tangent planes). Tangent planes converge more slowly (flat-ground pairs
// still vote against sliding), which the acceleration below makes up for.
//
// Clouds are read through adaptors (point_cloud.hpp) and never copied. Memory per instance:
// Capacity * (2 index + 1 axis) bytes for the tree, Capacity * 1 index for the matches (an index
// is 2 bytes up to 65,534 points), Capacity * 4 bytes of match slack and Capacity * 3 bytes of
// quantised target normals.
//
// KEPT MATCHES. A search for the closest target point also finds the second closest (or that none
// lies within the bound); half the gap between them, less a rounding margin, is how far the moved
// source point may travel before another target point can be closer (triangle inequality). A
// step from (R, T) to (R', T') moves source point x by at most a |x - c| + b, with c the source's
// centroid, a = |R' - R|_2 = 2 sin(angle / 2) and b = |(R' - R) c + T' - T|. While a point's
// travel since its search (the sums of a and b over the steps since) is below its slack, its
// match is kept without a search. The match is the one the search would return, so
// registrations are unchanged; only the searches go.
//
// KEPT MISSES. A source point that found no target point within D_max knows that every one lies
// at least that far away (or, when its kept match fell outside D_max, at that match's distance),
// less the rounding margin. While that distance, less its travel since, is still at least the
// next D_max, the search would again find nothing and is not made.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fsw/config/registration_config.hpp"
#include "fsw/events/events.hpp"
#include "fsw/registration/adaptive_threshold.hpp"
#include "fsw/registration/kd_tree.hpp"
#include "fsw/registration/rigid_motion.hpp"
#include "platform/assert.hpp"

namespace rovernav::registration {

enum EventId : std::uint16_t {
  kEventBadInput = events::kRegistrationBase + 1,       //!< arg0 source points, arg1 target points
  kEventTooFewMatches = events::kRegistrationBase + 2,  //!< arg0 matches, arg1 iteration
  kEventDiverged = events::kRegistrationBase + 3,       //!< arg0 iteration, arg1 |T| in mm
  kEventDegenerate = events::kRegistrationBase + 4,     //!< arg0 matches, arg1 iteration
  kEventNotConverged = events::kRegistrationBase + 5,   //!< arg0 iterations, arg1 mu in um
};

//! Outcome of a registration. Only kOk carries a motion to use.
enum class Status : std::uint8_t {
  kOk,             //!< R, T estimated (check `converged` too)
  kTooFewMatches,  //!< fewer pairs than min_matches or min_matched_fraction of the source
  kDiverged,       //!< the motion left the allowed correction of the initial guess, or not finite
  kBadInput,       //!< empty, oversized or non-finite cloud, no target set, or a non-rigid guess
  kDegenerate,     //!< matched pairs (nearly) collinear: the rotation is not determined
};

//! What a source point is paired with on the target surface S of eq. (6).
enum class Surface : std::uint8_t {
  kPoints,         //!< the closest target point itself: eq. (7) as written
  kTangentPlanes,  //!< its foot on the closest point's tangent plane (fitted to neighbours)
};

//! Registration parameters; configure() validates them.
struct Config {
  Surface surface;                      //!< pairing; kTangentPlanes for range maps (see below)
  std::uint32_t max_iterations;         //!< 1 .. config::kIcpIterationLimit
  std::uint32_t max_source_points;      //!< moves every k-th source point, at most this many
                                        //!< (0: all; else at least min_matches)
  double data_resolution_m;             //!< D; 0 = estimate from the target (median NN spacing)
  double initial_max_distance_m;        //!< D_max^0; 0 = 20 D (Zhang)
  double min_max_distance_m;            //!< floor of D_max; 0 = 1 D
  double convergence_translation_m;     //!< converged when the change of T still to come ...
  double convergence_rotation_rad;      //!< ... and of R are below these (see StepExtrapolator)
  double max_correction_translation_m;  //!< diverged when |T - T_initial| exceeds this
  double max_correction_rotation_rad;   //!< diverged when angle(R R_initial^T) exceeds this
  std::uint32_t min_matches;            //!< too few: pairs in any iteration below this (>= 3)
  double min_matched_fraction;          //!< too few: final pairs below this fraction of the source
  bool accelerate;                      //!< extrapolate runs of aligned, shrinking steps
};

//! The navigation sequencer's defaults (fsw/config/registration_config.hpp).
Config default_config();

//! True when every field of `config` is in range.
bool is_valid(const Config& config);

//! A short lower-case name of a status ("too few matches").
const char* status_name(Status status);

//! What a registration found; R and T follow the frame convention above.
struct Result {
  Status status;                //!< kOk or why not
  Eigen::Matrix3d rotation;     //!< R (the last estimate, also on failure)
  Eigen::Vector3d translation;  //!< T in metres
  double dx_m;                  //!< forward motion, previous rover frame
  double dy_m;                  //!< leftward motion, previous rover frame
  double dtheta_rad;            //!< heading change, CCW about z
  std::uint32_t iterations;     //!< iterations run
  bool converged;               //!< the change of motion fell below the convergence bounds
  double matched_fraction;      //!< pairs used in the last iteration / source points
  std::uint32_t matches;        //!< pairs used in the last iteration
  double mu_m;                  //!< mean distance of those pairs
  double sigma_m;               //!< their standard deviation
  double resolution_m;          //!< the data resolution D used
  double max_distance_m;        //!< the last D_max
  std::uint16_t case_iterations[kThresholdCases];  //!< iterations per ThresholdCase
  std::uint32_t extrapolations;                    //!< accelerated steps taken
};

namespace detail {
//! Step analysis and acceleration after Besl and McKay (1992, accelerated ICP). ICP converges
//! linearly: its steps shrink by a near-constant ratio rho along a near-constant direction. Two
//! successive steps count as aligned when they agree within 10 degrees (rotation scaled by the
//! source's RMS radius to compare with translation). Then the motion still to come is about
//! 1 / (1 - rho) steps, which the convergence test uses (a small step of a slow series is not
//! convergence), and acceleration takes rho / (1 - rho) of them at once (at most
//! config::kIcpMaxExtrapolationSteps); the next matching corrects any overshoot.
class StepExtrapolator {
 public:
  //! Forgets the previous step; `length_m` scales rotation against translation (> 0).
  void reset(double length_m);
  //! Records the ICP step from (r0, t0) to (r1, t1); returns the factor (>= 1) by which the
  //! motion still to come is estimated to exceed this step.
  double observe(const Eigen::Matrix3d& r0, const Eigen::Vector3d& t0, const Eigen::Matrix3d& r1,
                 const Eigen::Vector3d& t1);
  //! After observe(): extends (*r1, *t1) along the step when the series allows; true if so.
  bool extend(Eigen::Matrix3d* r1, Eigen::Vector3d* t1);

 private:
  double length_m_ = 1.0;
  bool have_last_ = false;
  bool extendable_ = false;
  double steps_ = 0.0;
  double to_come_ = 1.0;
  double last_[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  double turn_angle_rad_ = 0.0;
  Eigen::Vector3d turn_axis_ = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d shift_m_ = Eigen::Vector3d::Zero();
};

//! Fills dx, dy, dtheta from R, T, sets the status and raises its event.
void finish(Status status, std::size_t source_points, std::size_t target_points, Result* result);
//! The median of values[0..count) (reorders them); count >= 1.
float median(float* values, std::size_t count);
//! The unit normal (times 127) of the plane through `count` points, or zeros when they are not
//! planar enough (config::kIcpMinPlanarity).
void plane_normal(const Eigen::Vector3f* points, std::size_t count, std::int8_t normal[3]);

//! The tangent-plane normal of target point j from its nearest neighbours in `tree`.
template <class Tree, class Cloud>
void tangent_plane_normal(const Tree& tree, const Cloud& cloud, std::size_t j,
                          std::int8_t normal[3]) {
  static_assert(config::kIcpNormalNeighbours <= Tree::kMaxNeighbours, "too many neighbours");
  Neighbour neighbours[config::kIcpNormalNeighbours];
  const std::size_t found = tree.nearest_k(cloud, cloud.point(j), config::kIcpNormalNeighbours,
                                           std::numeric_limits<float>::infinity(), neighbours);
  Eigen::Vector3f points[config::kIcpNormalNeighbours];
  for (std::size_t k = 0; k < found; ++k) {
    points[k] = cloud.point(neighbours[k].index);
  }
  plane_normal(points, found, normal);
}
}  // namespace detail

//! An ICP's arrays (the target's tree, the matches, the target normals), apart from it so that
//! the owner places them: a static StaticIcp, or a stage's scratch. Plain data: no constructor.
template <std::size_t Capacity>
struct IcpStorage {
  KdTreeStorage<Capacity> tree;
  KdIndex<Capacity> match[Capacity];  // closest target point per source point, or kNoMatch
  // Per source point with a match: its slack (m) plus its travel bound when it was searched.
  float slack_m[Capacity];
  // Unit normal of each target point's tangent plane times 127; all zero when it has none.
  std::int8_t normal[Capacity][3];
};

//! Zhang's adaptive ICP over clouds of up to Capacity points each (source and target). Its arrays
//! are attached storage; they hold nothing between one register_maps() and the next.
template <std::size_t Capacity>
class Icp {
 public:
  using Tree = KdTree<Capacity>;
  using Index = typename Tree::Index;
  using Storage = IcpStorage<Capacity>;
  static constexpr Index kNoMatch = static_cast<Index>(~static_cast<Index>(0));
  //! A normal's first component until its tangent plane is fitted (fitted ones are within +-127).
  static constexpr std::int8_t kNormalPending = -128;

  Icp() = default;

  //! Gives the ICP its arrays; the target must be set again.
  void attach(Storage* storage) {
    RN_ASSERT(storage != nullptr);
    tree_.attach(&storage->tree);
    match_ = storage->match;
    slack_m_ = storage->slack_m;
    normal_ = storage->normal;
    target_points_ = 0;
    resolution_m_ = 0.0;
  }

  //! Validates and stores `config`; false (and unconfigured) when it is out of range.
  bool configure(const Config& config);

  //! Indexes the target (previous range map) and fixes its data resolution D; kBadInput when it
  //! is empty, above Capacity, non-finite, or D cannot be estimated. Can run while the rover
  //! moves, before the next map exists.
  template <class Target>
  Status set_target(const Target& target);

  //! Registers `source` onto the target given to set_target (pass the same cloud again), from
  //! the initial guess (R0, T0).
  template <class Source, class Target>
  Result register_source(const Source& source, const Target& target,
                         const Eigen::Matrix3d& initial_rotation,
                         const Eigen::Vector3d& initial_translation);

  //! As above, with the initial guess as an isometry.
  template <class Source, class Target>
  Result register_source(const Source& source, const Target& target,
                         const Eigen::Isometry3d& initial) {
    return register_source(source, target, Eigen::Matrix3d(initial.linear()),
                           Eigen::Vector3d(initial.translation()));
  }

  //! set_target(target) then register_source(source, target, initial).
  template <class Source, class Target>
  Result register_maps(const Source& source, const Target& target,
                       const Eigen::Isometry3d& initial);

  //! The stored configuration.
  const Config& config() const { return config_; }
  //! The data resolution D of the current target (0 before set_target).
  double resolution_m() const { return resolution_m_; }
  //! The tree over the current target.
  const Tree& tree() const { return tree_; }

 private:
  static constexpr std::int8_t kNoNormal[3] = {0, 0, 0};

  //! The closest target point to x strictly within max_m (as KdTree::nearest() finds it) and the
  //! slack of the match (see KEPT MATCHES), offset by the travel so far.
  template <class Target>
  bool search_match(const Target& target, const Eigen::Vector3f& x, float max_m, double travel_m,
                    Neighbour* match, float* slack_m) const {
    Neighbour two[2];
    const std::size_t found = tree_.nearest_k(target, x, 2U, max_m, two);
    if (found == 0U) {
      return false;
    }
    *match = two[0];
    const double first_m = std::sqrt(static_cast<double>(two[0].squared_distance_m2));
    const double second_m =
        found == 2U ? std::sqrt(static_cast<double>(two[1].squared_distance_m2)) : max_m;
    // Float rounding of the moved points and of the distances, well above its size.
    const double margin_m = config::kIcpKeptMatchMarginM + 1.0e-5 * second_m;
    *slack_m = static_cast<float>(0.5 * (second_m - first_m) - margin_m + travel_m);
    return true;
  }

  //! The slack of a source point with no match: every target point lay at least `distance_m`
  //! from it, less a rounding margin, offset by the travel so far (see KEPT MISSES).
  static float miss_slack_m(double distance_m, double travel_m) {
    const double margin_m = config::kIcpKeptMatchMarginM + 1.0e-5 * distance_m;
    return static_cast<float>(distance_m - margin_m + travel_m);
  }

  //! The tangent-plane normal of target point j, fitted on first use.
  template <class Target>
  const std::int8_t* normal_of(const Target& target, std::size_t j) {
    if (normal_[j][0] == kNormalPending) {
      detail::tangent_plane_normal(tree_, target, j, normal_[j]);
    }
    return normal_[j];
  }

  Config config_{};
  bool configured_ = false;
  double resolution_m_ = 0.0;
  std::size_t target_points_ = 0;
  Eigen::Vector3d target_centroid_ = Eigen::Vector3d::Zero();
  Tree tree_;
  Index* match_ = nullptr;
  float* slack_m_ = nullptr;
  std::int8_t (*normal_)[3] = nullptr;
};

//! An ICP with its own static arrays (host tools and tests; make it static, not a local).
template <std::size_t Capacity>
class StaticIcp final : public Icp<Capacity> {
 public:
  StaticIcp() { this->attach(&storage_); }
  StaticIcp(const StaticIcp&) = delete;
  StaticIcp& operator=(const StaticIcp&) = delete;

 private:
  typename Icp<Capacity>::Storage storage_;
};

template <std::size_t Capacity>
bool Icp<Capacity>::configure(const Config& config) {
  configured_ = is_valid(config);
  if (configured_) {
    config_ = config;
  }
  return configured_;
}

template <std::size_t Capacity>
template <class Target>
Status Icp<Capacity>::set_target(const Target& target) {
  RN_ASSERT(configured_ && tree_.attached());
  target_points_ = 0;
  resolution_m_ = 0.0;
  if (!tree_.build(target)) {
    detail::finish(Status::kBadInput, 0U, target.size(), nullptr);
    return Status::kBadInput;
  }
  const std::size_t n = target.size();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    sum += target.point(i).template cast<double>();
  }
  target_centroid_ = sum / static_cast<double>(n);
  double resolution_m = config_.data_resolution_m;
  if (resolution_m == 0.0) {
    // D: the median spacing to the nearest other point, over evenly spread samples.
    float spacing_m[config::kIcpResolutionSamples];
    std::size_t found = 0;
    const std::size_t samples =
        n < config::kIcpResolutionSamples ? n : config::kIcpResolutionSamples;
    for (std::size_t s = 0; s < samples; ++s) {
      Neighbour neighbour{};
      if (tree_.nearest_other(target, target.point(s * n / samples),
                              std::numeric_limits<float>::infinity(), &neighbour)) {
        spacing_m[found++] = std::sqrt(neighbour.squared_distance_m2);
      }
    }
    resolution_m = found == 0U ? 0.0 : static_cast<double>(detail::median(spacing_m, found));
  }
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m)) {
    detail::finish(Status::kBadInput, 0U, n, nullptr);
    return Status::kBadInput;
  }
  resolution_m_ = resolution_m;
  // Tangent planes are fitted when a pair first needs one (target points outside the overlap
  // never do), once per target.
  for (std::size_t j = 0; j < n; ++j) {
    normal_[j][0] = kNormalPending;
  }
  target_points_ = n;
  return Status::kOk;
}

template <std::size_t Capacity>
template <class Source, class Target>
Result Icp<Capacity>::register_maps(const Source& source, const Target& target,
                                    const Eigen::Isometry3d& initial) {
  if (set_target(target) != Status::kOk) {
    Result result{};
    result.rotation = initial.linear();
    result.translation = initial.translation();
    detail::finish(Status::kBadInput, source.size(), target.size(), &result);
    return result;
  }
  return register_source(source, target, initial);
}

template <std::size_t Capacity>
template <class Source, class Target>
Result Icp<Capacity>::register_source(const Source& source, const Target& target,
                                      const Eigen::Matrix3d& initial_rotation,
                                      const Eigen::Vector3d& initial_translation) {
  RN_ASSERT(configured_);
  Result result{};
  result.rotation = initial_rotation;
  result.translation = initial_translation;
  result.resolution_m = resolution_m_;
  const std::size_t m = source.size();
  const bool target_ok = target_points_ > 0U && target.size() == target_points_;
  if (!target_ok || m == 0U || m > Capacity || !is_rotation(initial_rotation, 1.0e-6) ||
      !initial_translation.allFinite()) {
    detail::finish(Status::kBadInput, m, target.size(), &result);
    return result;
  }
  // The source points moved: every stride-th, spread evenly through the cloud.
  const std::size_t cap = config_.max_source_points;
  const std::size_t stride = cap == 0U || m <= cap ? 1U : (m + cap - 1U) / cap;
  const std::size_t used = (m + stride - 1U) / stride;
  Eigen::Vector3d source_sum = Eigen::Vector3d::Zero();
  double source_sum_m2 = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    if (!source.point(i).allFinite()) {
      detail::finish(Status::kBadInput, m, target.size(), &result);
      return result;
    }
  }
  for (std::size_t i = 0; i < m; i += stride) {
    const Eigen::Vector3f x = source.point(i);
    source_sum += x.cast<double>();
    source_sum_m2 += static_cast<double>(x.squaredNorm());
  }
  const Eigen::Vector3d source_centroid = source_sum / static_cast<double>(used);
  const double radius_m2 =
      source_sum_m2 / static_cast<double>(used) - source_centroid.squaredNorm();
  detail::StepExtrapolator extrapolator;
  extrapolator.reset(radius_m2 > 0.0 ? std::sqrt(radius_m2) : 1.0);

  const double d_m = resolution_m_;
  const double floor_m = config_.min_max_distance_m > 0.0
                             ? config_.min_max_distance_m
                             : config::kIcpMinMaxDistanceResolutions * d_m;
  double max_distance_m = config_.initial_max_distance_m > 0.0
                              ? config_.initial_max_distance_m
                              : config::kIcpInitialMaxDistanceResolutions * d_m;
  if (max_distance_m < floor_m) {
    max_distance_m = floor_m;
  }
  // Every iteration needs min_matches pairs; the matched fraction is judged at the end only,
  // since Zhang's xi may cut deep into a bad first registration on purpose.
  const std::uint32_t needed = config_.min_matches;
  Eigen::Matrix3d rotation = initial_rotation;
  Eigen::Vector3d translation = initial_translation;
  RigidMotionAccumulator pairs;

  Eigen::Matrix3d previous_rotation = Eigen::Matrix3d::Identity();
  Eigen::Matrix3f previous_r_f = Eigen::Matrix3f::Identity();
  Eigen::Vector3f previous_t_f = Eigen::Vector3f::Zero();
  // Travel bounds since the first iteration: per metre from the source's centroid, and common.
  double travel_per_m = 0.0;
  double travel_m = 0.0;
  const Eigen::Vector3f centroid_f = source_centroid.cast<float>();
  for (std::uint32_t iteration = 1; iteration <= config_.max_iterations; ++iteration) {
    result.iterations = iteration;
    const Eigen::Matrix3f r_f = rotation.cast<float>();
    const Eigen::Vector3f t_f = translation.cast<float>();
    const float max_f = static_cast<float>(max_distance_m);
    // Closest points, eq. (7), closer than D_max of the previous iteration.
    if (iteration > 1U) {
      // |R' - R|_2 = 2 sin(angle / 2) for rotations, plus the float casts' rounding.
      const double angle_rad = rotation_angle_rad(rotation * previous_rotation.transpose());
      travel_per_m += 2.0 * std::sin(0.5 * angle_rad) * (1.0 + 1.0e-6) + 1.0e-6;
      const Eigen::Matrix3d turn = r_f.cast<double>() - previous_r_f.cast<double>();
      travel_m +=
          (turn * source_centroid + (t_f.cast<double>() - previous_t_f.cast<double>())).norm() *
          (1.0 + 1.0e-6);
    }
    previous_rotation = rotation;
    previous_r_f = r_f;
    previous_t_f = t_f;
    const float max2_f = Tree::bound_m2_of(max_f);
    std::uint32_t matched = 0;
    double sum_m = 0.0;
    double sum_m2 = 0.0;
    for (std::size_t i = 0; i < m; i += stride) {
      const Eigen::Vector3f x_source = source.point(i);
      const Eigen::Vector3f x = r_f * x_source + t_f;
      // The point's travel bound since the first iteration, its radius about c rounded up.
      const double radius_m = (x_source - centroid_f).norm() * (1.0F + 1.0e-5F) + 1.0e-6F;
      const double travel_i_m = travel_per_m * radius_m + travel_m;
      Neighbour neighbour{};
      bool found = false;
      if (iteration > 1U && match_[i] != kNoMatch &&
          static_cast<double>(slack_m_[i]) > travel_i_m) {
        // Still the closest point (see KEPT MATCHES); within D_max as the search would judge.
        neighbour = Neighbour{match_[i], Tree::squared_distance_m2(target.point(match_[i]), x)};
        found = neighbour.squared_distance_m2 < max2_f;
        if (!found) {
          // The closest point is this far: no other is nearer (see KEPT MISSES).
          slack_m_[i] = miss_slack_m(std::sqrt(static_cast<double>(neighbour.squared_distance_m2)),
                                     travel_i_m);
        }
      } else if (iteration > 1U && match_[i] == kNoMatch &&
                 static_cast<double>(slack_m_[i]) - travel_i_m >= static_cast<double>(max_f)) {
        found = false;  // still no target point within D_max (see KEPT MISSES)
      } else {
        found = search_match(target, x, max_f, travel_i_m, &neighbour, &slack_m_[i]);
        if (!found) {
          slack_m_[i] = miss_slack_m(static_cast<double>(max_f), travel_i_m);
        }
      }
      if (found) {
        match_[i] = static_cast<Index>(neighbour.index);
        const double d = std::sqrt(static_cast<double>(neighbour.squared_distance_m2));
        sum_m += d;
        sum_m2 += d * d;
        ++matched;
      } else {
        match_[i] = kNoMatch;
      }
    }
    if (matched < needed) {
      result.matches = matched;
      result.matched_fraction = static_cast<double>(matched) / static_cast<double>(used);
      detail::finish(Status::kTooFewMatches, m, target.size(), &result);
      return result;
    }
    const double mu_m = sum_m / matched;
    const double variance_m2 = sum_m2 / matched - mu_m * mu_m;
    const double sigma_m = variance_m2 > 0.0 ? std::sqrt(variance_m2) : 0.0;

    // Zhang's update of D_max from mu, sigma and D.
    const ThresholdCase which = threshold_case(mu_m, d_m);
    double xi_m = max_distance_m;
    if (which == ThresholdCase::kReallyBad) {
      std::uint32_t histogram[config::kIcpHistogramBins] = {};
      const double bin_width_m = max_distance_m / static_cast<double>(config::kIcpHistogramBins);
      for (std::size_t i = 0; i < m; i += stride) {
        if (match_[i] != kNoMatch) {
          const Eigen::Vector3f x = r_f * source.point(i) + t_f;
          const double d = static_cast<double>((x - target.point(match_[i])).norm());
          std::size_t bin = static_cast<std::size_t>(d / bin_width_m);
          bin = bin < config::kIcpHistogramBins ? bin : config::kIcpHistogramBins - 1U;
          ++histogram[bin];
        }
      }
      xi_m = histogram_valley_m(histogram, config::kIcpHistogramBins, bin_width_m);
    }
    ++result.case_iterations[static_cast<std::size_t>(which)];
    double next_m = next_max_distance_m(which, mu_m, sigma_m, xi_m);
    next_m = next_m < floor_m ? floor_m : next_m;

    // Keep the pairs within the new D_max and solve eq. (6) in closed form.
    pairs.reset(source_centroid, target_centroid_);
    const double next_m2 = next_m * next_m;
    double kept_sum_m = 0.0;
    double kept_sum_m2 = 0.0;
    for (std::size_t i = 0; i < m; i += stride) {
      if (match_[i] != kNoMatch) {
        const Eigen::Vector3f x = source.point(i);
        const Eigen::Vector3f moved = r_f * x + t_f;
        const Eigen::Vector3f y = target.point(match_[i]);
        const double d2 = static_cast<double>((moved - y).squaredNorm());
        if (d2 < next_m2) {
          const std::int8_t* q =
              config_.surface == Surface::kTangentPlanes ? normal_of(target, match_[i]) : kNoNormal;
          if (config_.surface == Surface::kTangentPlanes && (q[0] != 0 || q[1] != 0 || q[2] != 0)) {
            // The foot of the perpendicular from the moved point on y's tangent plane.
            const Eigen::Vector3f normal = Eigen::Vector3f(q[0], q[1], q[2]).normalized();
            pairs.add(x.cast<double>(), (moved - normal * normal.dot(moved - y)).cast<double>());
          } else {
            pairs.add(x.cast<double>(), y.cast<double>());
          }
          kept_sum_m += std::sqrt(d2);
          kept_sum_m2 += d2;
        }
      }
    }
    const std::uint32_t kept = pairs.count();
    result.matches = kept;
    result.matched_fraction = static_cast<double>(kept) / static_cast<double>(used);
    result.max_distance_m = next_m;
    if (kept < needed) {
      detail::finish(Status::kTooFewMatches, m, target.size(), &result);
      return result;
    }
    result.mu_m = kept_sum_m / kept;
    const double kept_variance_m2 = kept_sum_m2 / kept - result.mu_m * result.mu_m;
    result.sigma_m = kept_variance_m2 > 0.0 ? std::sqrt(kept_variance_m2) : 0.0;

    Eigen::Matrix3d next_rotation;
    Eigen::Vector3d next_translation;
    if (pairs.solve(&next_rotation, &next_translation) != SolveStatus::kOk) {
      detail::finish(Status::kDegenerate, m, target.size(), &result);
      return result;
    }
    const double step_rad = rotation_angle_rad(next_rotation * rotation.transpose());
    const double step_m = (next_translation - translation).norm();
    const double to_come =
        extrapolator.observe(rotation, translation, next_rotation, next_translation);
    const bool converged = to_come * step_m < config_.convergence_translation_m &&
                           to_come * step_rad < config_.convergence_rotation_rad;
    if (config_.accelerate && !converged &&
        extrapolator.extend(&next_rotation, &next_translation)) {
      ++result.extrapolations;
    }
    rotation = next_rotation;
    translation = next_translation;
    max_distance_m = next_m;
    result.rotation = rotation;
    result.translation = translation;
    const double correction_rad = rotation_angle_rad(rotation * initial_rotation.transpose());
    const double correction_m = (translation - initial_translation).norm();
    if (!rotation.allFinite() || !translation.allFinite() ||
        correction_rad > config_.max_correction_rotation_rad ||
        correction_m > config_.max_correction_translation_m) {
      detail::finish(Status::kDiverged, m, target.size(), &result);
      return result;
    }
    if (converged) {
      result.converged = true;
      break;
    }
  }
  detail::finish(
      result.matched_fraction < config_.min_matched_fraction ? Status::kTooFewMatches : Status::kOk,
      m, target.size(), &result);
  return result;
}

}  // namespace rovernav::registration
