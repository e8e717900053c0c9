#include "fsw/rangemap/generator.hpp"

#include <cmath>
#include <limits>

#include "platform/assert.hpp"
#include "platform/time.hpp"

namespace rovernav::rangemap {

namespace {

constexpr int kInterestMarginPx = 8;
static_assert(kInterestMarginPx >= stereo::kWindowRadiusPx, "the correlation window fits");

bool valid_step(std::uint8_t step) {
  return step == 16U || step == 8U || step == 4U || step == 2U || step == 1U;
}

RejectReason reason_of(stereo::MatchOutcome outcome) {
  switch (outcome) {
    case stereo::MatchOutcome::kWindowOutside:
      return RejectReason::kWindowOutside;
    case stereo::MatchOutcome::kFlatWindow:
      return RejectReason::kFlatWindow;
    case stereo::MatchOutcome::kNoCandidates:
      return RejectReason::kNoCandidates;
    case stereo::MatchOutcome::kBelowThreshold:
      return RejectReason::kBelowThreshold;
    case stereo::MatchOutcome::kNotUnique:
      return RejectReason::kNotUnique;
    case stereo::MatchOutcome::kLeftRightMismatch:
      return RejectReason::kLeftRightMismatch;
    case stereo::MatchOutcome::kPeakOnBorder:
      return RejectReason::kPeakOnBorder;
    case stereo::MatchOutcome::kHalfWindowMismatch:
      return RejectReason::kHalfWindowMismatch;
    case stereo::MatchOutcome::kAccepted:
    case stereo::MatchOutcome::kCount:
    default:
      RN_ASSERT(false);
      return RejectReason::kCount;
  }
}

std::int16_t score_q15(double s) {
  const double v = std::round(s * 32767.0);
  return static_cast<std::int16_t>(v > 32767.0 ? 32767.0 : (v < -32767.0 ? -32767.0 : v));
}

}  // namespace

const char* generate_status_name(GenerateStatus status) {
  switch (status) {
    case GenerateStatus::kOk:
      return "ok";
    case GenerateStatus::kSizeMismatch:
      return "the two images differ in size";
    case GenerateStatus::kImageTooLarge:
      return "image larger than the static buffers";
    case GenerateStatus::kImageTooSmall:
      return "image too small for the wavelet levels";
    case GenerateStatus::kGroundOutside:
      return "ground region outside the image";
    case GenerateStatus::kNoGroundWindow:
      return "no ground window fits in the ground region";
    default:
      return "unknown";
  }
}

GeneratorConfig default_generator_config(std::uint16_t width_px, std::uint16_t height_px) {
  return GeneratorConfig{imaging::default_texture_config(width_px, height_px),
                         stereo::default_match_config(),
                         imaging::PixelRect{0, 0, width_px, height_px},
                         config::kFinalStepPx,
                         config::kDangerDistanceM,
                         false,
                         config::kMinRangeM,
                         config::kMaxRangeM};
}

bool RangeMapGenerator::configure_with(const GeneratorConfig& config,
                                       const GeneratorWorkspace& workspace) {
  const std::size_t pixels = std::size_t{workspace.max_width_px} * workspace.max_height_px;
  const std::size_t longest = workspace.max_width_px > workspace.max_height_px
                                  ? workspace.max_width_px
                                  : workspace.max_height_px;
  RN_ASSERT(workspace.coeffs != nullptr && workspace.line != nullptr &&
            workspace.visited_bits != nullptr && workspace.pending_bits != nullptr &&
            workspace.refine_bits != nullptr);
  RN_ASSERT(workspace.coeff_capacity >= pixels && workspace.line_capacity >= longest &&
            workspace.bit_words * 32U >= pixels);
  configured_ = texture_.configure(config.texture) && matcher_.configure(config.match) &&
                valid_step(config.final_step_px) && std::isfinite(config.danger_distance_m) &&
                config.danger_distance_m >= 0.0 && std::isfinite(config.max_range_m) &&
                config.min_range_m > 0.0 && config.min_range_m < config.max_range_m;
  running_ = false;
  if (configured_) {
    config_ = config;
    workspace_ = workspace;
  }
  return configured_;
}

bool RangeMapGenerator::test_bit(const std::uint32_t* bits, int x, int y) const {
  const std::size_t i = static_cast<std::size_t>(y) * left_.width_px + static_cast<std::size_t>(x);
  return (bits[i >> 5U] & (1U << (i & 31U))) != 0U;
}

void RangeMapGenerator::set_bit(std::uint32_t* bits, int x, int y) const {
  const std::size_t i = static_cast<std::size_t>(y) * left_.width_px + static_cast<std::size_t>(x);
  bits[i >> 5U] |= 1U << (i & 31U);
}

void RangeMapGenerator::clear_bit(std::uint32_t* bits, int x, int y) const {
  const std::size_t i = static_cast<std::size_t>(y) * left_.width_px + static_cast<std::size_t>(x);
  bits[i >> 5U] &= ~(1U << (i & 31U));
}

void RangeMapGenerator::add_stage_time(Stage stage, std::uint64_t start_ns) {
  map_->mutable_stats().stage_ns[static_cast<std::size_t>(stage)] +=
      platform::monotonic_ns() - start_ns;
}

void RangeMapGenerator::reject(RejectReason reason) {
  ++map_->mutable_stats().rejected[static_cast<std::size_t>(reason)];
}

GenerateStatus RangeMapGenerator::generate(const imaging::GreyView& left,
                                           const imaging::GreyView& right,
                                           const stereo::EpipolarGeometry& geometry,
                                           const Triangulator* triangulator, RangeMap* map) {
  const GenerateStatus status = begin(left, right, geometry, triangulator, map);
  if (status != GenerateStatus::kOk) {
    return status;
  }
  for (std::size_t level = 0; level < kLevelCount; ++level) {  // 16, 8, 4, 2, 1 at most
    find_interest_points();
    correlate();
    triangulate();
    if (!next_level()) {
      break;
    }
  }
  return GenerateStatus::kOk;
}

GenerateStatus RangeMapGenerator::begin(const imaging::GreyView& left,
                                        const imaging::GreyView& right,
                                        const stereo::EpipolarGeometry& geometry,
                                        const Triangulator* triangulator, RangeMap* map) {
  RN_ASSERT(configured_);
  RN_ASSERT(map != nullptr && left.pixels != nullptr && right.pixels != nullptr);
  running_ = false;
  map->reset(triangulator != nullptr);
  GenerateStatus status = GenerateStatus::kOk;
  if (left.width_px != right.width_px || left.height_px != right.height_px) {
    status = GenerateStatus::kSizeMismatch;
  } else if (left.width_px > workspace_.max_width_px || left.height_px > workspace_.max_height_px) {
    status = GenerateStatus::kImageTooLarge;
  }
  map_ = map;
  imaging::WaveletPlane plane{};
  if (status == GenerateStatus::kOk) {
    const std::uint64_t start_ns = platform::monotonic_ns();
    const imaging::WaveletStatus ws = imaging::haar_forward(
        left, config_.texture.levels, workspace_.coeffs, workspace_.coeff_capacity, workspace_.line,
        workspace_.line_capacity, &plane);
    add_stage_time(Stage::kWavelet, start_ns);
    if (ws == imaging::WaveletStatus::kBadLevels) {
      status = GenerateStatus::kImageTooSmall;
    } else if (ws != imaging::WaveletStatus::kOk) {
      status = GenerateStatus::kImageTooLarge;
    }
  }
  if (status == GenerateStatus::kOk) {
    const std::uint64_t start_ns = platform::monotonic_ns();
    const imaging::TextureStatus ts = texture_.analyse(&plane);
    add_stage_time(Stage::kInterestPoints, start_ns);
    if (ts == imaging::TextureStatus::kGroundOutside) {
      status = GenerateStatus::kGroundOutside;
    } else if (ts == imaging::TextureStatus::kNoGroundWindow) {
      status = GenerateStatus::kNoGroundWindow;
    } else {
      RN_ASSERT(ts == imaging::TextureStatus::kOk);
    }
  }
  if (status != GenerateStatus::kOk) {
    map->reset(triangulator != nullptr);
    events::raise(kEventRejectedInput, platform::Severity::kWarning,
                  static_cast<std::int32_t>(status), left.width_px);
    return status;
  }
  left_ = left;
  right_ = right;
  geometry_ = &geometry;
  triangulator_ = triangulator;
  // Interest points keep eq. (1)'s level-0 window (16 px) and the correlation window inside.
  const int margin = kInterestMarginPx;
  const auto clip = [](int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); };
  roi_ = imaging::PixelRect{
      static_cast<std::uint16_t>(clip(config_.roi.x0_px, margin, left.width_px - margin)),
      static_cast<std::uint16_t>(clip(config_.roi.y0_px, margin, left.height_px - margin)),
      static_cast<std::uint16_t>(clip(config_.roi.x1_px, margin, left.width_px - margin)),
      static_cast<std::uint16_t>(clip(config_.roi.y1_px, margin, left.height_px - margin))};
  const std::size_t words = (std::size_t{left.width_px} * left.height_px + 31U) / 32U;
  for (std::size_t i = 0; i < words; ++i) {
    workspace_.visited_bits[i] = 0;
    workspace_.pending_bits[i] = 0;
    workspace_.refine_bits[i] = 0;
  }
  step_px_ = config::kInitialStepPx;
  level_begin_ = 0;
  capacity_reported_ = false;
  running_ = true;
  return GenerateStatus::kOk;
}

