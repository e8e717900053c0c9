// bench-peers: the flight components against established libraries on the same data, timed in
// one process so that only the ratio (ours / theirs) is reported. Today: the k-d tree
// (fsw/registration) against nanoflann on the Stanford bunny, build and nearest-neighbour
// queries, with the answers compared point for point.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <nanoflann.hpp>

#include "fsw/config/registration_config.hpp"
#include "fsw/registration/kd_tree.hpp"
#include "tools/common/point_cloud_io.hpp"

namespace {

using namespace rovernav;
using Clock = std::chrono::steady_clock;

void usage(FILE* out) {
  std::fprintf(out,
               "usage: bench-peers [--data DIR] [--repeats N]\n"
               "Times the flight k-d tree (fsw/registration) against nanoflann on the same\n"
               "points: a tree over 16,384 points of the Stanford bunny (bun000.ply) and the\n"
               "nearest neighbour of each of 16,384 points of bun045.ply, best of N repeats\n"
               "(default 5), and checks both find the same distances. Prints the seconds of\n"
               "each and the ratio ours / theirs (below 1: ours is faster).\n"
               "  --data DIR    the folder holding icp/stanford-bunny (default: the project's\n"
               "                tests/data)\n"
               "Exit status: 0 done, 1 data missing or the answers differ, 2 usage.\n");
}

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

template <class Fn>
double best_seconds(int repeats, Fn fn) {
  double best = 1e30;
  for (int r = 0; r < repeats; ++r) {
    const Clock::time_point t0 = Clock::now();
    fn();
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    best = s < best ? s : best;
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = ROVERNAV_TEST_DATA_DIR;
  int repeats = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    }
    if (a == "--data" && i + 1 < argc) {
      data = argv[++i];
    } else if (a == "--repeats" && i + 1 < argc) {
      repeats = std::atoi(argv[++i]);
      if (repeats < 1 || repeats > 100) {
        std::fprintf(stderr, "bench-peers: --repeats wants 1..100\n");
        return 2;
      }
    } else {
      std::fprintf(stderr, "bench-peers: unknown argument '%s'\n", a.c_str());
      usage(stderr);
      return 2;
    }
  }
  constexpr std::size_t kPoints = config::kRegistrationCapacityPoints;
  tools::PointCloud target;
  tools::PointCloud source;
  std::string error;
  if (!tools::read_point_cloud(data + "/icp/stanford-bunny/bun000.ply", &target, &error) ||
      !tools::read_point_cloud(data + "/icp/stanford-bunny/bun045.ply", &source, &error)) {
    std::fprintf(stderr, "bench-peers: %s\n", error.c_str());
    return 1;
  }
  target = tools::subsample_evenly(target, kPoints);
  source = tools::subsample_evenly(source, kPoints);

  static registration::StaticKdTree<kPoints> ours;
  NanoCloud nano_cloud{&target.points};
  std::unique_ptr<NanoTree> theirs;
  const double build_ours_s = best_seconds(repeats, [&] { (void)ours.build(target); });
  const double build_theirs_s = best_seconds(repeats, [&] {
    theirs = std::make_unique<NanoTree>(3, nano_cloud,
                                        nanoflann::KDTreeSingleIndexAdaptorParams(
                                            static_cast<unsigned>(config::kKdTreeLeafPoints)));
    theirs->buildIndex();
  });
  std::vector<float> d_ours(source.size());
  std::vector<float> d_theirs(source.size());
  const float kFar = 1e3F;
  const double query_ours_s = best_seconds(repeats, [&] {
    for (std::size_t i = 0; i < source.size(); ++i) {
      registration::Neighbour n{};
      d_ours[i] = ours.nearest(target, source.points[i], kFar, &n) ? n.squared_distance_m2 : -1.0F;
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
  std::size_t differ = 0;
  for (std::size_t i = 0; i < source.size(); ++i) {
    differ += std::fabs(d_ours[i] - d_theirs[i]) > 1e-9F ? 1U : 0U;
  }
  std::printf("k-d tree, %zu target points, %zu queries, best of %d (seconds, ours / theirs):\n",
              target.size(), source.size(), repeats);
  std::printf("  build    ours %.6f  nanoflann %.6f  ratio %.2f\n", build_ours_s, build_theirs_s,
              build_ours_s / build_theirs_s);
  std::printf("  queries  ours %.6f  nanoflann %.6f  ratio %.2f\n", query_ours_s, query_theirs_s,
              query_ours_s / query_theirs_s);
  std::printf("  nearest distances that differ: %zu of %zu\n", differ, source.size());
  return differ == 0 ? 0 : 1;
}
