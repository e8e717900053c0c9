// Range maps of real stereo pairs with ground truth (tests/data/stereo, Middlebury): the share of
// accepted matches within 1 and 2 px of the true disparity, the RMS error of those within 1 px,
// and on Motorcycle the depth error of the triangulated points. Level 1 at the tools' capacity.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fsw/rangemap/camera_rig.hpp"
#include "fsw/rangemap/generator.hpp"
#include "fsw/stereo/epipolar.hpp"
#include "tools/common/cahvor_file.hpp"
#include "tools/common/image_io.hpp"

// CppUTest last: its leak-detection macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::rangemap;

namespace {

ToolRangeMapGenerator generator;
ToolRangeMap map;

const std::string kData = std::string(ROVERNAV_TEST_DATA_DIR) + "/stereo/";

struct Accuracy {
  std::size_t matches = 0;  // accepted matches with a known true disparity
  std::size_t unknown = 0;  // accepted where the truth is unknown (inf)
  double within_1px = 0.0;  // share
  double within_2px = 0.0;
  double rms_within_1px_px = 0.0;
};

Accuracy accuracy(const RangeMap& m, const tools::FloatImage& truth) {
  Accuracy a;
  std::size_t n1 = 0;
  std::size_t n2 = 0;
  double sq = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const RangePoint& p = m.at(i);
    const float d_true = truth.at(p.xl_px, p.yl_px);
    if (!std::isfinite(d_true)) {
      ++a.unknown;
      continue;
    }
    const double e = (p.xl_px - p.xr.to_double()) - d_true;
    ++a.matches;
    if (std::fabs(e) <= 1.0) {
      ++n1;
      sq += e * e;
    }
    n2 += std::fabs(e) <= 2.0 ? 1U : 0U;
  }
  if (a.matches > 0) {
    a.within_1px = static_cast<double>(n1) / a.matches;
    a.within_2px = static_cast<double>(n2) / a.matches;
  }
  a.rms_within_1px_px = n1 > 0 ? std::sqrt(sq / n1) : 0.0;
  return a;
}

void print(const char* what, const Accuracy& a) {
  std::printf(
      "\n%-44s %6zu matches (+%zu unknown truth): %5.2f %% within 1 px, %5.2f %% within "
      "2 px, RMS %.3f px",
      what, a.matches, a.unknown, 100.0 * a.within_1px, 100.0 * a.within_2px, a.rms_within_1px_px);
}

struct Pair {
  tools::GreyImage left;
  tools::GreyImage right;
  tools::FloatImage truth;
};

Pair load(const std::string& name) {
  Pair p;
  std::string error;
  CHECK_TEXT(tools::read_pgm(kData + name + "/left.pgm", &p.left, &error), error.c_str());
  CHECK_TEXT(tools::read_pgm(kData + name + "/right.pgm", &p.right, &error), error.c_str());
  CHECK_TEXT(tools::read_pfm(kData + name + "/disp0GT.pfm", &p.truth, &error), error.c_str());
  return p;
}

imaging::GreyView view(const tools::GreyImage& img) {
  return imaging::GreyView{img.pixels.data(), static_cast<std::uint16_t>(img.width_px),
                           static_cast<std::uint16_t>(img.height_px)};
}

// Middlebury calib.txt: cam0=[f 0 cx; ...], doffs=..., baseline=... (mm).
void read_calib(const std::string& path, double* f_px, double* baseline_m, double* doffs_px) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("cam0=[", 0) == 0) {
      *f_px = std::stod(line.substr(6));
    } else if (line.rfind("doffs=", 0) == 0) {
      *doffs_px = std::stod(line.substr(6));
    } else if (line.rfind("baseline=", 0) == 0) {
      *baseline_m = std::stod(line.substr(9)) / 1000.0;
    }
  }
}

Accuracy run_cones(const Pair& p, const GeneratorConfig& c) {
  stereo::RectifiedGeometry geometry;
  CHECK(geometry.configure(stereo::RectifiedConfig{0.0, 64.0, 0, 0}));
  CHECK(generator.configure(c));
  CHECK(GenerateStatus::kOk ==
        generator.generate(view(p.left), view(p.right), geometry, nullptr, &map));
  return accuracy(map, p.truth);
}

