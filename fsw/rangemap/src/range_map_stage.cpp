#include "fsw/rangemap/range_map_stage.hpp"

#include "fsw/rangemap/self_check.hpp"
#include "platform/assert.hpp"

namespace rovernav::rangemap {

bool level_valid(std::uint8_t level_px) {
  return level_px == 16U || level_px == 8U || level_px == 4U || level_px == 2U || level_px == 1U;
}

namespace {
constexpr const char* kScratchHolder = "range map";
}  // namespace

bool RangeMapStage::connect(FlightGeneratorBuffers* buffers, platform::ScratchOwner* owner) {
  if (buffers == nullptr || owner == nullptr) {
    return false;
  }
  generator_.lend(buffers->workspace());
  owner_ = owner;
  return true;
}

bool RangeMapStage::configure(const RangeMapStageConfig& config) {
  configured_ = false;
  if (owner_ == nullptr || !level_valid(config.level_px) || !(config.danger_distance_m > 0.0)) {
    return false;
  }
  GeneratorConfig generator =
      default_generator_config(config.left_camera.width_px, config.left_camera.height_px);
  generator.final_step_px = config.level_px;
  generator.danger_distance_m = config.danger_distance_m;
  if (!rig_.configure(default_camera_rig_config(config.left_camera, config.right_camera)) ||
      !generator_.configure(generator)) {
    return false;
  }
  config_ = config;
  configured_ = true;
  return true;
}

bool RangeMapStage::set_refinement(std::uint8_t level_px, double danger_distance_m) {
  if (!configured_ || !level_valid(level_px) || !(danger_distance_m > 0.0)) {
    return false;
  }
  RangeMapStageConfig changed = config_;
  changed.level_px = level_px;
  changed.danger_distance_m = danger_distance_m;
  return configure(changed);
}

GenerateStatus RangeMapStage::generate(const imaging::GreyView& left,
                                       const imaging::GreyView& right, RangeMap* map) {
  RN_ASSERT(configured_);
  const platform::ScratchClaim claim(owner_, kScratchHolder);
  return generator_.generate(left, right, rig_, &rig_, map);
}

bool RangeMapStage::self_check(std::uint8_t* left, std::uint8_t* right, std::uint16_t width_px,
                               std::uint16_t height_px, RangeMap* map) {
  configured_ = false;
  if (owner_ == nullptr) {
    return false;
  }
  const platform::ScratchClaim claim(owner_, kScratchHolder);
  const bool ok = rangemap::self_check(&generator_, map, left, right, width_px, height_px);
  map->reset(true);
  return ok;
}

}  // namespace rovernav::rangemap
