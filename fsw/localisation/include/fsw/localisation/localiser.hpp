#pragma once
// Localisation on designated landmarks (beyond the paper): the rocks, rows of rocks and wall
// faces the operator designated, looked for among the obstacle clusters of each range map
// (landmarks.hpp) and fused by the filter after the vision update; and, when no line is
// sighted, the relocalisation of a filter found lost on a wall that two maps in a row agree on.
#include <cstddef>
#include <cstdint>

#include "fsw/config/navigation_config.hpp"
#include "fsw/estimation/estimator.hpp"
#include "fsw/events/events.hpp"
#include "fsw/geometry/pose2.hpp"
#include "fsw/localisation/landmarks.hpp"
#include "fsw/planning/obstacle_extractor.hpp"

namespace rovernav::localisation {

//! Event ids.
enum EventId : std::uint16_t {
  //! The filter, found lost on a wall two maps in a row agreed on (lost_wall_confirmed), fixed
  //! its pose on it: arg0 iteration, arg1 the heading's correction in mrad.
  kEventRelocalised = events::kLocalisationBase + 1,
  //! A map showed the filter lost on a wall (find_lost_wall): arg0 iteration, arg1 how far the
  //! filter places the cluster from the wall in mm.
  kEventLostWallSeen = events::kLocalisationBase + 2,
};

//! Counts since configure().
struct LocaliserStats {
  std::uint32_t landmark_fixes;         //!< sightings fused
  std::uint32_t landmark_rejected;      //!< sightings the filter's gate refused
  std::uint32_t landmark_inconsistent;  //!< sightings whose distances to others did not fit
  std::uint32_t landmark_lone_far;      //!< lone sightings too far from where expected
  std::uint32_t landmark_lone_unseen;   //!< lone sightings of a rock expected outside the view
  std::uint32_t line_fixes;             //!< line (row, wall) sightings fused, headings included
  std::uint32_t line_rejected;          //!< line sightings the filter's gate refused
  std::uint32_t lost_wall_maps;         //!< maps that showed the filter lost on a wall
  std::uint32_t relocalisations;        //!< fixes on a wall two such maps in a row confirmed
};

//! What one map's clusters gave the filter.
struct Fix {
  std::uint32_t fused;  //!< sightings fused (rocks, lines, a relocalisation's heading and point)
  bool relocalised;     //!< a lost filter fixed its pose on a wall (counted in fused)
};

class Localiser {
 public:
  Localiser() = default;
  Localiser(const Localiser&) = delete;
  Localiser& operator=(const Localiser&) = delete;

  //! Validates and stores; forgets every landmark and counter. `estimator` is the filter that
  //! fuses the sightings (it must outlive the localiser).
  bool configure(const LandmarkConfig& config, estimation::Estimator* estimator);
  //! Adds a designated rock; false when it is invalid or config::kMaxLandmarks are held.
  bool add_landmark(const Landmark& landmark);
  //! Adds a designated row of rocks or wall face; false when it is invalid or
  //! config::kMaxLineLandmarks are held.
  bool add_line_landmark(const LineLandmark& line);
  //! Forgets every landmark (rocks and lines) and the lost-wall track.
  void clear_landmarks();
  //! Agreeing sightings one map must hold to fuse; false (nothing changes) when invalid.
  bool set_min_sightings(std::uint32_t min_sightings);
  std::uint32_t min_sightings() const { return config_.min_sightings; }
  //! True when any landmark is designated (the clusters of each map are then looked at).
  bool active() const { return landmark_count_ > 0U || line_count_ > 0U; }
  //! Fuses the landmarks sighted among `clusters` (the latest map's, rover frame).
  Fix fuse(const planning::ClusterShape* clusters, std::size_t cluster_count,
           std::uint32_t iteration);
  const LocaliserStats& stats() const { return stats_; }

 private:
  std::uint32_t fuse_rocks(const planning::ClusterShape* clusters, std::size_t count);
  std::uint32_t fuse_lines(const planning::ClusterShape* clusters, std::size_t count,
                           std::uint32_t iteration, bool* relocalised);
  std::uint32_t relocalise_on_a_wall(const planning::ClusterShape* clusters, std::size_t count,
                                     std::uint32_t iteration);
  bool refix_due(bool fixed_before, const geometry::Pose2& last_fix) const;

  LandmarkConfig config_{};
  estimation::Estimator* estimator_ = nullptr;
  LocaliserStats stats_{};
  Landmark landmarks_[config::kMaxLandmarks] = {};
  geometry::Pose2 last_fix_pose_[config::kMaxLandmarks] = {};
  bool fixed_before_[config::kMaxLandmarks] = {};
  std::size_t landmark_count_ = 0;
  LineLandmark lines_[config::kMaxLineLandmarks] = {};
  geometry::Pose2 last_line_fix_pose_[config::kMaxLineLandmarks] = {};
  bool line_fixed_before_[config::kMaxLineLandmarks] = {};
  std::size_t line_count_ = 0;
  LostWallTrack lost_track_{};  // the last map that showed the filter lost on a wall
};

}  // namespace rovernav::localisation
