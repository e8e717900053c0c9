// CAHVOR geometry: projection and unprojection with distortion, triangulation, the fundamental
// matrix, and the stereo-pair helpers.
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <string>

#include "camera_test_support.hpp"
#include "fsw/camera/cahvor.hpp"
#include "fsw/config/camera_config.hpp"

// CppUTest last: its leak detector redefines new for what follows.
#include <CppUTest/TestHarness.h>

using namespace rovernav::camera;
using rovernav::camera::test::read_text;
using rovernav::camera::test::wide_camera;
using rovernav::camera::test::wide_spec;

namespace {

// A small deterministic generator, so that failures reproduce.
class Lcg {
 public:
  explicit Lcg(std::uint64_t seed) : state_(seed) {}
  double uniform(double lo, double hi) {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state_ >> 11) / 9007199254740992.0;
  }

 private:
  std::uint64_t state_;
};

// A parallel pair of wide cameras, 10 cm apart along the rover's y (left at +y).
void wide_pair(double r1, double r2, Cahvor* left, Cahvor* right) {
  PinholeSpec s = wide_spec();
  s.r1 = r1;
  s.r2 = r2;
  s.centre_m = Eigen::Vector3d(0.2, 0.05, 0.5);
  *left = cahvor_from_pinhole(s);
  s.centre_m = Eigen::Vector3d(0.2, -0.05, 0.5);
  *right = cahvor_from_pinhole(s);
}

Cahvor with_r(Cahvor m, double r0, double r1, double r2) {
  m.r = Eigen::Vector3d(r0, r1, r2);
  return m;
}

}  // namespace

TEST_GROUP(CahvorProjection){};

TEST(CahvorProjection, PinholeModelMapsTheAxisToTheCentre) {
  // GIVEN a distortion-free model from pinhole parameters
  PinholeSpec s = wide_spec();
  s.r1 = 0.0;
  s.r2 = 0.0;
  const Cahvor m = cahvor_from_pinhole(s);
  Eigen::Vector2d px;
  // WHEN points on the axis, to the image right and below are projected THEN the pinhole says so
  CHECK(project(m, s.centre_m + 3.0 * s.axis, &px));
  DOUBLES_EQUAL(s.cx_px, px.x(), 1e-12);
  DOUBLES_EQUAL(s.cy_px, px.y(), 1e-12);
  CHECK(project(m, s.centre_m + 2.0 * s.axis + 0.5 * s.right + 0.25 * s.down, &px));
  DOUBLES_EQUAL(s.cx_px + s.fx_px * 0.25, px.x(), 1e-12);
  DOUBLES_EQUAL(s.cy_px + s.fy_px * 0.125, px.y(), 1e-12);
  // AND a point behind the camera does not project
  CHECK_FALSE(project(m, s.centre_m - 1.0 * s.axis + 0.1 * s.right, &px));
  CHECK_FALSE(project(m, s.centre_m, &px));
}

TEST(CahvorProjection, RoundTripsEveryPixelOfAStronglyDistortedWideCamera) {
  // GIVEN a 120-degree 256 x 243 camera with strong barrel distortion
  const Cahvor m = wide_camera();
  double worst_px = 0.0;
  int count = 0;
  // WHEN every pixel (and a subpixel offset of it) is unprojected and the ray projected back
  for (int row = 0; row < m.height_px; ++row) {
    for (int col = 0; col < m.width_px; ++col) {
      for (double offset : {0.0, 0.37}) {
        const Eigen::Vector2d px(col + offset, row + offset);
        Eigen::Vector3d origin;
        Eigen::Vector3d dir;
        CHECK(unproject(m, px, &origin, &dir));
        DOUBLES_EQUAL(1.0, dir.norm(), 1e-12);
        Eigen::Vector2d back;
        CHECK(project(m, origin + 1.7 * dir, &back));
        worst_px = std::fmax(worst_px, (back - px).norm());
        ++count;
      }
    }
  }
  // THEN the pixel comes back within 1e-6 px everywhere (measured worst: see the report)
  LONGS_EQUAL(2 * 256 * 243, count);
  CHECK_TEXT(worst_px < 1e-6, std::to_string(worst_px).c_str());
}

