#pragma once
// Synthetic range maps for registration tests: one terrain (undulating sand with rocks) seen
// from two rover poses. Each map samples the ground on the rover's own polar grid, as a stereo
// range map does (rows spaced evenly in image rows: range steps grow with range), so the two maps
// never share sample points; points carry stereo-like noise that grows with the square of range.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Geometry>

namespace rovernav::test {

//! A rock: a smooth bump of `height_m` and radius `radius_m` centred at (x_m, y_m).
struct Rock {
  double x_m;
  double y_m;
  double radius_m;
  double height_m;
};

//! The pit floor: gentle undulation plus rocks; heights in metres, world frame.
class Terrain {
 public:
  //! `rocks` rocks spread over x in [-1, 5] m, y in [-3, 3] m.
  Terrain(std::uint32_t seed, int rocks) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> x(-1.0, 5.0);
    std::uniform_real_distribution<double> y(-3.0, 3.0);
    std::uniform_real_distribution<double> r(0.06, 0.25);
    std::uniform_real_distribution<double> h(0.03, 0.18);
    for (int i = 0; i < rocks; ++i) {
      rocks_.push_back(Rock{x(rng), y(rng), r(rng), h(rng)});
    }
  }
  double height_m(double x_m, double y_m) const {
    double z = 0.04 * std::sin(1.3 * x_m + 0.4) * std::cos(0.9 * y_m) + 0.015 * x_m;
    for (const Rock& rock : rocks_) {
      const double d2 =
          ((x_m - rock.x_m) * (x_m - rock.x_m) + (y_m - rock.y_m) * (y_m - rock.y_m)) /
          (rock.radius_m * rock.radius_m);
      if (d2 < 9.0) {
        z += rock.height_m * std::exp(-d2);
      }
    }
    return z;
  }

 private:
  std::vector<Rock> rocks_;
};

//! A planar rover pose in the world (x forward of the world, heading CCW).
struct RoverPose {
  double x_m;
  double y_m;
  double theta_rad;
};

//! The rover frame in the world: level, origin on the ground under the rover.
inline Eigen::Isometry3d rover_in_world(const Terrain& terrain, const RoverPose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(pose.theta_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.x_m, pose.y_m, terrain.height_m(pose.x_m, pose.y_m));
  return t;
}

//! A range map from `pose`, in the rover frame: `rows` ranges from 0.6 m to 3.5 m (evenly in
//! inverse range, like image rows), `columns` azimuths over a 60-degree field of view, plus
//! noise of `noise_at_1m_m` x range^2 per axis.
inline std::vector<Eigen::Vector3f> range_map(const Terrain& terrain, const RoverPose& pose,
                                              int rows, int columns, double noise_at_1m_m,
                                              std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Eigen::Isometry3d rover = rover_in_world(terrain, pose);
  const Eigen::Isometry3d world_to_rover = rover.inverse();
  const double near_inv = 1.0 / 0.6;
  const double far_inv = 1.0 / 3.5;
  const double half_fov_rad = 30.0 * 3.14159265358979323846 / 180.0;
  std::vector<Eigen::Vector3f> points;
  for (int row = 0; row < rows; ++row) {
    const double range_m = 1.0 / (near_inv + (far_inv - near_inv) * (row + 0.5) / rows);
    for (int column = 0; column < columns; ++column) {
      const double azimuth_rad = -half_fov_rad + 2.0 * half_fov_rad * (column + 0.5) / columns;
      const Eigen::Vector3d ground_in_rover(range_m * std::cos(azimuth_rad),
                                            range_m * std::sin(azimuth_rad), 0.0);
      Eigen::Vector3d world = rover * ground_in_rover;
      world.z() = terrain.height_m(world.x(), world.y());
      const double sigma_m = noise_at_1m_m * range_m * range_m;
      const Eigen::Vector3d jitter(noise(rng), noise(rng), noise(rng));
      points.push_back((world_to_rover * world + sigma_m * jitter).cast<float>());
    }
  }
  return points;
}

}  // namespace rovernav::test
