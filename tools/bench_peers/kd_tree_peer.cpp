// The flight k-d tree (fsw/registration) against nanoflann on the Stanford bunny: a tree over
// bun000.ply, the nearest neighbour of each point of bun045.ply, the distances compared.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nanoflann.hpp>

#include "fsw/config/registration_config.hpp"
#include "fsw/registration/kd_tree.hpp"
#include "peers.hpp"
#include "tools/common/point_cloud_io.hpp"

namespace rovernav::bench_peers {

namespace {

// nanoflann's dataset adaptor over the same points.
struct NanoCloud {
  const std::vector<Eigen::Vector3f>* points;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using NanoTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, NanoCloud>,
                                                     NanoCloud, 3, std::uint32_t>;

}  // namespace

Outcome run_kd_tree(const Options& options) {
  constexpr std::size_t kPoints = config::kRegistrationCapacityPoints;
  tools::PointCloud target;
  tools::PointCloud source;
  std::string error;
  const std::string dir = options.data_dir + "/icp/stanford-bunny/";
  if (!tools::read_point_cloud(dir + "bun000.ply", &target, &error) ||
      !tools::read_point_cloud(dir + "bun045.ply", &source, &error)) {
    std::fprintf(stderr, "bench-peers: %s\n", error.c_str());
    return Outcome::kFailed;
  }
  target = tools::subsample_evenly(target, kPoints);
  source = tools::subsample_evenly(source, kPoints);

  static registration::StaticKdTree<kPoints> ours;  // static: too big for the stack
  NanoCloud nano_cloud{&target.points};
  std::unique_ptr<NanoTree> theirs;
  const int repeats = options.repeats;
  const double build_ours_s = best_seconds(repeats, [&] { (void)ours.build(target); });
  const double build_theirs_s = best_seconds(repeats, [&] {
    theirs = std::make_unique<NanoTree>(3, nano_cloud,
                                        nanoflann::KDTreeSingleIndexAdaptorParams(
                                            static_cast<unsigned>(config::kKdTreeLeafPoints)));
    theirs->buildIndex();
  });
  std::vector<float> d_ours(source.size());
  std::vector<float> d_theirs(source.size());
  constexpr float kFarM = 1e3F;  // m: a search bound far beyond the bunny (0.2 m across)
  const double query_ours_s = best_seconds(repeats, [&] {
    for (std::size_t i = 0; i < source.size(); ++i) {
      registration::Neighbour n{};
      d_ours[i] = ours.nearest(target, source.points[i], kFarM, &n) ? n.squared_distance_m2 : -1.0F;
    }
  });
  const double query_theirs_s = best_seconds(repeats, [&] {
    for (std::size_t i = 0; i < source.size(); ++i) {
      std::uint32_t index = 0;
      float d2 = 0.0F;
      nanoflann::KNNResultSet<float, std::uint32_t> result(1);
      result.init(&index, &d2);
      theirs->findNeighbors(result, source.points[i].data(), nanoflann::SearchParams());
      d_theirs[i] = d2;
    }
  });
  // m^2: far below the bunny's squared point spacing (about 1e-6), so a difference is another
  // neighbour, not rounding.
  constexpr float kSameDistanceM2 = 1e-9F;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < source.size(); ++i) {
    differ += std::fabs(d_ours[i] - d_theirs[i]) > kSameDistanceM2 ? 1U : 0U;
  }
  std::printf("k-d tree, %zu target points, %zu queries, best of %d (seconds, ours / theirs):\n",
              target.size(), source.size(), repeats);
  std::printf("  build    ours %.6f  nanoflann %.6f  ratio %.2f\n", build_ours_s, build_theirs_s,
              build_ours_s / build_theirs_s);
  std::printf("  queries  ours %.6f  nanoflann %.6f  ratio %.2f\n", query_ours_s, query_theirs_s,
              query_ours_s / query_theirs_s);
  std::printf("  nearest distances that differ: %zu of %zu\n", differ, source.size());
  return differ == 0 ? Outcome::kAgreed : Outcome::kFailed;
}

}  // namespace rovernav::bench_peers