TEST(CahvorProjection, TheDistortionIsStrongAndBarrelShaped) {
  // GIVEN the wide camera and its distortion-free twin
  const Cahvor m = wide_camera();
  const Cahvor linear = with_r(m, 0.0, 0.0, 0.0);
  Eigen::Vector3d origin;
  Eigen::Vector3d dir;
  Eigen::Vector2d linear_px;
  // WHEN the ray of the left edge pixel is projected by the linear model
  CHECK(unproject(m, Eigen::Vector2d(0.0, 121.0), &origin, &dir));
  CHECK(project(linear, origin + dir, &linear_px));
  // THEN it lands far outside the image (barrel: the real field is wider than 120 degrees)
  CHECK(linear_px.x() < -15.0);
  const double half_angle_deg = std::acos(dir.dot(m.a)) * 180.0 / M_PI;
  CHECK(half_angle_deg > 63.0 && half_angle_deg < 65.0);
  // AND the image centre has no distortion
  CHECK(unproject(m, Eigen::Vector2d(127.5, 121.0), &origin, &dir));
  DOUBLES_EQUAL(1.0, dir.dot(m.a), 1e-15);
}

TEST(CahvorProjection, ProjectionRecoversRaysOfRandomPoints) {
  // GIVEN random points in front of the wide camera WHEN projected and unprojected
  // THEN the ray points at the point
  const Cahvor m = wide_camera();
  Lcg rng(7);
  int seen = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p = m.c + Eigen::Vector3d(rng.uniform(0.1, 5.0), rng.uniform(-6.0, 6.0),
                                                    rng.uniform(-6.0, 6.0));
    Eigen::Vector2d px;
    if (!project(m, p, &px)) {
      continue;
    }
    ++seen;
    Eigen::Vector3d origin;
    Eigen::Vector3d dir;
    CHECK(unproject(m, px, &origin, &dir));
    CHECK((dir - (p - origin).normalized()).norm() < 1e-12);
  }
  CHECK(seen > 1000);
}

TEST(CahvorProjection, PincushionAndOffAxisOAlsoRoundTrip) {
  // GIVEN a pincushion model whose distortion axis O is tilted 3 degrees from A
  Cahvor m = with_r(wide_camera(), 0.01, 0.02, 0.001);
  m.o = Eigen::AngleAxisd(3.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()) * m.a;
  CHECK(validate_cahvor(m) == ParseStatus::kOk);
  // WHEN pixels over the image are unprojected and projected back THEN within 1e-6 px
  for (int row = 0; row < m.height_px; row += 11) {
    for (int col = 0; col < m.width_px; col += 11) {
      const Eigen::Vector2d px(col, row);
      Eigen::Vector3d origin;
      Eigen::Vector3d dir;
      Eigen::Vector2d back;
      CHECK(unproject(m, px, &origin, &dir));
      CHECK(project(m, origin + dir, &back));
      CHECK((back - px).norm() < 1e-6);
    }
  }
}

TEST(CahvorProjection, RefusesRaysPastTheFoldOfTheDistortion) {
  // GIVEN barrel distortion without an r2 term: g(s) = s (1 - 0.05 s^2) folds at s^2 = 1 / 0.15,
  // where the observed tangent peaks at 1.72 (127 px from the centre at f = 73.9 px)
  const Cahvor m = with_r(wide_camera(), 0.0, -0.05, 0.0);
  Eigen::Vector3d origin;
  Eigen::Vector3d dir;
  // WHEN a pixel 100 px from the centre is unprojected THEN it works
  CHECK(unproject(m, Eigen::Vector2d(227.5, 121.0), &origin, &dir));
  // AND one 140 px out has no ray
  CHECK_FALSE(unproject(m, Eigen::Vector2d(267.5, 121.0), &origin, &dir));
  // AND a point at tan 3 (past the fold) does not project
  Eigen::Vector2d px;
  CHECK_FALSE(project(m, m.c + m.a + 3.0 * Eigen::Vector3d(0.0, 0.0, 1.0), &px));
  CHECK(project(m, m.c + m.a + 2.0 * Eigen::Vector3d(0.0, 0.0, 1.0), &px));
}

