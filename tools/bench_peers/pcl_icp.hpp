#pragma once
// PCL's IterativeClosestPoint behind a plain interface, so that PCL's headers (slow to compile,
// and built without the project's Eigen restrictions) stay in pcl_icp.cpp alone.
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace rovernav::bench_peers {

//! What bench-peers sets of PCL's ICP; the rest keeps PCL's defaults (no convergence thresholds:
//! it runs max_iterations unless it runs out of correspondences).
struct PclIcpSettings {
  int max_iterations;           //!< setMaximumIterations()
  double max_correspondence_m;  //!< setMaxCorrespondenceDistance(); 0: PCL's default (none)
};

//! What one alignment gave.
struct PclIcpRun {
  Eigen::Matrix4d transform;  //!< getFinalTransformation(): transform * source ~ target
  int iterations;             //!< iterations run
};

//! pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> over copies of two clouds.
class PclIcp {
 public:
  PclIcp(const std::vector<Eigen::Vector3f>& source, const std::vector<Eigen::Vector3f>& target);
  ~PclIcp();
  PclIcp(const PclIcp&) = delete;
  PclIcp& operator=(const PclIcp&) = delete;

  //! A whole registration from `initial`, as a user would run one: a new ICP object, its
  //! target's k-d tree built (once), then align().
  PclIcpRun align(const Eigen::Matrix4d& initial, const PclIcpSettings& settings);

  //! One ICP iteration from `from` on a kept object (its target tree built once): ICP keeps no
  //! state between iterations but the transform, so n steps are an n-iteration run, up to float
  //! rounding. For finding a setting, not for timing.
  Eigen::Matrix4d step(const Eigen::Matrix4d& from, double max_correspondence_m);

  //! PCL's version ("1.13.0").
  static const char* version();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rovernav::bench_peers
