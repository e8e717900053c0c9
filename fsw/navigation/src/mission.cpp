#include "fsw/navigation/mission.hpp"

#include "fsw/config/navigation_config.hpp"
#include "fsw/config/rangemap_config.hpp"

namespace rovernav::navigation {

const char* vision_status_name(VisionStatus status) {
  switch (status) {
    case VisionStatus::kNone:
      return "none";
    case VisionStatus::kUsed:
      return "used";
    case VisionStatus::kRejected:
      return "rejected";
    case VisionStatus::kFailed:
      return "failed";
  }
  return "?";
}

const char* vision_failure_name(VisionFailure failure) {
  switch (failure) {
    case VisionFailure::kNone:
      return "none";
    case VisionFailure::kAcquire:
      return "acquire";
    case VisionFailure::kRangeMap:
      return "range_map";
    case VisionFailure::kThinMap:
      return "thin_map";
    case VisionFailure::kRegistration:
      return "registration";
    case VisionFailure::kImplausible:
      return "implausible";
    case VisionFailure::kCount:
      break;
  }
  return "?";
}

const char* stage_name(Stage stage) {
  switch (stage) {
    case Stage::kRangeMap:
      return "range_map";
    case Stage::kRegistration:
      return "registration";
    case Stage::kFilter:
      return "filter";
    case Stage::kPlanning:
      return "planning";
    case Stage::kCount:
      break;
  }
  return "?";
}

MissionConfig default_mission_config(const camera::Cahvor& left, const camera::Cahvor& right,
                                     Mode mode, const geometry::Pose2& start) {
  MissionConfig c{};
  c.max_iterations = config::kDefaultNavigationIterations;
  c.range_map =
      rangemap::RangeMapStageConfig{left, right, config::kFinalStepPx, config::kRefineDistanceM};
  c.registration = registration::default_registration_stage_config();
  c.filter = estimation::default_filter_config();
  c.filter.initial_pose = start;
  c.guidance = guidance::default_guidance_config(mode, start.x_m, start.y_m);
  c.landmarks = localisation::default_landmark_config();
  return c;
}

}  // namespace rovernav::navigation
