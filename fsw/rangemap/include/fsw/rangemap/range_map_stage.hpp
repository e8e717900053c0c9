#pragma once
// The range-map stage of the navigation iteration (paper section 2.1): the calibrated pair's
// search geometry and the adaptive generator, run on the frame the sequencer acquired, into a
// range map the topology owns. The generator's arrays are scratch the stage holds per call.
#include <cstdint>

#include "fsw/camera/cahvor.hpp"
#include "fsw/imaging/image.hpp"
#include "fsw/rangemap/camera_rig.hpp"
#include "fsw/rangemap/generator.hpp"
#include "fsw/rangemap/range_map.hpp"
#include "platform/scratch.hpp"

namespace rovernav::rangemap {

//! The stage's configuration.
struct RangeMapStageConfig {
  camera::Cahvor left_camera;  //!< rover frame
  camera::Cahvor right_camera;
  std::uint8_t level_px;     //!< the finest step: 16, 8, 4, 2 or 1
  double danger_distance_m;  //!< points nearer than this are refined down to level_px
};

//! True for the levels the adaptive mesh refines to: 16, 8, 4, 2 or 1 pixels.
bool level_valid(std::uint8_t level_px);

//! The stage as the navigation sequencer sees it (a port: tests connect fakes).
class RangeMapPort {
 public:
  //! Validates and stores; false on a bad level, distance or camera pair.
  virtual bool configure(const RangeMapStageConfig& config) = 0;
  //! The range map of one pair into `map` (left empty unless kOk).
  virtual GenerateStatus generate(const imaging::GreyView& left, const imaging::GreyView& right,
                                  RangeMap* map) = 0;
  //! The finest level the next map is refined to (0 unconfigured).
  virtual std::uint8_t level_px() const = 0;

 protected:
  ~RangeMapPort() = default;
};

//! The flight stage.
class RangeMapStage final : public RangeMapPort {
 public:
  RangeMapStage() = default;
  RangeMapStage(const RangeMapStage&) = delete;
  RangeMapStage& operator=(const RangeMapStage&) = delete;

  //! Gives the stage its working arrays, which it claims from `owner` for each call.
  bool connect(FlightGeneratorBuffers* buffers, platform::ScratchOwner* owner);
  bool configure(const RangeMapStageConfig& config) override;
  GenerateStatus generate(const imaging::GreyView& left, const imaging::GreyView& right,
                          RangeMap* map) override;
  std::uint8_t level_px() const override { return configured_ ? config_.level_px : 0U; }
  //! Changes the finest level and the danger distance of the next maps; false (nothing
  //! changes) when unconfigured or either is invalid.
  bool set_refinement(std::uint8_t level_px, double danger_distance_m);
  //! Built-in test of the generator on a synthetic pair rendered into `left` and `right`
  //! (width x height bytes each), mapped into `map`, which is left empty; leaves the stage
  //! unconfigured.
  bool self_check(std::uint8_t* left, std::uint8_t* right, std::uint16_t width_px,
                  std::uint16_t height_px, RangeMap* map);

 private:
  bool configured_ = false;
  RangeMapStageConfig config_{};
  CameraRig rig_;
  platform::ScratchOwner* owner_ = nullptr;
  LentBuffersRangeMapGenerator generator_;
};

}  // namespace rovernav::rangemap
