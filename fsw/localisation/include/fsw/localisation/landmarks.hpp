#pragma once
// Landmarks (beyond the paper): rocks whose world position and radius the operator designated
// (from orbital or descent imagery, or a survey of the pit) are sighted in the range map as the
// planner's obstacle clusters and fused by the filter as positions in the rover frame
// (estimation::Estimator::update_landmark). A vision motion measures only the change of the
// heading since the reference map; a sighting measures the heading itself, so its error stops
// adding up.
//
// Association, per range map:
//   1. A cluster within LandmarkConfig::max_range_m and max_bearing_rad of the heading (off to
//      the side the cameras' view may cut it) sights the designated rock nearest to where the
//      filter expects it in the filter's own gate (estimation::landmark_innovation, gate_chi2,
//      never farther than match_m), when the rock's size fits the cluster (semi-major axis
//      between min_size_radii and max_size_radii radii plus size_margin_m) and no other rock is
//      in the gate or within ambiguity_m farther. The search thus widens as the filter grows
//      unsure. The cluster's centroid lies on the rock's near face, so the sighting is moved
//      centroid_shift radii away from the rover.
//   2. A rock claimed by two clusters is sighted by neither.
//   3. The distance between two sightings does not depend on the filter's error, so sightings
//      must agree pairwise with their rocks' distance (pair_tolerance_m): the one that disagrees
//      with the most others is dropped, until all that are left agree. This catches a wrong
//      association even when the estimate has drifted far enough for the gate to pass it.
//   4. A lone sighting has nothing to agree with, and a filter that thinks itself unsure opens
//      its gate wide enough to take some other cluster near the rover for a rock: it stands only
//      within lone_match_m plus lone_match_rad per metre of range of where the filter expects it,
//      and only when the filter expects the rock inside the cameras' view (lone_view_rad of the
//      heading): a rock it places outside the view, yet near, is the wrong one to see there.
#include <cstddef>
#include <cstdint>

#include "fsw/config/navigation_config.hpp"
#include "fsw/config/planning_config.hpp"
#include "fsw/estimation/estimator.hpp"
#include "fsw/geometry/pose2.hpp"
#include "fsw/planning/obstacle_extractor.hpp"