TEST(CahvorProjection, AKeptFoldLimitGivesThePerCallResults) {
  // GIVEN the model that folds 127 px from the centre and its fold limit, computed once
  const Cahvor m = with_r(wide_camera(), 0.0, -0.05, 0.0);
  const double fold_tau = fold_limit_tau(m);
  CHECK(fold_tau > 0.0);
  // WHEN pixels along a row out to past the fold are unprojected both ways
  for (double x = 128.0; x <= 275.0; x += 3.5) {
    const Eigen::Vector2d px(x, 121.0);
    Eigen::Vector3d o1;
    Eigen::Vector3d d1;
    Eigen::Vector3d o2;
    Eigen::Vector3d d2;
    const bool per_call = unproject(m, px, &o1, &d1);
    // THEN they agree, failures included, to the bit
    CHECK_EQUAL(per_call, unproject(m, fold_tau, px, &o2, &d2));
    if (per_call) {
      CHECK(o1 == o2 && d1 == d2);
    }
  }
  // AND points out to past the fold project the same both ways
  for (double t = 0.0; t <= 3.0; t += 0.125) {
    const Eigen::Vector3d point = m.c + m.a + t * Eigen::Vector3d(0.0, 0.0, 1.0);
    Eigen::Vector2d p1;
    Eigen::Vector2d p2;
    const bool per_call = project(m, point, &p1);
    CHECK_EQUAL(per_call, project(m, fold_tau, point, &p2));
    if (per_call) {
      CHECK(p1 == p2);
    }
  }
}

TEST_GROUP(CahvorTriangulation){};

TEST(CahvorTriangulation, IsExactForNoiselessPixelsOfADistortedTenCentimetrePair) {
  // GIVEN the wide pair with strong distortion, 10 cm apart, and points from 0.4 m to 5 m
  Cahvor left;
  Cahvor right;
  wide_pair(-0.05, 0.003, &left, &right);
  Lcg rng(3);
  int seen = 0;
  double worst_m = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double range_m = rng.uniform(0.4, 5.0);
    const Eigen::Vector3d p =
        left.c + range_m * Eigen::Vector3d(1.0, rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5));
    Eigen::Vector2d lp;
    Eigen::Vector2d rp;
    if (!project(left, p, &lp) || !project(right, p, &rp)) {
      continue;
    }
    ++seen;
    // WHEN both pixels are triangulated
    Eigen::Vector3d q;
    double gap_m = -1.0;
    CHECK(triangulate(left, right, lp, rp, &q, &gap_m));
    // THEN the point comes back and the rays meet
    worst_m = std::fmax(worst_m, (q - p).norm());
    CHECK(gap_m >= 0.0 && gap_m < 1e-9);
  }
  CHECK(seen > 1500);
  CHECK_TEXT(worst_m < 1e-9, std::to_string(worst_m).c_str());
}

TEST(CahvorTriangulation, RayGapMeasuresAVerticalMismatch) {
  // GIVEN a distortion-free parallel pair and a point 2 m ahead on the left axis
  Cahvor left;
  Cahvor right;
  wide_pair(0.0, 0.0, &left, &right);
  const Eigen::Vector3d p = left.c + 2.0 * left.a;
  Eigen::Vector2d lp;
  Eigen::Vector2d rp;
  CHECK(project(left, p, &lp) && project(right, p, &rp));
  // WHEN the right pixel is one row off
  Eigen::Vector3d q;
  double gap_m = 0.0;
  CHECK(triangulate(left, right, lp, rp + Eigen::Vector2d(0.0, 1.0), &q, &gap_m));
  // THEN the gap is that of skew lines offset by one pixel's footprint d = Z / f at the point and
  // the baseline B across: B d / sqrt(B^2 + d^2) (to 0.5 %: the right ray is slightly slanted)
  const double footprint_m = 2.0 / left.h.cross(left.a).norm();
  const double b_m = baseline_m(left, right);
  const double expected_m = b_m * footprint_m / std::hypot(b_m, footprint_m);
  DOUBLES_EQUAL(expected_m, gap_m, 0.005 * expected_m);
  // AND the midpoint is pulled nearer, to the depth Z B^2 / (B^2 + d^2) where the rays are closest
  // (the midpoint method's bias under a vertical mismatch: 7 % here)
  DOUBLES_EQUAL(2.0 * b_m * b_m / (b_m * b_m + footprint_m * footprint_m), (q - left.c).x(),
                0.005 * 2.0);
}

