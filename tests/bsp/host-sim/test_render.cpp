#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "fsw/camera/cahvor.hpp"
#include "host_sim/sim/simulator.hpp"

// CppUTest last: its leak detector redefines operator new for what follows.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::sim;

namespace {

constexpr int kW = hal::kFrameWidthPx;
constexpr int kH = hal::kFrameHeightPx;

// One rig for every simulator of the group (unprojecting all pixels takes ~1 s in debug), made
// before the tests run so that the leak detector does not count it.
const std::shared_ptr<const StereoRig> kRig =
    std::make_shared<const StereoRig>(StereoRigConfig::nominal());
std::shared_ptr<const StereoRig> nominal_rig() {
  return kRig;
}

// A flat sandy pit (no relief, no rocks) with the rover in the middle facing +X.
SimConfig flat_sim(double sand_contrast) {
  SimConfig c;
  c.world.undulation_amplitude_m = 0.0;
  c.world.ripple_amplitude_m = 0.0;
  c.world.random_rock_count = 0;
  c.world.sand_texture_contrast = sand_contrast;
  c.rover.start = geometry::Pose2{3.0, 2.25, 0.0};
  return c;
}

double at(const std::vector<std::uint8_t>& im, int x, int y) {
  return im[static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x)];
}

// Zero-mean normalised cross-correlation of (2r+1)^2 windows centred at (xl, yl) and (xr, yr).
double ncc(const std::vector<std::uint8_t>& l, int xl, int yl, const std::vector<std::uint8_t>& r,
           int xr, int yr, int half) {
  double sl = 0, sr = 0, sll = 0, srr = 0, slr = 0;
  int n = 0;
  for (int dy = -half; dy <= half; ++dy) {
    for (int dx = -half; dx <= half; ++dx) {
      const double a = at(l, xl + dx, yl + dy);
      const double b = at(r, xr + dx, yr + dy);
      sl += a;
      sr += b;
      sll += a * a;
      srr += b * b;
      slr += a * b;
      ++n;
    }
  }
  const double cov = slr - sl * sr / n;
  const double vl = sll - sl * sl / n;
  const double vr = srr - sr * sr / n;
  return vl > 0 && vr > 0 ? cov / std::sqrt(vl * vr) : -1.0;
}

double parabola_peak(double minus, double centre, double plus) {
  const double denom = minus + plus - 2.0 * centre;
  return denom < 0.0 ? 0.5 * (minus - plus) / denom : 0.0;
}

}  // namespace

TEST_GROUP(SimRender){};

TEST(SimRender, FlatPlaneRangeImageLiesOnThePlaneAlongTheRays) {
  // GIVEN a flat pit and the rover standing level on it
  Simulator sim(flat_sim(0.08), nominal_rig());
  RangeImage left;
  RangeImage right;
  sim.render_truth(&left, &right);
  const CameraRays& rays = sim.rig().left_rays();
  int floor_pixels = 0;
  for (std::size_t p = 0; p < left.range_m.size(); ++p) {
    if (left.surface[p] != Surface::kSand) {
      continue;
    }
    ++floor_pixels;
    // THEN every floor hit is on z = 0 and at the analytic ray-plane distance (0.1 mm)
    const Eigen::Vector3d& o = rays.centre_origin(p);
    const Eigen::Vector3d& d = rays.centre_direction(p);
    const double t = -o.z() / d.z();
    DOUBLES_EQUAL(0.0, left.point_rover[p].z(), 1e-4);
    DOUBLES_EQUAL(t, left.range_m[p], 1e-4);
  }
  // AND most of the lower image is floor; the bottom row sees the ground just ahead
  CHECK(floor_pixels > kW * kH / 2);
  const std::size_t bottom = static_cast<std::size_t>(kH - 1) * kW + kW / 2;
  CHECK(left.surface[bottom] == Surface::kSand);
  CHECK(left.point_rover[bottom].x() > 0.0 && left.point_rover[bottom].x() < 0.4);
}

