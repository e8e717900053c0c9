#include "host_sim/sim/simulator.hpp"

#include <utility>

namespace rovernav::sim {

Simulator::Simulator(const SimConfig& config, std::shared_ptr<const StereoRig> rig)
    : config_(config),
      world_(config_.world),
      rover_(world_, config_.rover, config_.slip),
      rig_(rig != nullptr ? std::move(rig) : std::make_shared<const StereoRig>(config_.rig)),
      renderer_(world_, config_.render) {}

std::uint32_t Simulator::render_pair(std::uint8_t* left, std::uint8_t* right) {
  const std::uint32_t frame = frames_++;
  const Eigen::Isometry3d pose = rover_.world_from_rover();
  renderer_.render(rig_->left_rays(), pose, 2ull * frame, left);
  renderer_.render(rig_->right_rays(), pose, 2ull * frame + 1, right);
  return frame;
}

void Simulator::render_truth(RangeImage* left, RangeImage* right) const {
  const Eigen::Isometry3d pose = rover_.world_from_rover();
  renderer_.render_range(rig_->left_rays(), pose, left);
  renderer_.render_range(rig_->right_rays(), pose, right);
}

}  // namespace rovernav::sim
