#pragma once
// The registration stage of the navigation iteration (paper section 2.2): indexes the points of
// each range map near enough to register (stereo range error grows with the square of range),
// registers the latest map against the reference from the filter's prediction, and judges the
// result. The range maps are the topology's; the stage indexes their near points when it
// measures, in scratch it holds only for that call.
#include <cstddef>
#include <cstdint>

#include "fsw/config/config.hpp"
#include "fsw/config/navigation_config.hpp"
#include "fsw/geometry/pose2.hpp"
#include "fsw/rangemap/range_map.hpp"
#include "fsw/registration/icp.hpp"
#include "fsw/registration/self_check.hpp"
#include "platform/scratch.hpp"

namespace rovernav::registration {

//! The points of a range map nearer than a range, read through the nanoflann-style adaptor
//! (size(), point(i)) without copying them; the index is the caller's array.
class NearPoints {
 public:
  //! Indexes into `index` (kRangeMapCapacityPoints entries) the points of `map` within
  //! `max_range_m` of the rover-frame origin.
  void select(const rangemap::RangeMap& map, double max_range_m, std::uint16_t* index);
  //! How many points select() would index.
  static std::size_t count(const rangemap::RangeMap& map, double max_range_m);
  std::size_t size() const { return count_; }
  Eigen::Vector3f point(std::size_t i) const { return map_->point(index_[i]); }

 private:
  const rangemap::RangeMap* map_ = nullptr;
  const std::uint16_t* index_ = nullptr;
  std::size_t count_ = 0;
};
static_assert(config::kRangeMapCapacityPoints <= 65536U, "NearPoints indexes with uint16");

//! The stage's working arrays, live only inside one measure() or self_check(): the near points
//! of both maps and the ICP's arrays. The topology overlays them with other stages' scratch.
struct RegistrationScratch {
  std::uint16_t near_index[2][config::kRangeMapCapacityPoints];
  RangeMapIcp::Storage icp;
};

//! The rigid motion of an in-plane motion (x, y, heading; z and tilt zero): ICP's initial guess.
Eigen::Isometry3d planar_isometry(const geometry::Pose2& motion);

//! The scale on R for a registration with `matches` pairs: (reference_matches / matches)^2 within
//! config::kVisionNoiseScaleMin..Max; 1 when reference_matches (or matches) is 0.
double vision_noise_scale(std::uint32_t reference_matches, std::uint32_t matches);

//! The stage's configuration.
struct RegistrationStageConfig {
  Config icp;
  double range_m;            //!< only points nearer than this are registered
  std::uint32_t min_points;  //!< thinner maps are not registered (at least 3)
  double max_mu_m;           //!< a registration whose pairs lie farther apart failed
  //! Sparse maps register worse: with N matched pairs the filter takes R times (N_ref / N)^2,
  //! where N_ref is this (0: R as configured).
  std::uint32_t noise_reference_matches;
};

//! The flight defaults (fsw/config).
RegistrationStageConfig default_registration_stage_config();

//! What the stage made of one registration.
enum class Verdict : std::uint8_t {
  kMeasured = 0,     //!< a motion the filter may fuse
  kFailed = 1,       //!< ICP failed, or its pairs lie farther apart than max_mu_m
  kImplausible = 2,  //!< a motion larger than the steps between the maps can be
};

//! One registration's outcome.
struct Measurement {
  Verdict verdict;
  geometry::Pose2 motion;  //!< rover frame at the reference; not set when kFailed
  Result icp;
  double noise_scale;  //!< the scale on R for the filter; 1 unless kMeasured
};

//! The stage as the navigation sequencer sees it (a port: tests connect fakes).
class MotionMeasurementPort {
 public:
  //! Validates and stores; false (nothing changes) on a bad value.
  virtual bool configure(const RegistrationStageConfig& config) = 0;
  //! Takes `map` as slot 0 or 1 (it must stay unchanged until replaced); true when it has enough
  //! near points to register.
  virtual bool select(std::uint8_t slot, const rangemap::RangeMap& map) = 0;
  //! Registers slot `latest` against slot `reference`, started from `predicted` (the motion the
  //! filter predicts since the reference), the maps `steps` (>= 1) motion steps apart.
  virtual Measurement measure(std::uint8_t latest, std::uint8_t reference,
                              const geometry::Pose2& predicted, std::uint32_t steps) = 0;

 protected:
  ~MotionMeasurementPort() = default;
};

//! The flight stage: adaptive ICP on the near points of the two maps.
class RegistrationStage final : public MotionMeasurementPort {
 public:
  RegistrationStage() = default;
  RegistrationStage(const RegistrationStage&) = delete;
  RegistrationStage& operator=(const RegistrationStage&) = delete;

  //! Gives the stage its working arrays, which it claims from `owner` for each call.
  bool connect(RegistrationScratch* scratch, platform::ScratchOwner* owner);
  bool configure(const RegistrationStageConfig& config) override;
  //! N_ref of the scale on R (0: R as configured); false when unconfigured.
  bool set_noise_reference_matches(std::uint32_t matches);
  bool select(std::uint8_t slot, const rangemap::RangeMap& map) override;
  Measurement measure(std::uint8_t latest, std::uint8_t reference, const geometry::Pose2& predicted,
                      std::uint32_t steps) override;
  //! Built-in test of ICP on the stage's own instance; leaves the stage unconfigured.
  bool self_check();

 private:
  RegistrationStageConfig config_{};
  bool configured_ = false;
  RegistrationScratch* scratch_ = nullptr;
  platform::ScratchOwner* owner_ = nullptr;
  const rangemap::RangeMap* maps_[2] = {nullptr, nullptr};
  RangeMapIcp icp_;
};

}  // namespace rovernav::registration
