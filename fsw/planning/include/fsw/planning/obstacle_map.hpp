#pragma once
// The planner's capped obstacle list: user-designated (commanded) obstacles, as in the paper,
// and obstacles found in range maps (mapped), merged across navigation iterations. Every entry is
// a configuration-space obstacle: the rover centre must stay outside it. Each entry also keeps
// the pose uncertainty it was placed with, and grown() is the entry grown by how much nearer the
// pose's uncertainty since then lets it be (grow_for_uncertainty()).
#include <array>
#include <cstddef>
#include <cstdint>

#include "fsw/config/planning_config.hpp"
#include "fsw/events/events.hpp"
#include "fsw/geometry/pose2.hpp"
#include "fsw/planning/pose_uncertainty.hpp"
#include "fsw/planning/potential_flow.hpp"

namespace rovernav::planning {

//! Event ids of the planning component.
enum EventId : std::uint16_t {
  kEventObstacleRejected = events::kPlanningBase + 1,   //!< arg0 kind, arg1 source
  kEventObstacleListFull = events::kPlanningBase + 2,   //!< arg0 source, arg1 obstacles held
  kEventRangeMapTruncated = events::kPlanningBase + 3,  //!< arg0 points used, arg1 points offered
  kEventNoSafeHeading = events::kPlanningBase + 4,      //!< arg0 x mm, arg1 y mm
  kEventGoalRejected = events::kPlanningBase + 5,       //!< a goal that is not finite
};

//! Where an obstacle came from.
enum class ObstacleSource : std::uint8_t { kCommanded = 0, kMapped = 1 };

//! Result of adding an obstacle.
enum class MapStatus : std::uint8_t {
  kAdded = 0,    //!< stored as a new entry
  kMerged = 1,   //!< merged with the mapped obstacles it overlapped
  kInvalid = 2,  //!< rejected: not a valid obstacle (event raised, list unchanged)
  kFull = 3,     //!< rejected: no room (event raised, list unchanged)
};

//! True when the two obstacles overlap (approximate: centres and boundary samples).
bool obstacles_overlap(const Obstacle& a, const Obstacle& b);

//! The smallest ellipse of the moment-weighted shape of a and b that contains both.
Obstacle merge_obstacles(const Obstacle& a, std::uint32_t weight_a, const Obstacle& b,
                         std::uint32_t weight_b);

class ObstacleMap {
 public:
  ObstacleMap() = default;

  //! Adds a user-designated obstacle; when the list is full the mapped obstacle farthest from
  //! `rover` makes room. kAdded, kInvalid or kFull.
  MapStatus add_commanded(const Obstacle& obstacle, const geometry::Pose2& rover);
  //! Adds an obstacle found in a range map (already grown by the rover half width), merged with
  //! every mapped obstacle it overlaps; when full it replaces the farthest mapped obstacle if it
  //! is nearer to `rover`. weight is its number of range-map points; `seen` the pose uncertainty
  //! of the map's pose (a merged entry is placed from this sighting: its shape holds the older
  //! ones).
  MapStatus add_mapped(const Obstacle& obstacle, std::uint32_t weight, const geometry::Pose2& rover,
                       const PoseUncertainty& seen = {});
  //! Forgets the commanded obstacles.
  void clear_commanded() { remove_source(ObstacleSource::kCommanded); }
  //! Forgets the mapped obstacles.
  void clear_mapped() { remove_source(ObstacleSource::kMapped); }
  //! Forgets every obstacle.
  void clear() { size_ = 0; }

  //! Number of obstacles held.
  std::size_t size() const { return size_; }
  //! Obstacle i (i < size()).
  const Obstacle& at(std::size_t i) const;
  //! Sets every entry's growth: `sigmas` standard deviations of how much nearer than believed the
  //! rover's uncertainty `now` at `rover` lets it be (pose_uncertainty.hpp), rounded up to
  //! config::kPoseUncertaintyQuantumM. Entries added later grow by nothing until the next call.
  void grow_for_uncertainty(const PoseUncertainty& now, const geometry::Pose2& rover,
                            double sigmas);
  //! Obstacle i grown by its uncertainty growth (i < size()).
  Obstacle grown(std::size_t i) const;
  //! Obstacle i's uncertainty growth (m, i < size()).
  double growth_m(std::size_t i) const;
  //! The largest uncertainty growth (m; 0 with no entries).
  double max_growth_m() const;
  //! The cosine and sine of obstacle i's tilt, computed when it was stored (i < size()).
  const Tilt& tilt(std::size_t i) const;
  //! Where obstacle i came from.
  ObstacleSource source(std::size_t i) const;
  //! Number of obstacles held from `source`.
  std::size_t count(ObstacleSource source) const;
  //! Mapped obstacles merged into others since construction.
  std::uint32_t merges() const { return merges_; }
  //! Obstacles the list can hold.
  static constexpr std::size_t capacity() { return config::kMaxPlanningObstacles; }

 private:
  void remove(std::size_t i);
  void remove_source(ObstacleSource source);
  bool evict_farthest_mapped(const geometry::Pose2& rover, double nearer_than_m);
  void append(const Obstacle& obstacle, ObstacleSource source, std::uint32_t weight,
              const PoseUncertainty& seen);

  std::array<Obstacle, config::kMaxPlanningObstacles> obstacles_{};
  std::array<Tilt, config::kMaxPlanningObstacles> tilts_{};
  std::array<ObstacleSource, config::kMaxPlanningObstacles> sources_{};
  std::array<std::uint32_t, config::kMaxPlanningObstacles> weights_{};
  std::array<PoseUncertainty, config::kMaxPlanningObstacles> seen_{};
  std::array<double, config::kMaxPlanningObstacles> growth_m_{};
  std::size_t size_ = 0;
  std::uint32_t merges_ = 0;
};

}  // namespace rovernav::planning