TEST(CahvorTriangulation, NoisyPixelsGiveTheExpectedDepthErrorAndGap) {
  // GIVEN a distortion-free parallel pair (f = 73.9 px, B = 0.1 m), points 0.5 m to 4 m deep and
  // pixels with +-0.5 px of uniform noise
  Cahvor left;
  Cahvor right;
  wide_pair(0.0, 0.0, &left, &right);
  const double f_px = left.h.cross(left.a).norm();
  const double b_m = baseline_m(left, right);
  Lcg rng(11);
  for (int i = 0; i < 500; ++i) {
    const double depth_m = rng.uniform(0.5, 4.0);
    const Eigen::Vector3d p = left.c + Eigen::Vector3d(depth_m, rng.uniform(-0.5, 0.5) * depth_m,
                                                       rng.uniform(-0.5, 0.5) * depth_m);
    Eigen::Vector2d lp;
    Eigen::Vector2d rp;
    CHECK(project(left, p, &lp) && project(right, p, &rp));
    const double row_noise_px = rng.uniform(-0.5, 0.5);
    const Eigen::Vector2d nl(rng.uniform(-0.5, 0.5), row_noise_px);
    const Eigen::Vector2d nr(rng.uniform(-0.5, 0.5), row_noise_px);
    Eigen::Vector3d q;
    double gap_m = 1.0;
    // WHEN the noise moves both pixels along the same row (the rays stay in an epipolar plane)
    CHECK(triangulate(left, right, lp + nl, rp + nr, &q, &gap_m));
    // THEN the rays meet and the depth is f B / (noisy disparity)
    CHECK(gap_m < 1e-12);
    const double noisy_disparity_px = (lp + nl).x() - (rp + nr).x();
    DOUBLES_EQUAL(f_px * b_m / noisy_disparity_px, (q - left.c).x(), 1e-9);  // 1 nm

    // WHEN the rows differ too
    const Eigen::Vector2d lq = lp + nl + Eigen::Vector2d(0.0, rng.uniform(-0.5, 0.5));
    const Eigen::Vector2d rq = rp + nr + Eigen::Vector2d(0.0, rng.uniform(-0.5, 0.5));
    CHECK(triangulate(left, right, lq, rq, &q, &gap_m));
    // THEN the gap is the distance of the skew pinhole rays |w . (u1 x u2)| / |u1 x u2|, and the
    // point the midpoint of the independently solved closest approach
    const Eigen::Vector3d u1 = (left.a + (lq.x() - 127.5) / f_px * Eigen::Vector3d(0.0, -1.0, 0.0) +
                                (lq.y() - 121.0) / f_px * Eigen::Vector3d(0.0, 0.0, -1.0))
                                   .normalized();
    const Eigen::Vector3d u2 =
        (right.a + (rq.x() - 127.5) / f_px * Eigen::Vector3d(0.0, -1.0, 0.0) +
         (rq.y() - 121.0) / f_px * Eigen::Vector3d(0.0, 0.0, -1.0))
            .normalized();
    const Eigen::Vector3d n = u1.cross(u2);
    DOUBLES_EQUAL(std::fabs((left.c - right.c).dot(n)) / n.norm(), gap_m, 1e-12);
    Eigen::Matrix<double, 3, 2> rays;
    rays.col(0) = u1;
    rays.col(1) = -u2;
    const Eigen::Vector2d t =
        (rays.transpose() * rays).inverse() * rays.transpose() * (right.c - left.c);
    const Eigen::Vector3d midpoint = 0.5 * (left.c + t(0) * u1 + right.c + t(1) * u2);
    CHECK((midpoint - q).norm() < 1e-9);
  }
}

TEST(CahvorTriangulation, RefusesParallelAndDivergingRays) {
  // GIVEN a parallel pair
  Cahvor left;
  Cahvor right;
  wide_pair(0.0, 0.0, &left, &right);
  Eigen::Vector3d q;
  double gap_m = 0.0;
  // WHEN the same pixel is matched in both (zero disparity: parallel rays) THEN no point
  CHECK_FALSE(triangulate(left, right, Eigen::Vector2d(100.0, 80.0), Eigen::Vector2d(100.0, 80.0),
                          &q, &gap_m));
  // AND a negative disparity (rays meeting behind the cameras) gives no point
  CHECK_FALSE(triangulate(left, right, Eigen::Vector2d(100.0, 80.0), Eigen::Vector2d(105.0, 80.0),
                          &q, &gap_m));
  // AND a positive one does
  CHECK(triangulate(left, right, Eigen::Vector2d(105.0, 80.0), Eigen::Vector2d(100.0, 80.0), &q,
                    &gap_m));
}

