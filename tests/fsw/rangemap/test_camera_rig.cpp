// The calibrated path end to end: the rover's nominal pair (120-degree lenses with barrel
// distortion), a ray-cast scene of a textured rock on mildly textured ground, the flight search
// band around the epipolar curve projected through the models, and triangulation through CAHVOR.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "fsw/camera/cahvor.hpp"
#include "fsw/config/camera_config.hpp"
#include "fsw/config/rangemap_config.hpp"
#include "fsw/rangemap/camera_rig.hpp"
#include "fsw/rangemap/generator.hpp"

// CppUTest last: its leak-detection macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::rangemap;

namespace {

constexpr int kW = 256;
constexpr int kH = 243;

// Rock: a box 0.7-0.9 m ahead, 0.5 m wide, 0.3 m high, on the ground plane z = 0.
const Eigen::Vector3d kRockMin(0.7, -0.25, 0.0);
const Eigen::Vector3d kRockMax(0.9, 0.25, 0.3);

// A solid texture: cosines of 3-5 cm wavelength (3-8 px at the rock's distance).
double solid_texture(const Eigen::Vector3d& p, std::uint32_t seed) {
  double s = 0.0;
  for (int k = 0; k < 16; ++k) {
    seed = seed * 1664525U + 1013904223U;
    const double a = (seed >> 8) / 16777216.0 * 6.2831853;
    seed = seed * 1664525U + 1013904223U;
    const double b = (seed >> 8) / 16777216.0 * 3.1415926;
    seed = seed * 1664525U + 1013904223U;
    const double wavelength = 0.03 + 0.02 * ((seed >> 8) / 16777216.0);
    const Eigen::Vector3d dir(std::cos(a) * std::sin(b), std::sin(a) * std::sin(b), std::cos(b));
    s += std::cos(dir.dot(p) * 6.2831853 / wavelength + a);
  }
  return s / 4.0;
}

// The scene point seen along a ray: the rock's surface or the ground; false for the sky.
bool cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, Eigen::Vector3d* hit, bool* rock) {
  double t_near = 0.0;
  double t_far = 1e9;
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(d[i]) < 1e-12) {
      if (o[i] < kRockMin[i] || o[i] > kRockMax[i]) {
        t_near = 1e9;
      }
      continue;
    }
    double t0 = (kRockMin[i] - o[i]) / d[i];
    double t1 = (kRockMax[i] - o[i]) / d[i];
    if (t0 > t1) {
      std::swap(t0, t1);
    }
    t_near = std::fmax(t_near, t0);
    t_far = std::fmin(t_far, t1);
  }
  if (t_near < t_far && t_near > 0.0 && t_near < 1e8) {
    *hit = o + t_near * d;
    *rock = true;
    return true;
  }
  if (d.z() < -1e-9) {
    *hit = o + (-o.z() / d.z()) * d;
    *rock = false;
    return true;
  }
  return false;
}

std::uint8_t shade(const Eigen::Vector3d& p, bool rock) {
  // The ground's texture stays below the wavelet noise threshold: it is all ground-like.
  const double v = rock ? 128.0 + 70.0 * solid_texture(p, 5) : 110.0 + 1.5 * solid_texture(p, 9);
  return static_cast<std::uint8_t>(std::lround(std::fmin(255.0, std::fmax(0.0, v))));
}

std::vector<std::uint8_t> render(const camera::Cahvor& cam) {
  std::vector<std::uint8_t> img(kW * kH, 0);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      Eigen::Vector3d o;
      Eigen::Vector3d d;
      Eigen::Vector3d hit;
      bool rock = false;
      if (camera::unproject(cam, Eigen::Vector2d(x, y), &o, &d) && cast(o, d, &hit, &rock)) {
        img[y * kW + x] = shade(hit, rock);
      } else {
        img[y * kW + x] = 200;  // sky: flat
      }
    }
  }
  return img;
}

FlightRangeMapGenerator generator;
FlightRangeMap map;

}  // namespace