GeneratorConfig level1_config(const Pair& p) {
  GeneratorConfig c = default_generator_config(static_cast<std::uint16_t>(p.left.width_px),
                                               static_cast<std::uint16_t>(p.left.height_px));
  c.final_step_px = 1;
  return c;
}

}  // namespace

TEST_GROUP(RealStereo){};

TEST(RealStereo, MotorcycleLevel1WithCahvorModels) {
  // GIVEN Middlebury Motorcycle (741 x 500) and its calibration as CAHVOR models
  const Pair p = load("motorcycle");
  camera::Cahvor cl{};
  camera::Cahvor cr{};
  std::string error;
  CHECK_TEXT(tools::read_cahvor_file(kData + "motorcycle/left.cahvor", &cl, &error), error.c_str());
  CHECK_TEXT(tools::read_cahvor_file(kData + "motorcycle/right.cahvor", &cr, &error),
             error.c_str());
  // The scene lies 2.1-5.1 m from the cameras: search 1.5-7 m. The models are exact pinholes of a
  // rectified pair, so the epipolar line needs no row or column tolerance.
  CameraRigConfig rc = default_camera_rig_config(cl, cr);
  rc.min_range_m = 1.5;
  rc.max_range_m = 7.0;
  rc.row_band_px = 0;
  rc.col_band_px = 0;
  CameraRig rig;
  CHECK(rig.configure(rc));
  GeneratorConfig c = level1_config(p);
  c.min_range_m = rc.min_range_m;
  c.max_range_m = rc.max_range_m;
  c.danger_distance_m = 100.0;  // everything is near enough to refine: a full Level-1 map
  // WHEN a Level-1 map is made
  CHECK(generator.configure(c));
  CHECK(GenerateStatus::kOk == generator.generate(view(p.left), view(p.right), rig, &rig, &map));
  // THEN at least 90 % of the accepted matches lie within 1 px of the true disparity, 93 % within
  // 2 px, and those within 1 px have an RMS error of at most 0.3 px
  const Accuracy a = accuracy(map, p.truth);
  print("Motorcycle, Level 1, CAHVOR:", a);
  CHECK(a.matches > 50000);
  CHECK(a.within_1px >= 0.90);
  CHECK(a.within_2px >= 0.93);
  CHECK(a.rms_within_1px_px <= 0.3);
  // AND the triangulated depth agrees with Z = f B / (d + doffs) of the true disparity
  double f_px = 0.0;
  double baseline_m = 0.0;
  double doffs_px = 0.0;
  read_calib(kData + "motorcycle/calib.txt", &f_px, &baseline_m, &doffs_px);
  CHECK(f_px > 0.0 && baseline_m > 0.0);
  std::vector<double> rel;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const RangePoint& q = map.at(i);
    const float d_true = p.truth.at(q.xl_px, q.yl_px);
    if (std::isfinite(d_true)) {
      const double z_true = f_px * baseline_m / (d_true + doffs_px);
      rel.push_back(std::fabs(q.z.to_double() - z_true) / z_true);
    }
  }
  std::sort(rel.begin(), rel.end());
  const double median = rel[rel.size() / 2];
  const double p90 = rel[rel.size() * 9 / 10];
  std::printf(
      "\nMotorcycle depth error vs f B / (d + doffs): median %.3f %%, 90th percentile "
      "%.3f %% of %zu points",
      100.0 * median, 100.0 * p90, rel.size());
  CHECK(median < 0.01);  // 0.25 px of disparity at d + doffs ~ 70 px is 0.4 %
}

TEST(RealStereo, ConesLevel1Rectified) {
  // GIVEN Middlebury Cones (450 x 375, rectified, no metric calibration)
  const Pair p = load("cones");
  // WHEN a Level-1 map is made with the flight defaults (every interesting point refined)
  GeneratorConfig c = level1_config(p);
  c.refine_all = true;
  const Accuracy a = run_cones(p, c);
  print("Cones, Level 1, rectified:", a);
  // THEN at least 94 % within 1 px, 96 % within 2 px, RMS at most 0.3 px
  CHECK(a.matches > 20000);
  CHECK(a.within_1px >= 0.94);
  CHECK(a.within_2px >= 0.96);
  CHECK(a.rms_within_1px_px <= 0.3);
}