void RangeMapGenerator::examine(int x, int y) {
  if (!roi_.contains(x, y) || test_bit(workspace_.visited_bits, x, y)) {
    return;
  }
  set_bit(workspace_.visited_bits, x, y);
  ++map_->mutable_stats().examined;
  const imaging::Signature s =
      texture_.signature(static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(y));
  if (texture_.is_interesting(s)) {
    set_bit(workspace_.pending_bits, x, y);
    if (config_.refine_all) {
      set_bit(workspace_.refine_bits, x, y);
    }
  }
}

void RangeMapGenerator::find_interest_points() {
  RN_ASSERT(running_);
  const std::uint64_t start_ns = platform::monotonic_ns();
  const int step = step_px_;
  if (step == config::kInitialStepPx) {
    for (int y = roi_.y0_px; y < roi_.y1_px; y += step) {
      for (int x = roi_.x0_px; x < roi_.x1_px; x += step) {
        examine(x, y);
      }
    }
    add_stage_time(Stage::kInterestPoints, start_ns);
    return;
  }
  // Section 2.1.4: the stepsize^2 area around each point kept for refinement, at stepsize / 2.
  const int parent_step = 2 * step;
  for (int y = roi_.y0_px; y < roi_.y1_px; y += parent_step) {
    for (int x = roi_.x0_px; x < roi_.x1_px; x += parent_step) {
      if (!test_bit(workspace_.refine_bits, x, y)) {
        continue;
      }
      for (int dy = -step; dy <= step; dy += step) {
        for (int dx = -step; dx <= step; dx += step) {
          examine(x + dx, y + dy);
        }
      }
    }
  }
  add_stage_time(Stage::kRefinement, start_ns);
}

