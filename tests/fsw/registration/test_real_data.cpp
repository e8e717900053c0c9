// Registration of real scans with ground truth: the Stanford bunny (bun045 onto bun000, the
// scanner's own registration in bun.conf) and PCL's bunny test pair (bun0 onto bun4).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <Eigen/Geometry>

#include "fsw/registration/icp.hpp"
#include "tools/common/point_cloud_io.hpp"

// CppUTest last: its leak-detector macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using registration::Result;
using registration::Status;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;

registration::StaticIcp<config::kRegistrationCapacityPoints> icp;

tools::PointCloud load(const std::string& relative, std::size_t max_points) {
  tools::PointCloud cloud;
  std::string error;
  const std::string path = std::string(ROVERNAV_TEST_DATA_DIR) + "/icp/" + relative;
  if (!tools::read_point_cloud(path, &cloud, &error)) {
    FAIL(error.c_str());
  }
  return tools::subsample_evenly(cloud, max_points);
}

// The scan's pose in the Stanford bunny's bun.conf.
Eigen::Isometry3d bunny_pose(const std::string& file) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::string error;
  if (!tools::read_stanford_pose(
          std::string(ROVERNAV_TEST_DATA_DIR) + "/icp/stanford-bunny/bun.conf", file, &pose,
          &error)) {
    FAIL(error.c_str());
  }
  return pose;
}

double rotation_error_deg(const Result& result, const Eigen::Isometry3d& truth) {
  return kDegPerRad *
         registration::rotation_angle_rad(result.rotation * truth.linear().transpose());
}

double translation_error_m(const Result& result, const Eigen::Isometry3d& truth) {
  return (result.translation - truth.translation()).norm();
}

void report(const char* name, const Result& r, const Eigen::Isometry3d& truth) {
  std::printf(
      "\n  %s: status %d, %u iterations, converged %d, matched %.3f, mu %.6f m, sigma %.6f m, "
      "D %.6f m, cases %u/%u/%u/%u, rotation error %.4f deg, translation error %.6f m\n",
      name, static_cast<int>(r.status), r.iterations, r.converged ? 1 : 0, r.matched_fraction,
      r.mu_m, r.sigma_m, r.resolution_m, r.case_iterations[0], r.case_iterations[1],
      r.case_iterations[2], r.case_iterations[3], rotation_error_deg(r, truth),
      translation_error_m(r, truth));
}

// The navigation sequencer's defaults; only the iteration bound is raised for the bunny's slow
// tail (its 17-degree initial error is within the default correction bounds).
registration::Config bunny_config() {
  registration::Config config = registration::default_config();
  config.max_iterations = 100;
  return config;
}

// The scanner's registration of the Stanford scans: the true motion of the PCL pair, which is
// voxel-downsampled from bun000 (bun0) and bun045 (bun4) in the same frames.
Eigen::Isometry3d scanner_bun0_to_bun4() {
  return bunny_pose("bun045.ply").inverse() * bunny_pose("bun000.ply");
}

Eigen::Isometry3d pcl_ground_truth() {
  Eigen::Matrix4d m;
  std::ifstream in(std::string(ROVERNAV_TEST_DATA_DIR) + "/icp/pcl-bunny/ground_truth.txt");
  std::string comment;
  std::getline(in, comment);
  for (int i = 0; i < 16; ++i) {
    in >> m(i / 4, i % 4);
  }
  CHECK_TRUE(static_cast<bool>(in));
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.linear() = m.topLeftCorner<3, 3>();
  truth.translation() = m.topRightCorner<3, 1>();
  return truth;
}

// Mean distance from each point of `a` to its nearest point of `b`.
double mean_distance_m(const tools::PointCloud& a, const tools::PointCloud& b) {
  static registration::StaticKdTree<65000> tree;
  CHECK_TRUE(tree.build(b));
  double sum_m = 0.0;
  for (const Eigen::Vector3f& p : a.points) {
    registration::Neighbour n{};
    CHECK_TRUE(tree.nearest(b, p, 1.0F, &n));
    sum_m += std::sqrt(static_cast<double>(n.squared_distance_m2));
  }
  return sum_m / static_cast<double>(a.size());
}

}  // namespace

TEST_GROUP(StanfordBunny){};