namespace {

// Pixel locking: eq. (5) pulls disparities toward whole pixels, so the mean error where the true
// disparity is a whole pixel and a quarter lies below the mean error where it is three quarters
// past (Cones' truth comes in quarter pixels). The pull's size is their difference, in px.
double pull_toward_whole_pixels_px(const RangeMap& m, const tools::FloatImage& truth) {
  double sum[2] = {0.0, 0.0};
  int n[2] = {0, 0};
  for (std::size_t i = 0; i < m.size(); ++i) {
    const RangePoint& p = m.at(i);
    const float d_true = truth.at(p.xl_px, p.yl_px);
    const double e = (p.xl_px - p.xr.to_double()) - d_true;
    if (!std::isfinite(d_true) || std::fabs(e) > 1.0) {
      continue;
    }
    const double fraction = d_true - std::floor(d_true);
    const int quarter = static_cast<int>(std::lround(4.0 * fraction));
    if (quarter == 1 || quarter == 3) {
      sum[quarter / 2] += e;
      ++n[quarter / 2];
    }
  }
  CHECK(n[0] > 1000 && n[1] > 1000);
  return sum[1] / n[1] - sum[0] / n[0];
}

}  // namespace

TEST(RealStereo, ErrorCancellingCutsThePullTowardWholePixelsOnCones) {
  // GIVEN Cones  WHEN Level-1 maps are made with eq. (5) alone and with error cancelling
  const Pair p = load("cones");
  GeneratorConfig c = level1_config(p);
  c.refine_all = true;
  c.match.subpixel_error_cancel = false;
  const Accuracy a_plain = run_cones(p, c);
  const double pull_plain_px = pull_toward_whole_pixels_px(map, p.truth);
  c.match.subpixel_error_cancel = true;
  const Accuracy a_cancel = run_cones(p, c);
  const double pull_cancel_px = pull_toward_whole_pixels_px(map, p.truth);
  print("Cones, Level 1, eq. (5) alone:", a_plain);
  print("Cones, Level 1, error cancelling:", a_cancel);
  std::printf("\n  pull toward whole pixels: %.3f px -> %.3f px\n", pull_plain_px, pull_cancel_px);
  // THEN eq. (5) alone pulls by about a tenth of a pixel, and error cancelling takes out at least
  // a third of that without losing matches or accuracy
  CHECK(pull_plain_px > 0.08);
  CHECK(pull_cancel_px < 0.67 * pull_plain_px);
  CHECK(a_cancel.matches == a_plain.matches);
  CHECK(a_cancel.within_1px >= a_plain.within_1px - 0.002);
}

TEST(RealStereo, EachCheckImprovesConesAtLevel4) {
  // GIVEN Cones  WHEN Level-4 maps are made with each check switched off in turn, and all off
  const Pair p = load("cones");
  GeneratorConfig all = default_generator_config(static_cast<std::uint16_t>(p.left.width_px),
                                                 static_cast<std::uint16_t>(p.left.height_px));
  all.final_step_px = 4;
  all.refine_all = true;
  GeneratorConfig no_lr = all;
  no_lr.match.left_right_check = false;
  GeneratorConfig no_unique = all;
  no_unique.match.uniqueness_test = false;
  GeneratorConfig no_half = all;
  no_half.match.half_window_test = false;
  GeneratorConfig none = no_lr;
  none.match.uniqueness_test = false;
  none.match.half_window_test = false;
  const Accuracy a_all = run_cones(p, all);
  const Accuracy a_lr = run_cones(p, no_lr);
  const Accuracy a_unique = run_cones(p, no_unique);
  const Accuracy a_half = run_cones(p, no_half);
  const Accuracy a_none = run_cones(p, none);
  print("Cones, Level 4, all checks:", a_all);
  print("Cones, Level 4, no left-right check:", a_lr);
  print("Cones, Level 4, no uniqueness test:", a_unique);
  print("Cones, Level 4, no half-window test:", a_half);
  print("Cones, Level 4, none of the three:", a_none);
  std::printf("\n");
  // THEN each check raises the share within 1 px and costs matches
  CHECK(a_all.within_1px > a_lr.within_1px);
  CHECK(a_all.within_1px > a_unique.within_1px);
  CHECK(a_all.within_1px > a_half.within_1px);
  CHECK(a_lr.within_1px > a_none.within_1px);
  CHECK(a_all.matches < a_lr.matches && a_all.matches < a_unique.matches &&
        a_all.matches < a_half.matches);
}