void RangeMapGenerator::correlate() {
  RN_ASSERT(running_);
  const std::uint64_t start_ns = platform::monotonic_ns();
  RangeMapStats& stats = map_->mutable_stats();
  const std::size_t level = level_index(step_px_);
  const int step = step_px_;
  for (int y = roi_.y0_px; y < roi_.y1_px; y += step) {
    for (int x = roi_.x0_px; x < roi_.x1_px; x += step) {
      if (!test_bit(workspace_.pending_bits, x, y)) {
        continue;
      }
      clear_bit(workspace_.pending_bits, x, y);
      ++stats.candidates;
      ++stats.candidates_by_level[level];
      if (map_->size() >= map_->capacity()) {
        reject(RejectReason::kCapacityFull);
        if (!capacity_reported_) {
          capacity_reported_ = true;
          events::raise(kEventCapacityFull, platform::Severity::kWarning,
                        static_cast<std::int32_t>(map_->capacity()), step_px_);
        }
        continue;
      }
      stereo::Match match;  // filled on kAccepted
      const stereo::MatchOutcome outcome = matcher_.match(left_, right_, *geometry_, x, y, &match);
      if (outcome != stereo::MatchOutcome::kAccepted) {
        reject(reason_of(outcome));
        continue;
      }
      RangePoint point{};
      point.x = fixed::MetresQ3_12::nan();
      point.y = fixed::MetresQ3_12::nan();
      point.z = fixed::MetresQ3_12::nan();
      point.xr = fixed::PixelsQ10_6::from(match.right_px.x());
      point.yr = fixed::PixelsQ10_6::from(match.right_px.y());
      point.score_q15 = score_q15(match.score);
      point.xl_px = static_cast<std::uint16_t>(x) & 0x7FFU;
      point.yl_px = static_cast<std::uint16_t>(y) & 0x7FFU;
      point.level_px = step_px_ & 0x1FU;
      const bool pushed = map_->push(point);
      RN_ASSERT(pushed);
      if (triangulator_ == nullptr) {
        ++stats.accepted;
        ++stats.accepted_by_level[level];
      }
    }
  }
  add_stage_time(Stage::kCorrelation, start_ns);
}