TEST(SimRender, RenderedPairShowsTheGeometricDisparities) {
  // GIVEN a flat, well-textured sand plane rendered with noise
  Simulator sim(flat_sim(0.35), nominal_rig());
  std::vector<std::uint8_t> l(hal::kFrameBytes);
  std::vector<std::uint8_t> r(hal::kFrameBytes);
  sim.render_pair(l.data(), r.data());
  RangeImage truth_l;
  RangeImage truth_r;
  sim.render_truth(&truth_l, &truth_r);
  // WHEN each left pixel's true ground point is projected into the right camera, and the
  // rendered right image is searched around that place by correlation (+-3 px, 9x9 window)
  int tested = 0;
  int within_half_px = 0;
  double error_sum_px = 0.0;
  double signed_x_sum_px = 0.0;
  double signed_y_sum_px = 0.0;
  double min_disparity = 1e9;
  double max_disparity = 0.0;
  for (int y = 100; y < kH - 20; y += 9) {
    for (int x = 24; x < kW - 24; x += 9) {
      const std::size_t p = static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x);
      const double range = truth_l.range_m[p];
      if (truth_l.surface[p] != Surface::kSand || !(range > 0.4 && range < 3.0)) {
        continue;
      }
      Eigen::Vector2d expected;
      if (!camera::project(sim.rig().right_model(), truth_l.point_rover[p], &expected)) {
        continue;
      }
      const int ex = static_cast<int>(std::lround(expected.x()));
      const int ey = static_cast<int>(std::lround(expected.y()));
      if (ex < 12 || ex >= kW - 12 || ey < 12 || ey >= kH - 12) {
        continue;
      }
      double best = -2.0;
      int bx = 0;
      int by = 0;
      for (int dy = -3; dy <= 3; ++dy) {
        for (int dx = -3; dx <= 3; ++dx) {
          const double s = ncc(l, x, y, r, ex + dx, ey + dy, 4);
          if (s > best) {
            best = s;
            bx = ex + dx;
            by = ey + dy;
          }
        }
      }
      const double sub_x =
          bx + parabola_peak(ncc(l, x, y, r, bx - 1, by, 4), best, ncc(l, x, y, r, bx + 1, by, 4));
      const double sub_y =
          by + parabola_peak(ncc(l, x, y, r, bx, by - 1, 4), best, ncc(l, x, y, r, bx, by + 1, 4));
      const double e = std::hypot(sub_x - expected.x(), sub_y - expected.y());
      ++tested;
      signed_x_sum_px += sub_x - expected.x();
      signed_y_sum_px += sub_y - expected.y();
      within_half_px += e < 0.5;
      error_sum_px += e;
      min_disparity = std::min(min_disparity, x - expected.x());
      max_disparity = std::max(max_disparity, x - expected.x());
    }
  }
  // THEN the rendered texture sits where the geometry puts it. Correlation on a wide-angle pair
  // has its own scatter (the 9x9 window deforms between the views near the edges and close by:
  // measured mean |error| 0.26 px, 89 % under 0.5 px), but a geometric fault (a pixel-centre
  // convention off by half a pixel, a camera misplaced by a few millimetres) would show as a bias:
  // the mean signed error must stay under 0.1 px (measured -0.03, +0.01 px).
  CHECK(tested > 150);
  CHECK(std::fabs(signed_x_sum_px / tested) < 0.1);
  CHECK(std::fabs(signed_y_sum_px / tested) < 0.1);
  CHECK(error_sum_px / tested < 0.35);
  CHECK(within_half_px >= 0.8 * tested);
  CHECK(min_disparity < 4.0);
  CHECK(max_disparity > 10.0);
}

TEST(SimRender, SameConfigSameImagesAndEachExposureHasItsOwnNoise) {
  SimConfig c;
  c.rover.start = geometry::Pose2{1.0, 2.25, 0.2};
  Simulator a(c, nominal_rig());
  Simulator b(c, nominal_rig());
  std::vector<std::uint8_t> al(hal::kFrameBytes), ar(hal::kFrameBytes);
  std::vector<std::uint8_t> bl(hal::kFrameBytes), br(hal::kFrameBytes);
  a.render_pair(al.data(), ar.data());
  b.render_pair(bl.data(), br.data());
  CHECK(al == bl);
  CHECK(ar == br);
  // A second exposure of the same scene differs by the sensor noise only (sd 1.5 DN: the mean
  // |difference| of two noisy exposures is 2 / sqrt(pi) x 1.5 = 1.7 DN, before quantisation).
  b.render_pair(bl.data(), br.data());
  double diff = 0.0;
  for (std::size_t i = 0; i < bl.size(); ++i) {
    diff += std::fabs(static_cast<double>(al[i]) - bl[i]);
  }
  diff /= static_cast<double>(bl.size());
  CHECK(diff > 1.2 && diff < 2.3);
  LONGS_EQUAL(2, b.frames_rendered());
}