TEST(CahvorTriangulation, MotorcycleDepthIsMiddleburysFormula) {
  // GIVEN the real Motorcycle models and calib.txt's depth Z = f B / (d + doffs)
  const std::string dir = ROVERNAV_TEST_DATA_DIR "/stereo/motorcycle/";
  Cahvor left;
  Cahvor right;
  std::uint32_t line = 0;
  const std::string lt = read_text(dir + "left.cahvor");
  const std::string rt = read_text(dir + "right.cahvor");
  CHECK(parse_cahvor(lt.data(), lt.size(), &left, &line) == ParseStatus::kOk);
  CHECK(parse_cahvor(rt.data(), rt.size(), &right, &line) == ParseStatus::kOk);
  for (double disparity_px : {7.2, 30.0, 59.9}) {
    // WHEN a match at (400, 200) with that disparity is triangulated
    Eigen::Vector3d q;
    double gap_m = 1.0;
    CHECK(triangulate(left, right, Eigen::Vector2d(400.0, 200.0),
                      Eigen::Vector2d(400.0 - disparity_px, 200.0), &q, &gap_m));
    // THEN its depth is Middlebury's and the rays meet
    const double z_m = 994.978 * 0.193001 / (disparity_px + 31.086);
    DOUBLES_EQUAL(z_m, q.z(), 1e-12);
    DOUBLES_EQUAL((400.0 - 311.193) * z_m / 994.978, q.x(), 1e-12);
    CHECK(gap_m < 1e-12);
  }
}

TEST_GROUP(StereoPair){};

TEST(StereoPair, TheNominalPairIsValidAndPassesItsSelfCheck) {
  // GIVEN the rover's nominal pair from the configuration
  Cahvor left;
  Cahvor right;
  nominal_stereo_pair(&left, &right);
  // THEN it is a valid 10 cm pair of flight-sized images, left camera at +y
  CHECK(stereo_pair_valid(left, right));
  DOUBLES_EQUAL(rovernav::config::kStereoBaselineM, baseline_m(left, right), 1e-15);
  CHECK(left.c.y() > right.c.y());
  LONGS_EQUAL(rovernav::config::kFlightImageWidthPx, left.width_px);
  LONGS_EQUAL(rovernav::config::kFlightImageHeightPx, left.height_px);
  // AND a ground point straight ahead, nearer than where the axes meet the ground (0.87 m ahead
  // of the cameras), is seen below the image centre in both
  Eigen::Vector2d lp;
  Eigen::Vector2d rp;
  CHECK(project(left, Eigen::Vector3d(0.8, 0.0, 0.0), &lp));
  CHECK(project(right, Eigen::Vector3d(0.8, 0.0, 0.0), &rp));
  CHECK(in_image(left, lp) && in_image(right, rp));
  CHECK(lp.y() > 121.0 && rp.y() > 121.0);
  CHECK(lp.x() > rp.x());  // positive disparity
  CHECK(self_check(left, right));
}

TEST(StereoPair, InvalidPairsAreRefused) {
  Cahvor left;
  Cahvor right;
  nominal_stereo_pair(&left, &right);
  // GIVEN pairs broken one way each THEN neither validity nor the self-check accepts them
  Cahvor same_centre = right;
  same_centre.c = left.c;
  CHECK_FALSE(stereo_pair_valid(left, same_centre));
  CHECK_FALSE(self_check(left, same_centre));
  Cahvor other_size = right;
  other_size.width_px = 320;
  CHECK_FALSE(stereo_pair_valid(left, other_size));
  Cahvor long_axis = right;
  long_axis.a *= 1.01;
  CHECK(validate_cahvor(long_axis) == ParseStatus::kInconsistent);
  CHECK_FALSE(self_check(left, long_axis));
  Cahvor empty = right;
  empty.height_px = 0;
  CHECK(validate_cahvor(empty) == ParseStatus::kBadDimensions);
}