TEST_GROUP(CameraRig) {
  camera::Cahvor left{};
  camera::Cahvor right{};
  CameraRig rig;
  void setup() override {
    camera::nominal_stereo_pair(&left, &right);
    CHECK(rig.configure(default_camera_rig_config(left, right)));
  }
};

TEST(CameraRig, RegionsHoldTheTrueMatchAndTriangulationReturnsThePoint) {
  // GIVEN points of the scene 0.5-4.5 m away seen by both cameras
  int checked = 0;
  for (double x = 0.5; x <= 4.5; x += 0.5) {
    for (double y = -0.6; y <= 0.6; y += 0.3) {
      const Eigen::Vector3d p(x, y, 0.05);
      Eigen::Vector2d pl;
      Eigen::Vector2d pr;
      if (!camera::project(left, p, &pl) || !camera::project(right, p, &pr) ||
          !camera::in_image(left, pl) || !camera::in_image(right, pr)) {
        continue;
      }
      ++checked;
      // THEN the right region of the left pixel holds the right pixel, and back
      stereo::SearchRegion r{};
      CHECK(rig.right_region(pl, &r));
      int y0 = 0;
      int y1 = 0;
      stereo::region_rows(r, &y0, &y1);
      const int yr = static_cast<int>(std::lround(pr.y()));
      const int xr = static_cast<int>(std::lround(pr.x()));
      CHECK(yr >= y0 && yr <= y1);
      const stereo::RowSpan span = stereo::region_span(r, yr);
      CHECK(xr >= span.x_first && xr <= span.x_last);
      CHECK(rig.left_region(pr, &r));
      stereo::region_rows(r, &y0, &y1);
      CHECK(std::lround(pl.y()) >= y0 && std::lround(pl.y()) <= y1);
      // AND the exact pixels triangulate to the point, its range from the left camera
      Eigen::Vector3d q;
      double range_m = 0.0;
      CHECK(rig.triangulate(pl, pr, &q, &range_m));
      CHECK((q - p).norm() < 1e-6);
      DOUBLES_EQUAL((p - left.c).norm(), range_m, 1e-6);
    }
  }
  CHECK(checked > 15);
}

// Distance (px) from p to the polyline of a region.
double distance_to_curve(const stereo::SearchRegion& r, const Eigen::Vector2d& p) {
  double best = 1e9;
  for (std::size_t k = 0; k + 1 < r.vertex_count; ++k) {
    const Eigen::Vector2d a = r.vertex_px[k];
    const Eigen::Vector2d d = r.vertex_px[k + 1] - a;
    const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * d - p).norm());
  }
  return best;
}

TEST(CameraRig, CurveFollowsTheDistortedEpipolarCurveInTheCorners) {
  // GIVEN left pixels at the centre and 8 px in from each corner, where the lenses bend most
  const double w = left.width_px - 1.0;
  const double h = left.height_px - 1.0;
  const Eigen::Vector2d pixels[] = {{w / 2, h / 2}, {8, 8}, {w - 8, 8}, {8, h - 8}, {w - 8, h - 8}};
  double worst_px = 0.0;
  for (const Eigen::Vector2d& pl : pixels) {
    stereo::SearchRegion r{};
    CHECK(rig.right_region(pl, &r));
    Eigen::Vector3d origin;
    Eigen::Vector3d direction;
    CHECK(camera::unproject(left, pl, &origin, &direction));
    // WHEN the ray is projected densely between the range bounds
    for (int k = 0; k <= 400; ++k) {
      const double range_m =
          config::kMinRangeM + (config::kMaxRangeM - config::kMinRangeM) * k / 400;
      Eigen::Vector2d pr;
      CHECK(camera::project(right, origin + range_m * direction, &pr));
      worst_px = std::max(worst_px, distance_to_curve(r, pr));
    }
  }
  // THEN no projected point is farther from the sampled curve than a tenth of a pixel
  CHECK_TEXT(worst_px < 0.1, std::to_string(worst_px).c_str());
}

