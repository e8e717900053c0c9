// PCL's ICP for bench-peers (pcl_icp.hpp). The project's Eigen restrictions are for flight code:
// PCL's templates allocate (dynamic matrices in its SVD step), so they are lifted here, in this
// translation unit only, before any Eigen header.
#undef EIGEN_NO_MALLOC
// (EIGEN_MPL2_ONLY stays: PCL needs none of Eigen's LGPL parts.)

#include "pcl_icp.hpp"

// GCC 12 reports Eigen's umeyama() (PCL's SVD step), inlined here, as reading a 3-vector as a
// 4-float packet (-Warray-bounds) on a vectorised path that a 3-element block never takes;
// system-header status does not cover such middle-end warnings, so it is silenced for these
// headers alone.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
#include <pcl/pcl_config.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>
#pragma GCC diagnostic pop

#include <cmath>
#include <limits>

namespace rovernav::bench_peers {

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

// PCL's ICP, with the iterations it ran readable.
class CountingIcp final : public pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> {
 public:
  int iterations() const { return nr_iterations_; }
};

Cloud::Ptr to_pcl(const std::vector<Eigen::Vector3f>& points) {
  Cloud::Ptr cloud(new Cloud);
  cloud->reserve(points.size());
  for (const Eigen::Vector3f& p : points) {
    cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  return cloud;
}

using Tree = pcl::search::KdTree<pcl::PointXYZ>;

// An ICP over the clouds, with the target's tree built here once: left to itself, align() builds
// it twice (Registration::initCompute() and again in the correspondence estimation).
void prepare(CountingIcp* icp, const Cloud::Ptr& source, const Cloud::Ptr& target) {
  Tree::Ptr tree(new Tree);
  tree->setInputCloud(target);
  icp->setInputSource(source);
  icp->setInputTarget(target);
  icp->setSearchMethodTarget(tree, true);
}

void configure(CountingIcp* icp, int max_iterations, double max_correspondence_m) {
  icp->setMaximumIterations(max_iterations);
  // m: PCL's default bound (Registration's constructor) is the root of the largest double.
  const double unbounded_m = std::sqrt(std::numeric_limits<double>::max());
  icp->setMaxCorrespondenceDistance(max_correspondence_m > 0.0 ? max_correspondence_m
                                                               : unbounded_m);
}

}  // namespace

struct PclIcp::Impl {
  Cloud::Ptr source;
  Cloud::Ptr target;
  CountingIcp stepper;  // target set once, for step()
  Cloud aligned;
};

PclIcp::PclIcp(const std::vector<Eigen::Vector3f>& source,
               const std::vector<Eigen::Vector3f>& target)
    : impl_(new Impl) {
  impl_->source = to_pcl(source);
  impl_->target = to_pcl(target);
  prepare(&impl_->stepper, impl_->source, impl_->target);
}

PclIcp::~PclIcp() = default;

PclIcpRun PclIcp::align(const Eigen::Matrix4d& initial, const PclIcpSettings& settings) {
  CountingIcp icp;
  prepare(&icp, impl_->source, impl_->target);
  configure(&icp, settings.max_iterations, settings.max_correspondence_m);
  icp.align(impl_->aligned, initial.cast<float>());
  return PclIcpRun{icp.getFinalTransformation().cast<double>(), icp.iterations()};
}

Eigen::Matrix4d PclIcp::step(const Eigen::Matrix4d& from, double max_correspondence_m) {
  CountingIcp& icp = impl_->stepper;
  configure(&icp, 1, max_correspondence_m);
  icp.align(impl_->aligned, from.cast<float>());
  return icp.getFinalTransformation().cast<double>();
}

const char* PclIcp::version() {
  return PCL_VERSION_PRETTY;
}

}  // namespace rovernav::bench_peers