TEST(SimRender, RocksHaveHighContrastAndSandLowContrast) {
  // GIVEN the default pit, the rover 1.2 m in front of a placed 30 cm rock
  SimConfig c;
  c.world.placed_rocks.push_back(Rock{4.2, 2.25, 0.30, 0.18});
  c.world.keep_clear.push_back(KeepClear{4.2, 2.25, 1.5});
  c.world.keep_clear.push_back(KeepClear{3.0, 2.25, 0.8});
  c.rover.start = geometry::Pose2{3.0, 2.25, 0.0};
  Simulator sim(c, nominal_rig());
  std::vector<std::uint8_t> l(hal::kFrameBytes), r(hal::kFrameBytes);
  sim.render_pair(l.data(), r.data());
  RangeImage tl, tr;
  sim.render_truth(&tl, &tr);
  // WHEN pixel statistics are taken over the rock and over sand at similar range
  double s[2] = {0, 0}, ss[2] = {0, 0};
  int n[2] = {0, 0};
  for (std::size_t p = 0; p < tl.surface.size(); ++p) {
    const bool rock = tl.surface[p] == Surface::kRock;
    if ((rock || tl.surface[p] == Surface::kSand) && tl.range_m[p] > 0.8 && tl.range_m[p] < 1.6) {
      s[rock] += l[p];
      ss[rock] += l[p] * static_cast<double>(l[p]);
      ++n[rock];
    }
  }
  CHECK(n[0] > 500 && n[1] > 300);
  const double sd_sand = std::sqrt(ss[0] / n[0] - (s[0] / n[0]) * (s[0] / n[0]));
  const double sd_rock = std::sqrt(ss[1] / n[1] - (s[1] / n[1]) * (s[1] / n[1]));
  // THEN the rock's grey levels spread several times wider than the sand's
  CHECK(sd_rock > 3.0 * sd_sand);
  CHECK(sd_sand > 1.5);  // the sand is not blank either (texture + noise)
}

TEST(SimRender, TiltedRoverSeesTheGroundWhereTheHeightFieldIs) {
  // GIVEN the rover with its left wheels on a wide rock (rolled) in the default pit
  SimConfig c;
  c.world.placed_rocks.push_back(Rock{5.0, 2.45, 0.35, 0.10});
  c.world.keep_clear.push_back(KeepClear{5.0, 2.2, 1.0});
  c.rover.start = geometry::Pose2{5.0, 2.25, 0.0};
  Simulator sim(c, nominal_rig());
  CHECK(sim.rover().true_pose().roll_rad > 0.1);
  RangeImage tl, tr;
  sim.render_truth(&tl, &tr);
  // THEN the rover-frame hit points, moved to the world by the true pose, lie on the surface
  const Eigen::Isometry3d world_from_rover = sim.rover().world_from_rover();
  int checked = 0;
  for (std::size_t p = 0; p < tl.surface.size(); p += 7) {
    if (tl.surface[p] == Surface::kSand || tl.surface[p] == Surface::kRock) {
      const Eigen::Vector3d w = world_from_rover * tl.point_rover[p];
      DOUBLES_EQUAL(sim.world().height_m(w.x(), w.y()), w.z(), 1e-4);
      ++checked;
    }
  }
  CHECK(checked > 3000);
  // AND the camera is not level: the plane of the floor is tilted in the rover frame (points at
  // the left and right image edges at the same row have different rover-frame heights)
  const std::size_t row = 200 * kW;
  CHECK(std::fabs(tl.point_rover[row + 30].z() - tl.point_rover[row + kW - 30].z()) > 0.03);
}

TEST(SimRender, CameraModelsAreTheNominalPair) {
  Simulator sim(flat_sim(0.08), nominal_rig());
  camera::Cahvor nl;
  camera::Cahvor nr;
  camera::nominal_stereo_pair(&nl, &nr);
  CHECK(sim.rig().left_model().c.isApprox(nl.c));
  CHECK(sim.rig().left_model().h.isApprox(nl.h));
  CHECK(sim.rig().right_model().v.isApprox(nr.v));
  CHECK(sim.rig().left_model().r.isApprox(nr.r));
  DOUBLES_EQUAL(config::kStereoBaselineM,
                camera::baseline_m(sim.rig().left_model(), sim.rig().right_model()), 1e-12);
  CHECK(sim.rig().left_model().c.y() > 0.0);  // left camera at +y
}