namespace rovernav::localisation {

//! A rock the operator designated (world frame).
struct Landmark {
  double x_m;
  double y_m;
  double radius_m;  //!< > 0
};

//! How landmark sightings are made and fused.
struct LandmarkConfig {
  //! Sighting sigma per axis (m, > 0) out to sigma_range_m (m, > 0); beyond, it grows with the
  //! square of the range, as stereo's range error does.
  double sigma_m;
  double sigma_range_m;
  double gate_chi2;         //!< the filter's gate for a sighting, > 0
  double match_m;           //!< a sighting is never farther than this from where expected, > 0
  double ambiguity_m;       //!< ... unless another rock is within this much farther, >= 0
  double pair_tolerance_m;  //!< two sightings agree when their spacing fits to this, > 0
  double centroid_shift;    //!< radii the sighting moves away from the rover, >= 0
  double max_range_m;       //!< farther clusters are not sightings, > 0
  //! Clusters farther off the rover's heading than this may be cut by the cameras' view (60
  //! degrees either side): their centroids are no sightings. In (0, pi].
  double max_bearing_rad;
  //! A cluster's semi-major axis must lie between min_size_radii and max_size_radii times the
  //! rock's radius plus size_margin_m.
  double min_size_radii;
  double max_size_radii;
  double size_margin_m;
  double refix_distance_m;      //!< a rock is fused again after this motion (m) ...
  double refix_turn_rad;        //!< ... or this turn, since its last fix
  std::uint32_t min_sightings;  //!< fuse only when this many agreeing sightings are in one map
  //! Smaller rocks are sighted (so that their clusters are not taken for another rock, and they
  //! count in the pairwise check) but never fused: their clusters are a few points. >= 0.
  double min_fix_radius_m;
  //! A map's only sighting stands within lone_match_m (m, > 0) plus lone_match_rad (>= 0) per
  //! metre of its range of where the filter expects the rock.
  double lone_match_m;
  double lone_match_rad;
  //! ... and only when the filter expects the rock within this of its heading (rad, in (0, pi]).
  double lone_view_rad;
  //! A cluster sights a line (row, wall) when its semi-major axis is at least
  //! line_min_semi_axis_m (m, > 0) and line_min_aspect (>= 1) times its semi-minor axis, no
  //! longer than the line's half length plus its radius plus size_margin_m, its major axis within
  //! line_max_skew_rad (rad, > 0) of the line's direction as expected, and its centroid, placed
  //! with the filter's pose, lies on the line or within line_end_margin_m (m, >= 0) of an end.
  double line_min_semi_axis_m;
  double line_min_aspect;
  double line_end_margin_m;
  double line_max_skew_rad;
  double line_gate_chi2;  //!< the filter's gate for a line's point (1 dof), > 0
  //! Relocalisation on a wall (find_lost_wall): a cluster at least lost_min_semi_axis_m (m, > 0)
  //! long and lost_min_aspect (>= 1) times its semi-minor axis, which is at most
  //! lost_max_semi_minor_m (m, > 0), within lost_max_skew_rad (rad,
  //! in (0, pi/4)) of a wall's direction, placed by the filter within lost_max_offset_m (m, > 0)
  //! of that wall and with every other line lost_ambiguity_m (m, >= 0) farther.
  double lost_min_semi_axis_m;
  double lost_min_aspect;
  double lost_max_semi_minor_m;
  double lost_max_skew_rad;
  double lost_max_offset_m;
  double lost_ambiguity_m;
  //! The filter, lost, adds lost_sigma_m squared (m, in (0, config::kLostSigmaMaxM]) to its
  //! variance in X and in Y and lost_sigma_rad squared (rad, in (0, pi]) to its heading's before
  //! the wall is fused, so that both of the wall's sightings pass the gate; the wall's direction
  //! is fused as a heading with wall_heading_sigma_rad (rad, > 0) through line_gate_chi2.
  double lost_sigma_m;
  double lost_sigma_rad;
  double wall_heading_sigma_rad;
  //! Two maps in a row must agree on a lost wall to within this (rad, > 0): lost_wall_confirmed.
  double lost_agreement_rad;
};

//! A line the operator designated, from (x0, y0) to (x1, y1) (world frame): the centre line of a
//! row of rocks with the rocks' radius, or the face of a wall with radius 0 (the range map sees
//! the face itself).
struct LineLandmark {
  double x0_m;
  double y0_m;
  double x1_m;
  double y1_m;
  double radius_m;  //!< >= 0
};

//! True when a line is finite, of positive length and of radius >= 0.
bool line_landmark_valid(const LineLandmark& line);

//! The flight defaults (fsw/config/navigation_config.hpp).
LandmarkConfig default_landmark_config();

//! True when every field is in range.
bool landmark_config_valid(const LandmarkConfig& config);

//! One sighting: which landmark, and where the rover saw it (rover frame, shifted).
struct LandmarkAssociation {
  std::size_t landmark;  //!< index into the landmark list
  double seen_x_m;
  double seen_y_m;
  double sigma_m;               //!< the sighting's sigma per axis at its range
  double offset_m;              //!< how far from where the filter expects the rock
  double expected_bearing_rad;  //!< where the filter expects the rock, off its heading
};

//! The sigma per axis of a sighting at `range_m` (LandmarkConfig::sigma_m, sigma_range_m).
double sighting_sigma_m(const LandmarkConfig& config, double range_m);

//! What one association did.
struct AssociationResult {
  std::size_t sightings;       //!< associations written
  std::uint32_t candidates;    //!< clusters that matched a rock (step 1)
  std::uint32_t duplicated;    //!< dropped because two clusters claimed one rock (step 2)
  std::uint32_t inconsistent;  //!< dropped by the pairwise check (step 3)
  std::uint32_t lone_far;      //!< a lone sighting dropped for its offset (step 4)
  std::uint32_t lone_unseen;   //!< a lone sighting of a rock expected outside the view (step 4)
};

//! One sighting of a line (a row or a wall): which line, and the point on it for the filter (the
//! cluster's centroid moved centroid_shift radii across the line, away from the rover).
struct LineAssociation {
  std::size_t line;  //!< index into the line list
  estimation::LineSighting sighting;
  double offset_m;  //!< how far the point is from the line as the filter expects it (across it)
};

//! What one line association did.
struct LineAssociationResult {
  std::size_t sightings;     //!< associations written (at most one per line)
  std::uint32_t candidates;  //!< clusters that matched a line
  std::uint32_t ambiguous;   //!< clusters that matched two lines
};

//! Associates the elongated clusters of one range map with the designated lines (rows of rocks,
//! wall faces), as seen from the filter's `pose` with its `covariance`: a cluster within
//! max_range_m and max_bearing_rad sights a line when its shape and place fit
//! (LandmarkConfig::line_*), its point is in the filter's gate and, like a lone rock, within
//! lone_match_m plus lone_match_rad per metre of range of the line as expected; of several
//! clusters on one line the longest is kept. Writes at most
//! config::kMaxLineLandmarks into `out`.
LineAssociationResult associate_lines(const planning::ClusterShape* clusters,
                                      std::size_t cluster_count, const LineLandmark* lines,
                                      std::size_t line_count, const geometry::Pose2& pose,
                                      const estimation::Matrix3& covariance,
                                      const LandmarkConfig& config, LineAssociation* out);

//! A wall the filter has lost sight of in its own estimate: which line, and what to fuse.
struct LostWall {
  bool found;
  std::size_t line;                     //!< index into the line list
  estimation::LineSighting point;       //!< the cluster's centroid as a point on the wall
  estimation::HeadingSighting heading;  //!< the wall's direction less the cluster's tilt
  double offset_m;                      //!< how far the filter places the centroid from the wall
};

//! Relocalisation on a wall (beyond the paper): when a registration the prediction misled has
//! turned the filter's heading by more than it knows (several sigma off), a wall in full view is no
//! sighting for associate_lines (its skew and offset exceed the bounds, its point the gate). A
//! candidate is a long straight cluster (LandmarkConfig::lost_*) beside a wall's span (within
//! line_end_margin_m of its ends) and running along it, nearer that wall than any other line, wall
//! or row, by lost_ambiguity_m. Returns the longest candidate whose point the filter's gate or the
//! lone-match bound refuses; found is false when there is none, and when any candidate's point
//! passes both (the filter sees a wall where it expects it: it is not lost). The heading is the
//! rover's heading the wall implies: the wall's direction less the cluster's tilt, taken modulo pi
//! nearest the filter's. A long straight cluster is not enough to name a wall (rocks beside a wall,
//! another wall seen aslant): one map alone must not fix the filter (lost_wall_confirmed). Looks at
//! config::kMaxClustersPerMap clusters and config::kMaxLineLandmarks lines at most.
LostWall find_lost_wall(const planning::ClusterShape* clusters, std::size_t cluster_count,
                        const LineLandmark* lines, std::size_t line_count,
                        const geometry::Pose2& pose, const estimation::Matrix3& covariance,
                        const LandmarkConfig& config);

//! What one map's find_lost_wall showed, kept for the next map's (lost_wall_confirmed).
struct LostWallTrack {
  bool seen;                   //!< the map showed the filter lost on a wall
  std::uint32_t iteration;     //!< the sequencer's iteration of the map
  std::size_t line;            //!< LostWall::line
  double implied_heading_rad;  //!< LostWall::heading's heading: the rover's, as the wall implies
  double filter_heading_rad;   //!< the filter's heading when the map was taken
};

//! Whether `current` confirms a lost wall (beyond the paper). One map showed a right filter lost
//! 4 times in 14 runs, on clusters that were not the wall they were matched to: rocks beside a
//! wall or another wall seen aslant, whose principal axes swing from one map to the next. A fix
//! is due only when the map just before, `previous` (iteration one less), showed the filter lost
//! on the same wall, and the headings the two clusters imply differ by the filter's own turn
//! between the maps to within config.lost_agreement_rad (the difference of differences wrapped
//! to [-pi, pi)). This asks that the cluster's direction be stable; it cannot tell a wall from
//! another straight object that stays put (find_lost_wall's ambiguity bound is for that).
bool lost_wall_confirmed(const LostWallTrack& previous, const LostWallTrack& current,
                         const LandmarkConfig& config);

//! Associates the clusters of one range map (rover frame) with the landmarks as seen from the
//! filter's `pose` with its `covariance`; writes at most config::kMaxClustersPerMap associations
//! into `out`.
AssociationResult associate_landmarks(const planning::ClusterShape* clusters,
                                      std::size_t cluster_count, const Landmark* landmarks,
                                      std::size_t landmark_count, const geometry::Pose2& pose,
                                      const estimation::Matrix3& covariance,
                                      const LandmarkConfig& config, LandmarkAssociation* out);

}  // namespace rovernav::localisation