TEST(CameraRig, RefusesBadPairsAndBounds) {
  CameraRigConfig c = default_camera_rig_config(left, left);  // one centre
  CHECK_FALSE(rig.configure(c));
  c = default_camera_rig_config(left, right);
  c.min_range_m = 2.0;
  c.max_range_m = 1.0;
  CHECK_FALSE(rig.configure(c));
  c = default_camera_rig_config(left, right);
  c.max_ray_gap_m = 0.0;
  CHECK_FALSE(rig.configure(c));
  // AND rays far apart (a vertical mismatch of 20 px) are not triangulated
  CHECK(rig.configure(default_camera_rig_config(left, right)));
  Eigen::Vector2d pl;
  Eigen::Vector2d pr;
  CHECK(camera::project(left, Eigen::Vector3d(1.0, 0.0, 0.1), &pl));
  CHECK(camera::project(right, Eigen::Vector3d(1.0, 0.0, 0.1), &pr));
  Eigen::Vector3d q;
  double range_m = 0.0;
  CHECK_FALSE(rig.triangulate(pl, pr + Eigen::Vector2d(0, 20), &q, &range_m));
}

TEST(CameraRig, FlightPipelineMapsARockThroughDistortedLenses) {
  // GIVEN the nominal pair looking at a textured rock 0.7 m ahead on faintly textured ground
  const std::vector<std::uint8_t> l = render(left);
  const std::vector<std::uint8_t> r = render(right);
  // WHEN a Level-4 map is made with the flight defaults and a danger distance of 1.5 m
  GeneratorConfig c = default_generator_config(kW, kH);
  c.final_step_px = 4;
  c.danger_distance_m = 1.5;
  CHECK(generator.configure(c));
  CHECK(GenerateStatus::kOk == generator.generate(imaging::GreyView{l.data(), kW, kH},
                                                  imaging::GreyView{r.data(), kW, kH}, rig, &rig,
                                                  &map));
  // THEN the points lie where the left pixel's ray meets the scene, within the depth of half a
  // pixel of disparity (Z^2 0.5 / (f B): 3.3 cm at 0.7 m with f = 74 px and B = 0.1 m), for 85 %
  // of them; the others next to the rock's outline carry the rock's depth (its texture fills
  // their correlation window while the ground behind is flat): 98 % lie at the depth of a scene
  // point inside their 7x7 window. Most (80 %) are on the rock, most refined to Level 4; the
  // ground's faint texture gives the rest where it correlates along the narrow band.
  CHECK(map.metric());
  std::size_t on_surface = 0;
  std::size_t in_window = 0;
  std::size_t on_rock = 0;
  std::size_t level4 = 0;
  const auto near_hit = [&](int x, int y, const Eigen::Vector3d& q, bool* rock) {
    Eigen::Vector3d o;
    Eigen::Vector3d d;
    Eigen::Vector3d truth;
    if (!camera::unproject(left, Eigen::Vector2d(x, y), &o, &d) || !cast(o, d, &truth, rock)) {
      return false;
    }
    const double z = (truth - left.c).norm();
    return (q - truth).norm() < z * z * 0.5 / (config::kCameraFocalPx * config::kStereoBaselineM);
  };
  for (std::size_t i = 0; i < map.size(); ++i) {
    const RangePoint& p = map.at(i);
    const Eigen::Vector3d q = map.point(i).cast<double>();
    bool rock = false;
    if (near_hit(p.xl_px, p.yl_px, q, &rock)) {
      ++on_surface;
    }
    on_rock += rock ? 1U : 0U;
    bool found = false;
    for (int dy = -3; dy <= 3 && !found; ++dy) {
      for (int dx = -3; dx <= 3 && !found; ++dx) {
        bool ignored = false;
        found = near_hit(p.xl_px + dx, p.yl_px + dy, q, &ignored);
      }
    }
    in_window += found ? 1U : 0U;
    level4 += p.level_px == 4 ? 1U : 0U;
  }
  const RangeMapStats& s = map.stats();
  LONGS_EQUAL(s.candidates, s.accepted + s.total_rejected());
  CHECK(map.size() > 100);
  CHECK(on_surface * 100 >= map.size() * 85);
  CHECK(in_window * 100 >= map.size() * 98);
  CHECK(on_rock * 100 >= map.size() * 80);
  CHECK(level4 > map.size() / 2);
}
