#pragma once
// Bounds and defaults of the navigation executive (the stop-look-think-move iteration).
#include <cstddef>
#include <cstdint>

namespace rovernav::config {

constexpr std::uint32_t kMaxNavigationIterations = 1000;    //!< hard bound on one mission
constexpr std::uint32_t kDefaultNavigationIterations = 80;  //!< the paper's reactive trial length
constexpr std::uint32_t kMinRegistrationPoints = 30;  //!< a thinner range map is not registered
//! A vision motion that claims more than this over one iteration is a registration failure.
constexpr double kMaxVisionStepM = 0.6;
constexpr double kMaxVisionTurnRad = 0.6;
//! After a failed or rejected registration, a reference map this many iterations old is replaced
//! by the latest map. 1 replaces it at once: keeping it for 3 iterations, so that the next map
//! measures the failed step too, made the bench's reactive trial worse (filter mean error 1.79 m
//! against 1.04 m, seed 1, measured with an earlier registration), as longer motions registered
//! less reliably.
constexpr std::uint32_t kMaxReferenceAgeIterations = 1;
//! The executive refines range-map points nearer than this to the requested level. Farther than
//! the danger distance (config::kDangerDistanceM, the reactive corridor): the rock-only maps of a
//! sand pit hold too few points at 1 m for registration (bench, unobstructed trial, seed 10:
//! vision yaw error 0.058 rad rms per step refining to 1.0 m, 0.026 rad to 2.5 m).
constexpr double kRefineDistanceM = 2.5;
//! Range-map points farther than this from the rover are not registered.
constexpr double kRegistrationRangeM = 3.0;
//! Bounds of the scale on R for a registration's number of matched pairs
//! (ExecutiveConfig::vision_noise_reference_matches).
constexpr double kVisionNoiseScaleMin = 0.25;
constexpr double kVisionNoiseScaleMax = 16.0;
//! A registration whose matched pairs lie farther apart than this on average has failed.
constexpr double kMaxRegistrationMuM = 1.0;

// Landmarks (beyond the paper): rocks whose world position and radius the operator designated
// are sighted as obstacle clusters of the range map and fused as positions in the rover frame.
constexpr std::size_t kMaxLandmarks = 64;  //!< designated rocks the executive holds
//! Line landmarks the executive holds: designated rows of rocks and wall faces (a pit has four).
constexpr std::size_t kMaxLineLandmarks = 8;
//! A cluster's centroid lies on the rock's near face: the sighting is moved this many radii
//! farther from the rover.
constexpr double kLandmarkCentroidShift = 0.4;
//! Sighting sigma per axis (m) out to kLandmarkSigmaRangeM, growing with the square of the range
//! beyond it (stereo's range error does): 1.5 to 2 times the errors measured below.
constexpr double kLandmarkSigmaM = 0.05;
constexpr double kLandmarkSigmaRangeM = 1.5;
constexpr double kLandmarkGateChi2 = 13.8;  //!< chi-square, 2 dof, 99.9 %
//! A cluster is a sighting of the designated rock it is nearest to in the filter's gate, never
//! farther than this from where the filter expects it (m), when no other rock is in the gate or
//! within kLandmarkAmbiguityM farther.
constexpr double kLandmarkMatchM = 1.0;
constexpr double kLandmarkAmbiguityM = 0.3;
//! Two sightings of one map agree when their distance apart differs from their rocks' by less
//! than this (m): it does not depend on the filter's error.
constexpr double kLandmarkPairToleranceM = 0.15;
// How well clusters sight rocks (`rovernav-bench --landmarks 1`, unobstructed seed 1, 107
// sightings against the true rock): within 2 m and 0.85 rad of the heading they err 0.02-0.035 m
// rms along and 0.013-0.030 m across the line of sight; from 2 to 2.5 m 0.066 and 0.093 m (hence
// the sigma's growth); beyond 0.85 rad, where the view's edge (60 degrees) cuts the rock, 0.05-0.08
// m across, up to 0.26 m. Keeping only sightings within 2 m lost too many of them (unobstructed
// seeds 1-8: goals 5 to 3 against the paper's setup).
constexpr double kLandmarkMaxRangeM = 2.5;       //!< farther clusters are not sightings
constexpr double kLandmarkMaxBearingRad = 0.85;  //!< nor are clusters farther off the heading
//! A cluster sights a rock when its semi-major axis is between these many radii (plus the margin).
constexpr double kLandmarkMinSizeRadii = 0.5;
constexpr double kLandmarkMaxSizeRadii = 2.0;
constexpr double kLandmarkSizeMarginM = 0.1;
//! A rock is fused again only once the rover has moved this far or turned this much since.
constexpr double kLandmarkRefixDistanceM = 0.3;
constexpr double kLandmarkRefixTurnRad = 0.35;
//! Designated rocks smaller than this are sighted but not fused.
constexpr double kLandmarkMinFixRadiusM = 0.2;
//! A map's only sighting stands within kLandmarkLoneMatchM plus kLandmarkLoneMatchRad per metre
//! of range of where the filter expects the rock. A filter that overrates its own error (sigma
//! 0.33 m, true error 0.07 m) opens its gate wide enough to take another cluster near the rover
//! for a rock; in the three such fixes of obstructed seeds 21-40 (`--landmarks 1`, an
//! instrumented build) the lone sighting lay 0.69-0.86 m from where the rock was expected, and
//! the filter went 0.45-0.76 m off, sure of itself (tools/bench/README.md, "Landmarks").
//! Sightings that were right lay within 0.10-0.48 m.
constexpr double kLandmarkLoneMatchM = 0.3;
constexpr double kLandmarkLoneMatchRad = 0.1;
//! ... and only when the filter expects the rock within this of its heading: the cameras' view
//! (60 degrees either side). The bad lone fixes of obstructed seeds 5, 21 and 34 (an instrumented
//! build) were of rocks the filter expected 71-85 degrees off its heading, behind the view's
//! edge; the right lone fixes seen, 29-49 degrees.
constexpr double kLandmarkLoneViewRad = 1.0471975511965976;
// Rows (line landmarks): rocks closer than the rover's width make one cluster, which fits no
// rock; its principal axis and near face give the row's direction and distance instead.
//! A cluster is a sighting of a row when its semi-major axis is at least this (m) ...
constexpr double kLineMinSemiAxisM = 0.5;
//! ... and this many times its semi-minor axis (a line, not a blob) ...
constexpr double kLineMinAspect = 3.0;
//! ... and its centroid, placed with the filter's pose, lies on the row or within this of its
//! ends (m).
constexpr double kLineEndMarginM = 0.5;
//! ... and its major axis lies within this of the row's direction, as the filter expects it
//! (rad). A cluster's axis gives the row's direction poorly (0.11 rad rms, up to 0.30: seeds 1-3
//! of the obstructed trial, 18 sightings against the true pose, an instrumented build), so the
//! sighting fused is a point on the row, not its direction.
constexpr double kLineMaxSkewRad = 0.4;
constexpr double kLineGateChi2 = 10.83;  //!< chi-square, 1 dof, 99.9 %
// Relocalisation on a wall (navigation::find_lost_wall). In unobstructed seed 9 the south wall
// was in view as a line cluster on 60 iterations while the filter, 0.24-1.88 m and 0.18-0.50
// rad off, placed it 0.67-1.78 m from the wall and turned by up to 0.5 rad (tools/bench/README.md,
// "Measured"); from iteration 31 its clusters were 1.1-2.8 m long, 4.0-5.5 times longer than
// wide and 0.29-0.39 m wide (semi-minor axis). At an aspect of 5 the fix came at iteration 36,
// after the lost filter had driven the rover into two rocks' ellipse (2 contacts on the way
// out); at 4 it comes at 34, but without a width bound unobstructed seed 38 was fixed wrongly
// (0.12 -> -0.20 rad) on north wall clusters 0.69-0.87 m wide.
//! A lost filter's wall: a cluster at least this long (semi-major axis, m) ...
constexpr double kLostWallMinSemiAxisM = 1.0;
//! ... and this many times its semi-minor axis (the pit's other clusters are blobs or rows) ...
constexpr double kLostWallMinAspect = 4.0;
//! ... and no wider than this (semi-minor axis, m): a wall's face is thin ...
constexpr double kLostWallMaxSemiMinorM = 0.5;
//! ... within this of a wall's direction as the filter sees it (rad; under pi/4, so a wall is
//! never taken for one across it) ...
constexpr double kLostWallMaxSkewRad = 0.7;
//! ... placed by the filter within this of the wall (m) ...
constexpr double kLostWallMaxOffsetM = 2.0;
//! ... with every other wall this much farther (m): the pit is 4.5 m wide.
constexpr double kLostWallAmbiguityM = 2.0;
//! The lost filter's standard deviations grow by these (added in squares) before the fix: its
//! error was up to 1.9 m and 0.5 rad.
constexpr double kLostSigmaM = 1.0;
constexpr double kLostSigmaRad = 0.5;
//! The largest lost_sigma_m a configuration may give (m): beyond the pit's 9.1 m nothing is
//! known less.
constexpr double kLostSigmaMaxM = 10.0;
//! A wall's direction from its cluster's principal axis, as a heading sighting (rad).
constexpr double kWallHeadingSigmaRad = 0.05;
//! A lost filter is fixed only when two maps in a row show it lost on the same wall and the
//! headings their clusters imply differ by the filter's own turn to within this (rad). On one
//! map alone, 4 of 9 fixes in 14 runs took a right filter 1.2-1.9 m wrong (tools/bench/README.md).
constexpr double kLostWallAgreementRad = 0.05;

}  // namespace rovernav::config
