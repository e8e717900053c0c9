// Instructions per stage of the range-map pipeline (paper section 2.1) on a flight-size pair:
// Motorcycle (tests/data/stereo) averaged 2x2 and cropped to 256 x 243, its CAHVOR models
// transformed alike, searched with the flight defaults (the band around the epipolar curve,
// threshold 0.8, all checks). Level 16, 8, 4 and 1 maps; points nearer than 3.5 m (the
// nearer part of the scene, 2.2-5 m away) are refined.
//
// Each map runs once per stage; callgrind counts only that stage's calls (collection is toggled
// around them), so one row is one stage summed over all levels of that map.
#include <valgrind/callgrind.h>

#include <cstdio>
#include <string>
#include <vector>

#include "fsw/camera/cahvor.hpp"
#include "fsw/rangemap/camera_rig.hpp"
#include "fsw/rangemap/generator.hpp"
#include "tools/common/cahvor_file.hpp"
#include "tools/common/image_io.hpp"

namespace {

using namespace rovernav;

constexpr int kW = 256;
constexpr int kH = 243;
constexpr int kCropX = 57;  // of the 370 x 250 half-size image: centred, bottom rows
constexpr int kCropY = 7;

rangemap::FlightRangeMapGenerator generator;
rangemap::FlightRangeMap map;

std::vector<std::uint8_t> half_and_crop(const tools::GreyImage& img) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(kW) * kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const int sx = 2 * (x + kCropX);
      const int sy = 2 * (y + kCropY);
      const int sum =
          img.at(sx, sy) + img.at(sx + 1, sy) + img.at(sx, sy + 1) + img.at(sx + 1, sy + 1);
      out[static_cast<std::size_t>(y) * kW + x] = static_cast<std::uint8_t>((sum + 2) / 4);
    }
  }
  return out;
}

// x' = (x - 0.5) / 2 - crop: H' = H / 2 - (0.25 + crop) A, likewise V.
camera::Cahvor half_and_crop(const camera::Cahvor& m) {
  camera::Cahvor out = m;
  out.h = m.h / 2.0 - (0.25 + kCropX) * m.a;
  out.v = m.v / 2.0 - (0.25 + kCropY) * m.a;
  out.width_px = kW;
  out.height_px = kH;
  return out;
}

enum Stage { kWavelet, kInterest, kCorrelation, kTriangulation, kRefinement, kTotal };
const char* const kStageNames[] = {"wavelet",       "interest points", "correlation",
                                   "triangulation", "refinement",      "total"};

// Runs one map, counting only `counted`'s calls; returns the map's size.
std::size_t run(const imaging::GreyView& l, const imaging::GreyView& r,
                const rangemap::CameraRig& rig, std::uint8_t level, Stage counted) {
  // Called on entering and on leaving each stage: flips collection around the counted one.
  const auto count = [counted](Stage s) {
    if (counted != kTotal && s == counted) {
      CALLGRIND_TOGGLE_COLLECT;
    }
  };
  if (counted != kTotal) {
    CALLGRIND_TOGGLE_COLLECT;  // off: only the counted stage's calls are collected
  }
  CALLGRIND_ZERO_STATS;
  count(kWavelet);
  const rangemap::GenerateStatus status = generator.begin(l, r, rig, &rig, &map);
  count(kWavelet);
  if (status != rangemap::GenerateStatus::kOk) {
    std::printf("refused: %s\n", rangemap::generate_status_name(status));
  }
  for (int k = 0; status == rangemap::GenerateStatus::kOk && k < 5; ++k) {
    const Stage interest = generator.step_px() == 16 ? kInterest : kRefinement;
    count(interest);
    generator.find_interest_points();
    count(interest);
    count(kCorrelation);
    generator.correlate();
    count(kCorrelation);
    count(kTriangulation);
    generator.triangulate();
    count(kTriangulation);
    if (!generator.next_level()) {
      break;
    }
  }
  const std::string name = "Level " + std::to_string(level) + ": " + kStageNames[counted];
  CALLGRIND_DUMP_STATS_AT(name.c_str());
  if (counted != kTotal) {
    CALLGRIND_TOGGLE_COLLECT;  // back on
  }
  return map.size();
}

}  // namespace

int main() {
  const std::string data = std::string(ROVERNAV_TEST_DATA_DIR) + "/stereo/motorcycle/";
  tools::GreyImage left;
  tools::GreyImage right;
  camera::Cahvor cl{};
  camera::Cahvor cr{};
  std::string error;
  if (!tools::read_pgm(data + "left.pgm", &left, &error) ||
      !tools::read_pgm(data + "right.pgm", &right, &error) ||
      !tools::read_cahvor_file(data + "left.cahvor", &cl, &error) ||
      !tools::read_cahvor_file(data + "right.cahvor", &cr, &error)) {
    std::fprintf(stderr, "bench_rangemap: %s\n", error.c_str());
    return 1;
  }
  const std::vector<std::uint8_t> l = half_and_crop(left);
  const std::vector<std::uint8_t> r = half_and_crop(right);
  rangemap::CameraRigConfig rc =
      rangemap::default_camera_rig_config(half_and_crop(cl), half_and_crop(cr));
  rc.min_range_m = 1.5;
  rc.max_range_m = 7.0;
  rangemap::CameraRig rig;
  if (!rig.configure(rc)) {
    std::fprintf(stderr, "bench_rangemap: camera rig refused\n");
    return 1;
  }
  const imaging::GreyView lv{l.data(), kW, kH};
  const imaging::GreyView rv{r.data(), kW, kH};
  for (const std::uint8_t level : {16, 8, 4, 1}) {
    rangemap::GeneratorConfig c = rangemap::default_generator_config(kW, kH);
    c.final_step_px = level;
    c.danger_distance_m = 3.5;
    c.min_range_m = rc.min_range_m;
    c.max_range_m = rc.max_range_m;
    if (!generator.configure(c)) {
      return 1;
    }
    std::size_t points = 0;
    for (int s = kWavelet; s <= kTotal; ++s) {
      points = run(lv, rv, rig, level, static_cast<Stage>(s));
    }
    const rangemap::RangeMapStats& st = map.stats();
    std::printf("Level %2u: %5zu points of %5u candidates (%u positions examined)\n",
                static_cast<unsigned>(level), points, st.candidates, st.examined);
  }
  std::printf("flight instance: generator %zu bytes, range map %zu bytes (static)\n",
              sizeof(generator), sizeof(map));
  return 0;
}