void RangeMapGenerator::triangulate() {
  RN_ASSERT(running_);
  if (triangulator_ == nullptr) {
    return;
  }
  const std::uint64_t start_ns = platform::monotonic_ns();
  RangeMapStats& stats = map_->mutable_stats();
  const std::size_t level = level_index(step_px_);
  std::size_t kept = level_begin_;
  const std::size_t end = map_->size();
  for (std::size_t i = level_begin_; i < end; ++i) {
    RangePoint p = map_->at(i);
    Eigen::Vector3d xyz_m;
    double range_m = 0.0;
    if (!triangulator_->triangulate(Eigen::Vector2d(p.xl_px, p.yl_px),
                                    Eigen::Vector2d(p.xr.to_double(), p.yr.to_double()), &xyz_m,
                                    &range_m)) {
      reject(RejectReason::kTriangulationFailed);
      continue;
    }
    if (!(range_m >= config_.min_range_m && range_m <= config_.max_range_m)) {
      reject(RejectReason::kOutOfRange);
      continue;
    }
    // A point the stored format cannot hold (a tool's rig, far from its origin) is out of range.
    bool saturated[3] = {false, false, false};
    p.x = fixed::MetresQ3_12::from(xyz_m.x(), &saturated[0]);
    p.y = fixed::MetresQ3_12::from(xyz_m.y(), &saturated[1]);
    p.z = fixed::MetresQ3_12::from(xyz_m.z(), &saturated[2]);
    if (saturated[0] || saturated[1] || saturated[2]) {
      reject(RejectReason::kOutOfRange);
      continue;
    }
    map_->mutable_at(kept++) = p;
    ++stats.accepted;
    ++stats.accepted_by_level[level];
    if (range_m < config_.danger_distance_m) {
      set_bit(workspace_.refine_bits, p.xl_px, p.yl_px);
    }
  }
  map_->truncate(kept);
  add_stage_time(Stage::kTriangulation, start_ns);
}

bool RangeMapGenerator::next_level() {
  RN_ASSERT(running_);
  level_begin_ = map_->size();
  if (step_px_ <= config_.final_step_px) {
    running_ = false;
    events::raise(kEventMapDone, platform::Severity::kInfo,
                  static_cast<std::int32_t>(map_->stats().accepted),
                  static_cast<std::int32_t>(map_->stats().candidates));
    return false;
  }
  step_px_ = static_cast<std::uint8_t>(step_px_ / 2U);
  return true;
}

}  // namespace rovernav::rangemap
