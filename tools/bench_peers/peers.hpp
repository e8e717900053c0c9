#pragma once
// bench-peers: what each peer comparison gets and returns, and the one timing rule they share
// (wall clock, best of N repeats, taken in this process so that only ratios are reported).
#include <chrono>
#include <string>

namespace rovernav::bench_peers {

//! The command line as the peers need it.
struct Options {
  std::string data_dir;  //!< the folder holding icp/ and stereo/ (the project's tests/data)
  int repeats;           //!< timed repeats per measurement, the best kept
};

//! What a peer comparison ended with; the program's exit status is the worst of them.
enum class Outcome : int {
  kAgreed = 0,  //!< both computed the same answers (within the stated tolerance)
  kFailed = 1,  //!< a data file is missing or unreadable, or the answers differ
};

//! The k-d tree (fsw/registration) against nanoflann: build and nearest-neighbour queries.
Outcome run_kd_tree(const Options& options);

//! The 7x7 NCC search (fsw/stereo) against OpenCV's matchTemplate (TM_CCOEFF_NORMED), per
//! correlated pixel of the Cones pair. Built only with OpenCV (ROVERNAV_PEER_OPENCV).
Outcome run_ncc(const Options& options);

//! ICP (fsw/registration) against PCL's IterativeClosestPoint on the bunny pair, at equal error
//! against the ground truth. Built only with PCL (ROVERNAV_PEER_PCL).
Outcome run_icp(const Options& options);

//! The fastest of `repeats` calls of fn(), in seconds of wall clock.
template <class Fn>
double best_seconds(int repeats, Fn fn) {
  using Clock = std::chrono::steady_clock;
  double best = 0.0;
  for (int r = 0; r < repeats; ++r) {
    const Clock::time_point t0 = Clock::now();
    fn();
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    best = r == 0 || s < best ? s : best;
  }
  return best;
}

}  // namespace rovernav::bench_peers
