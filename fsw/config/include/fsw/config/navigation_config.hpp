#pragma once
// Bounds and defaults of the navigation sequencer (the stop-look-think-move iteration).
#include <cstddef>
#include <cstdint>

namespace rovernav::config {

constexpr std::uint32_t kMaxNavigationIterations = 1000;    //!< hard bound on one mission
constexpr std::uint32_t kDefaultNavigationIterations = 80;  //!< the paper's reactive trial length
constexpr std::uint32_t kMinRegistrationPoints = 30;  //!< a thinner range map is not registered
//! A vision motion that claims more than this over one iteration is a registration failure.
constexpr double kMaxVisionStepM = 0.6;
constexpr double kMaxVisionTurnRad = 0.6;
//! Age (iterations) at which a failed or rejected registration's reference map is replaced: 1,
//! at once, as longer motions register less reliably (`rovernav-bench --scenario reactive`).
constexpr std::uint32_t kMaxReferenceAgeIterations = 1;
//! Range-map points nearer than this (m) are refined to the requested level; beyond the danger
//! distance because sand with rocks alone holds too few points within 1 m to register well
//! (`rovernav-bench --scenario unobstructed`, motion_errors.csv).
constexpr double kRefineDistanceM = 2.5;
//! Range-map points farther than this from the rover are not registered.
constexpr double kRegistrationRangeM = 3.0;
//! Bounds of the scale on R for a registration's number of matched pairs
//! (registration::RegistrationStageConfig::noise_reference_matches).
constexpr double kVisionNoiseScaleMin = 0.25;
constexpr double kVisionNoiseScaleMax = 16.0;
//! A registration whose matched pairs lie farther apart than this on average has failed.
constexpr double kMaxRegistrationMuM = 1.0;

// Landmarks (beyond the paper): rocks whose world position and radius the operator designated
// are sighted as obstacle clusters of the range map and fused as positions in the rover frame.
constexpr std::size_t kMaxLandmarks = 64;  //!< designated rocks the localiser holds
//! Line landmarks the localiser holds: designated rows of rocks and wall faces (four walls).
constexpr std::size_t kMaxLineLandmarks = 8;
//! A cluster's centroid lies on the rock's near face: the sighting is moved this many radii
//! farther from the rover.
constexpr double kLandmarkCentroidShift = 0.4;
//! Sighting sigma per axis (m) out to kLandmarkSigmaRangeM, growing with the square of the range
//! beyond it (stereo's range error does): 1.5 to 2 times the clusters' error against the rock.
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
// Sighting range and bearing: stereo's range error grows beyond 2 m and the view's edge (60
// degrees) cuts rocks beyond 0.85 rad (`rovernav-bench --scenario unobstructed --landmarks 1`).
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
//! A map's only sighting stands within kLandmarkLoneMatchM (m) plus kLandmarkLoneMatchRad (m per
//! m of range) of where the filter expects the rock: a filter that overrates its own error would
//! otherwise take another cluster for the rock (`rovernav-bench --scenario obstructed`).
constexpr double kLandmarkLoneMatchM = 0.3;
constexpr double kLandmarkLoneMatchRad = 0.1;
//! ... and only when the filter expects the rock within this of its heading (rad): the cameras'
//! view, 60 degrees either side; a rock expected beyond it cannot be the cluster seen.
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
//! (rad). A cluster's axis gives a row's direction poorly, so the sighting fused is a point on
//! the row, not its direction.
constexpr double kLineMaxSkewRad = 0.4;
constexpr double kLineGateChi2 = 10.83;  //!< chi-square, 1 dof, 99.9 %
// Relocalisation on a wall (localisation::find_lost_wall): a wall seen face-on is a long, thin
// cluster; the bounds below tell it from rocks and rows (`rovernav-bench --scenario unobstructed`).
//! A lost filter's wall: a cluster at least this long (semi-major axis, m) ...
constexpr double kLostWallMinSemiAxisM = 1.0;
//! ... and this many times its semi-minor axis (rocks are blobs, rows shorter) ...
constexpr double kLostWallMinAspect = 4.0;
//! ... and no wider than this (semi-minor axis, m): a wall's face is thin ...
constexpr double kLostWallMaxSemiMinorM = 0.5;
//! ... within this of a wall's direction as the filter sees it (rad; under pi/4, so a wall is
//! never taken for one across it) ...
constexpr double kLostWallMaxSkewRad = 0.7;
//! ... placed by the filter within this of the wall (m) ...
constexpr double kLostWallMaxOffsetM = 2.0;
//! ... with every other wall this much farther (m): under half the 4.5 m between the long walls.
constexpr double kLostWallAmbiguityM = 2.0;
//! Growth (m, rad; added in squares) of a lost filter's standard deviations before the fix: the
//! order of a lost filter's error.
constexpr double kLostSigmaM = 1.0;
constexpr double kLostSigmaRad = 0.5;
//! The largest lost_sigma_m a configuration may give (m): beyond the 9.1 m workspace's length
//! nothing is known less.
constexpr double kLostSigmaMaxM = 10.0;
//! A wall's direction from its cluster's principal axis, as a heading sighting (rad).
constexpr double kWallHeadingSigmaRad = 0.05;
//! A lost filter is fixed only when two maps in a row show it lost on the same wall and the
//! headings their clusters imply differ by the filter's own turn to within this (rad): one map
//! alone can take a right filter for a lost one.
constexpr double kLostWallAgreementRad = 0.05;

}  // namespace rovernav::config
