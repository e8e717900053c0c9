// bench-peers: the flight components against established libraries on the same data, timed in
// one process so that only the ratio (ours / theirs) is reported, with the answers compared. Each
// peer is built only where its Debian package is installed (CMakeLists.txt); a missing one is
// reported as skipped.
#include <cstdio>
#include <string>

#include "peers.hpp"
#include "tools/common/args.hpp"

namespace {

using namespace rovernav;

constexpr int kDefaultRepeats = 5;  // timed repeats per measurement (the best is kept)
constexpr int kMaxRepeats = 100;    // repeats: more only lengthens the run

void usage(FILE* out) {
  std::fprintf(
      out,
      "usage: bench-peers [--data DIR] [--repeats N]\n"
      "Times the flight components against established libraries on the same data,\n"
      "in this process, best of N repeats (default %d), and checks that both give the\n"
      "same answers:\n"
      "  k-d tree  fsw/registration against nanoflann: a tree over 16,384 points of\n"
      "            the Stanford bunny (bun000.ply), the nearest neighbour of each of\n"
      "            16,384 points of bun045.ply; the distances must be equal.\n"
      "  NCC       fsw/stereo's 7x7 search against OpenCV's cv::matchTemplate\n"
      "            (TM_CCOEFF_NORMED) and cv::minMaxLoc, on one thread: for each textured\n"
      "            left pixel of a grid over the Cones pair, every window of its row in\n"
      "            the disparity range; the best column must be the same and the scores\n"
      "            agree within OpenCV's float rounding.\n"
      "  ICP       fsw/registration's adaptive ICP (default_config()) against PCL's\n"
      "            pcl::IterativeClosestPoint: bun045.ply onto bun000.ply, 16,384 points\n"
      "            each, from the ground truth (bun.conf) less half its motion. PCL's\n"
      "            max correspondence distance and iteration count are set to the\n"
      "            fewest iterations whose error against the ground truth reaches ours\n"
      "            (or the nearest it comes), then both are timed; both errors are\n"
      "            printed beside the times, and PCL at its defaults too.\n"
      "Prints the seconds of each and the ratio ours / theirs (below 1: ours is faster).\n"
      "A peer whose library was missing when bench-peers was configured is skipped,\n"
      "and the program says so.\n"
      "  --data DIR    the folder holding icp/stanford-bunny (with bun.conf) and\n"
      "                stereo/cones (default: the project's tests/data)\n"
      "  --repeats N   timed repeats per measurement, 1..%d\n"
      "Exit status: 0 done, 1 data missing or the answers differ, 2 usage.\n",
      kDefaultRepeats, kMaxRepeats);
}

// A peer whose library was not found when bench-peers was configured.
[[maybe_unused]] void skipped(const char* peer, const char* package) {
  std::printf(
      "%s: skipped, %s was not found when bench-peers was configured (tools/rovernav "
      "bench-peers installs it)\n",
      peer, package);
}

}  // namespace

int main(int argc, char** argv) {
  bench_peers::Options options{ROVERNAV_TEST_DATA_DIR, kDefaultRepeats};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    }
    if (a == "--data" && i + 1 < argc) {
      options.data_dir = argv[++i];
    } else if (a == "--repeats" && i + 1 < argc) {
      if (!tools::parse_int(argv[++i], 1, kMaxRepeats, &options.repeats)) {
        std::fprintf(stderr, "bench-peers: --repeats wants a whole number 1..%d, not '%s'\n",
                     kMaxRepeats, argv[i]);
        usage(stderr);
        return 2;
      }
    } else {
      std::fprintf(stderr, "bench-peers: unknown argument '%s'\n", a.c_str());
      usage(stderr);
      return 2;
    }
  }
  bool agreed = bench_peers::run_kd_tree(options) == bench_peers::Outcome::kAgreed;
#ifdef ROVERNAV_PEER_OPENCV
  agreed = bench_peers::run_ncc(options) == bench_peers::Outcome::kAgreed && agreed;
#else
  skipped("NCC against OpenCV's matchTemplate", "OpenCV (libopencv-dev)");
#endif
#ifdef ROVERNAV_PEER_PCL
  agreed = bench_peers::run_icp(options) == bench_peers::Outcome::kAgreed && agreed;
#else
  skipped("ICP against PCL's IterativeClosestPoint", "PCL (libpcl-dev)");
#endif
  return agreed ? 0 : 1;
}
