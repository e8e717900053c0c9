#include "fsw/registration/registration_stage.hpp"

#include <cmath>

#include "platform/assert.hpp"

namespace rovernav::registration {
Eigen::Isometry3d planar_isometry(const geometry::Pose2& motion) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(motion.theta_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(motion.x_m, motion.y_m, 0.0);
  return t;
}

namespace {
constexpr const char* kScratchHolder = "registration";

// Calls visit(i) for each point of `map` (up to the index's capacity) within `max_range_m`.
template <class Visit>
void for_each_near(const rangemap::RangeMap& map, double max_range_m, Visit visit) {
  const float max_sq = static_cast<float>(max_range_m * max_range_m);
  const std::size_t n = map.size() < config::kRangeMapCapacityPoints
                            ? map.size()
                            : std::size_t{config::kRangeMapCapacityPoints};
  for (std::size_t i = 0; i < n; ++i) {
    if (map.point(i).squaredNorm() <= max_sq) {
      visit(i);
    }
  }
}
}  // namespace

void NearPoints::select(const rangemap::RangeMap& map, double max_range_m, std::uint16_t* index) {
  RN_ASSERT(index != nullptr);
  map_ = &map;
  index_ = index;
  count_ = 0;
  for_each_near(map, max_range_m,
                [&](std::size_t i) { index[count_++] = static_cast<std::uint16_t>(i); });
}

std::size_t NearPoints::count(const rangemap::RangeMap& map, double max_range_m) {
  std::size_t count = 0;
  for_each_near(map, max_range_m, [&count](std::size_t) { ++count; });
  return count;
}

double vision_noise_scale(std::uint32_t reference_matches, std::uint32_t matches) {
  if (reference_matches == 0U || matches == 0U) {
    return 1.0;
  }
  const double ratio = static_cast<double>(reference_matches) / static_cast<double>(matches);
  const double scale = ratio * ratio;
  return scale < config::kVisionNoiseScaleMin
             ? config::kVisionNoiseScaleMin
             : (scale > config::kVisionNoiseScaleMax ? config::kVisionNoiseScaleMax : scale);
}

RegistrationStageConfig default_registration_stage_config() {
  RegistrationStageConfig c{};
  c.icp = default_config();
  c.range_m = config::kRegistrationRangeM;
  c.min_points = config::kMinRegistrationPoints;
  c.max_mu_m = config::kMaxRegistrationMuM;
  c.noise_reference_matches = 0;
  return c;
}

bool RegistrationStage::connect(RegistrationScratch* scratch, platform::ScratchOwner* owner) {
  if (scratch == nullptr || owner == nullptr) {
    return false;
  }
  scratch_ = scratch;
  owner_ = owner;
  return true;
}

bool RegistrationStage::set_noise_reference_matches(std::uint32_t matches) {
  if (!configured_) {
    return false;
  }
  config_.noise_reference_matches = matches;
  return true;
}

bool RegistrationStage::configure(const RegistrationStageConfig& config) {
  configured_ = false;
  if (scratch_ == nullptr || config.min_points < 3U || !(config.range_m > 0.0) ||
      !(config.max_mu_m > 0.0) || !icp_.configure(config.icp)) {
    return false;
  }
  config_ = config;
  configured_ = true;
  return true;
}

bool RegistrationStage::select(std::uint8_t slot, const rangemap::RangeMap& map) {
  RN_ASSERT(configured_ && slot < 2U);
  maps_[slot] = &map;
  return NearPoints::count(map, config_.range_m) >= config_.min_points;
}

Measurement RegistrationStage::measure(std::uint8_t latest, std::uint8_t reference,
                                       const geometry::Pose2& predicted, std::uint32_t steps) {
  RN_ASSERT(configured_ && latest < 2U && reference < 2U && latest != reference);
  Measurement m{};
  m.noise_scale = 1.0;
  RN_ASSERT(maps_[latest] != nullptr && maps_[reference] != nullptr);
  const platform::ScratchClaim claim(owner_, kScratchHolder);
  NearPoints near[2];
  near[latest].select(*maps_[latest], config_.range_m, scratch_->near_index[latest]);
  near[reference].select(*maps_[reference], config_.range_m, scratch_->near_index[reference]);
  icp_.attach(&scratch_->icp);
  m.icp = icp_.register_maps(near[latest], near[reference], planar_isometry(predicted));
  // Pairs that fit badly mean ICP settled in a wrong alignment, converged or not; pairs that fit
  // mean the alignment holds even if the motion still wandered at the iteration bound.
  if (m.icp.status != Status::kOk || !(m.icp.mu_m <= config_.max_mu_m)) {
    m.verdict = Verdict::kFailed;
    return m;
  }
  m.motion = geometry::Pose2{m.icp.dx_m, m.icp.dy_m, m.icp.dtheta_rad};
  const double n = static_cast<double>(steps);
  if (std::hypot(m.motion.x_m, m.motion.y_m) > config::kMaxVisionStepM * n ||
      std::fabs(m.motion.theta_rad) > config::kMaxVisionTurnRad * n) {
    m.verdict = Verdict::kImplausible;
    return m;
  }
  m.verdict = Verdict::kMeasured;
  m.noise_scale = vision_noise_scale(config_.noise_reference_matches, m.icp.matches);
  return m;
}

bool RegistrationStage::self_check() {
  configured_ = false;
  if (scratch_ == nullptr) {
    return false;
  }
  const platform::ScratchClaim claim(owner_, kScratchHolder);
  icp_.attach(&scratch_->icp);
  return icp_.configure(default_config()) && registration::self_check(icp_);
}

}  // namespace rovernav::registration
