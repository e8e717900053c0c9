// Instructions of range-map registration (paper section 2.2) at 1,000 and 12,000 points: the k-d
// tree build alone, the target preparation (tree, data resolution, tangent planes), the ICP, and
// its worst case, a run that never converges and takes all of its iterations.
// Two synthetic range maps of one rocky terrain (tests/fsw/registration/synthetic_terrain.hpp),
// the rover having driven 20 cm and turned 10 degrees, registered from half of that motion.
#include <cmath>
#include <cstdio>
#include <vector>

#include "fsw/registration/icp.hpp"
#include "fsw/registration/point_cloud.hpp"
#include "instr_section.hpp"
#include "synthetic_terrain.hpp"

namespace {

using namespace rovernav;

registration::StaticIcp<config::kRegistrationCapacityPoints> icp;
registration::StaticKdTree<config::kRegistrationCapacityPoints> tree;

struct Size {
  int rows;
  int columns;
  const char* build_name;
  const char* target_name;
  const char* icp_name;
  const char* bound_name;
};

}  // namespace

int main() {
  const Size sizes[] = {
      {25, 40, "registration: k-d tree build, 1000 pts", "registration: set_target, 1000 pts",
       "registration: ICP, 1000 pts", "registration: ICP to its bound, 1000 pts"},
      {100, 120, "registration: k-d tree build, 12000 pts", "registration: set_target, 12000 pts",
       "registration: ICP, 12000 pts", "registration: ICP to its bound, 12000 pts"},
  };
  const test::Terrain terrain(42, 400);
  const test::RoverPose previous{0.3, -0.2, 0.4};
  const double dtheta_rad = 10.0 * 3.14159265358979323846 / 180.0;
  const test::RoverPose current{previous.x_m + 0.2 * std::cos(previous.theta_rad),
                                previous.y_m + 0.2 * std::sin(previous.theta_rad),
                                previous.theta_rad + dtheta_rad};
  const Eigen::Isometry3d truth =
      test::rover_in_world(terrain, previous).inverse() * test::rover_in_world(terrain, current);
  const Eigen::AngleAxisd rotation(truth.linear());
  Eigen::Isometry3d initial = Eigen::Isometry3d::Identity();
  initial.linear() = Eigen::AngleAxisd(0.5 * rotation.angle(), rotation.axis()).toRotationMatrix();
  initial.translation() = 0.5 * truth.translation();
  if (!icp.configure(registration::default_config())) {
    return 1;
  }
  for (const Size& size : sizes) {
    const std::vector<Eigen::Vector3f> target_points =
        test::range_map(terrain, previous, size.rows, size.columns, 0.002, 1);
    const std::vector<Eigen::Vector3f> source_points =
        test::range_map(terrain, current, size.rows, size.columns, 0.002, 2);
    const registration::PointArrayView target(target_points.data(), target_points.size());
    const registration::PointArrayView source(source_points.data(), source_points.size());
    bool built = false;
    {
      bench::InstrSection section(size.build_name);
      built = tree.build(target);
    }
    registration::Status prepared = registration::Status::kBadInput;
    {
      bench::InstrSection section(size.target_name);
      prepared = icp.set_target(target);
    }
    registration::Result r{};
    {
      bench::InstrSection section(size.icp_name);
      r = icp.register_source(source, target, initial);
    }
    // The worst case of these maps: convergence bounds no step of the series meets, so ICP takes
    // all its iterations.
    registration::Config never = registration::default_config();
    never.convergence_translation_m = 1.0e-300;
    never.convergence_rotation_rad = 1.0e-300;
    registration::Result bound{};
    if (!icp.configure(never)) {
      return 1;
    }
    {
      bench::InstrSection section(size.bound_name);
      bound = icp.register_source(source, target, initial);
    }
    // configure() keeps the target; the defaults go back for the next size.
    if (!icp.configure(registration::default_config()) || !built ||
        prepared != registration::Status::kOk || bound.status != registration::Status::kOk) {
      return 1;
    }
    std::printf(
        "%zu points: status %d, %u iterations (%u extrapolated; to the bound %u), matched %.2f, "
        "error dx %.4f m dy %.4f m dtheta %.3f deg\n",
        target_points.size(), static_cast<int>(r.status), r.iterations, r.extrapolations,
        bound.iterations, r.matched_fraction, r.dx_m - truth.translation().x(),
        r.dy_m - truth.translation().y(),
        (r.dtheta_rad - dtheta_rad) * 180.0 / 3.14159265358979323846);
  }
  return 0;
}