TEST(StanfordBunny, Bun045OntoBun000FromHalfTheGroundTruth) {
  // GIVEN both scans subsampled evenly (the target to the capacity, the source to a quarter of it
  // to keep the debug-build test short: the full source lands within 0.01 deg of this) and the
  // scanner's registration
  const tools::PointCloud source =
      load("stanford-bunny/bun045.ply", config::kRegistrationCapacityPoints / 4U);
  const tools::PointCloud target =
      load("stanford-bunny/bun000.ply", config::kRegistrationCapacityPoints);
  const Eigen::Isometry3d truth = bunny_pose("bun000.ply").inverse() * bunny_pose("bun045.ply");
  CHECK_TRUE(icp.configure(bunny_config()));
  // WHEN registered from the ground truth with half of its rotation and translation removed
  const Result result = icp.register_maps(source, target, tools::half_of(truth));
  report("bun045 -> bun000", result, truth);
  // THEN it lands within 0.3 deg and 1 mm of the scanner's registration
  CHECK_TRUE(result.status == Status::kOk);
  CHECK_TRUE(result.converged);
  CHECK_TRUE(rotation_error_deg(result, truth) <= 0.3);
  CHECK_TRUE(translation_error_m(result, truth) <= 1.0e-3);
  // AND Zhang's xi (the histogram valley) cut the first, really bad, iteration
  CHECK_TRUE(result.case_iterations[static_cast<int>(registration::ThresholdCase::kReallyBad)] >=
             1U);
}

TEST_GROUP(PclBunny){};

TEST(PclBunny, GroundTruthIsNominalAndScannerRegistrationIsTheTruth) {
  // GIVEN PCL's pair and the Stanford scans
  const tools::PointCloud bun0 = load("pcl-bunny/bun0.pcd", 1000);
  const tools::PointCloud bun4 = load("pcl-bunny/bun4.pcd", 1000);
  const tools::PointCloud bun000 = load("stanford-bunny/bun000.ply", 65000);
  const tools::PointCloud bun045 = load("stanford-bunny/bun045.ply", 65000);
  // THEN bun0 lies on bun000 and bun4 on bun045 (within a millimetre on average): the PCL pair
  // is the Stanford pair downsampled, in the same frames, and bun.conf gives its motion
  CHECK_TRUE(mean_distance_m(bun0, bun000) < 1.0e-3);
  CHECK_TRUE(mean_distance_m(bun4, bun045) < 1.0e-3);
  CHECK_TRUE(mean_distance_m(bun4, bun000) > 1.0e-2);
  // AND PCL's ground truth (exactly 0.6 rad about y) is 0.78 deg from that registration
  const Eigen::Isometry3d pcl = pcl_ground_truth();
  DOUBLES_EQUAL(0.6, Eigen::AngleAxisd(pcl.linear()).angle(), 1.0e-5);
  const double apart_deg =
      kDegPerRad *
      registration::rotation_angle_rad(pcl.linear() * scanner_bun0_to_bun4().linear().transpose());
  DOUBLES_EQUAL(0.775, apart_deg, 0.01);
}

TEST(PclBunny, Bun0OntoBun4FromHalfTheGroundTruth) {
  // GIVEN PCL's test pair (397 and 361 points) and its 34.4-degree ground truth
  const tools::PointCloud source = load("pcl-bunny/bun0.pcd", config::kRegistrationCapacityPoints);
  const tools::PointCloud target = load("pcl-bunny/bun4.pcd", config::kRegistrationCapacityPoints);
  const Eigen::Isometry3d truth = pcl_ground_truth();
  const Eigen::Isometry3d scanner = scanner_bun0_to_bun4();
  CHECK_TRUE(icp.configure(bunny_config()));
  // WHEN registered from half of PCL's ground truth
  const Result result = icp.register_maps(source, target, tools::half_of(truth));
  report("bun0 -> bun4 against PCL's ground truth", result, truth);
  report("bun0 -> bun4 against the scanner's registration", result, scanner);
  // THEN the rotation is within 1 deg of the true motion (the scanner's registration), and
  // within 1.2 deg of PCL's nominal ground truth, which is itself 0.78 deg from the true motion
  CHECK_TRUE(result.status == Status::kOk);
  CHECK_TRUE(result.converged);
  CHECK_TRUE(rotation_error_deg(result, scanner) <= 1.0);
  CHECK_TRUE(rotation_error_deg(result, truth) <= 1.2);
}
