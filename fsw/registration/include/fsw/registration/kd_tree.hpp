#pragma once
// A static 3-d tree over a cloud read through an adaptor (see point_cloud.hpp): closest points
// for eq. (7) without a brute-force scan (paper section 2.2; Zhang 1994).
//
// Layout: the tree owns only a permutation of point indices (uint16 when the capacity allows) and
// one split axis per internal node; nodes are implicit ranges [lo, hi) of the permutation. An
// internal node holds the point at mid = lo + (hi - lo) / 2, the median on the axis of widest
// spread: points of [lo, mid) lie at or below it and points of (mid, hi) at or above it on that
// axis. Median splits make the depth at most ceil(log2(capacity / leaf)), which bounds the
// explicit stacks of build and search: nothing recurses and nothing allocates.
//
// Build: O(n log n) expected (introselect per level; a heap-sort fallback bounds each selection
// at O(m log m)). Query: the nearest point closer than a caller's maximum distance.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "fsw/config/registration_config.hpp"
#include "platform/assert.hpp"

namespace rovernav::registration {

//! The result of a nearest-neighbour query.
struct Neighbour {
  std::uint32_t index;        //!< index of the point in the cloud
  float squared_distance_m2;  //!< squared Euclidean distance to the query
};

namespace detail {
//! Depth bound of a median-split tree over `points` points with leaves of `leaf` points.
constexpr std::size_t kd_depth_bound(std::size_t points, std::size_t leaf) {
  std::size_t depth = 0;
  std::size_t size = points;
  while (size > leaf) {
    size = size / 2;  // the larger child: [lo, mid) of size / 2 points, (mid, hi) of no more
    ++depth;
  }
  return depth;
}
//! floor(log2(n)) for n >= 1.
constexpr std::uint32_t floor_log2(std::size_t n) {
  std::uint32_t bits = 0;
  while (n > 1U) {
    n >>= 1U;
    ++bits;
  }
  return bits;
}
}  // namespace detail

//! Point index type of a tree of Capacity points: 16 bits when it suffices (halves the RAM).
template <std::size_t Capacity>
using KdIndex = std::conditional_t<(Capacity < 0xFFFFU), std::uint16_t, std::uint32_t>;

//! A tree's arrays, apart from it so that the owner places them: a static StaticKdTree, or a
//! stage's scratch that other stages use while the tree is idle. Plain data: no constructor.
template <std::size_t Capacity>
struct KdTreeStorage {
  KdIndex<Capacity> index[Capacity];
  std::uint8_t split_axis[Capacity];  // at the mid position of each internal node
};

//! A k-d tree over at most Capacity points of a cloud adaptor; no heap, no recursion. Its arrays
//! are attached storage, which must outlive every build and query.
template <std::size_t Capacity>
class KdTree {
 public:
  static_assert(Capacity >= 1U && Capacity < 0xFFFFFFFFU, "capacity out of range");
  using Index = KdIndex<Capacity>;
  using Storage = KdTreeStorage<Capacity>;
  static constexpr std::size_t kLeafPoints = config::kKdTreeLeafPoints;
  static_assert(kLeafPoints >= 1U, "a leaf holds at least one point");
  //! Maximum depth of any node (the root is depth 0).
  static constexpr std::size_t kMaxDepth = detail::kd_depth_bound(Capacity, kLeafPoints);
  //! Entries of the explicit stacks: one pending sibling per level plus the two children.
  static constexpr std::size_t kStackEntries = kMaxDepth + 2U;
  //! Most neighbours one nearest_k query returns.
  static constexpr std::size_t kMaxNeighbours = 32;

  KdTree() = default;

  //! Gives the tree its arrays (and empties it).
  void attach(Storage* storage) {
    RN_ASSERT(storage != nullptr);
    index_ = storage->index;
    split_axis_ = storage->split_axis;
    count_ = 0;
  }
  //! True once attach() gave the tree its arrays.
  bool attached() const { return index_ != nullptr; }

  //! Indexes `cloud` (which must outlive every query); false (and empty) when it holds no
  //! points, more than Capacity points, or a non-finite coordinate.
  template <class Cloud>
  bool build(const Cloud& cloud);

  //! The nearest point of `cloud` (the cloud given to build) strictly closer than
  //! `max_distance_m` to `query` (infinity: no bound); false when there is none.
  template <class Cloud>
  bool nearest(const Cloud& cloud, const Eigen::Vector3f& query, float max_distance_m,
               Neighbour* result) const {
    return nearest_impl(cloud, query, max_distance_m, false, result);
  }

  //! As nearest(), but ignoring points at distance zero (the query itself and its duplicates).
  template <class Cloud>
  bool nearest_other(const Cloud& cloud, const Eigen::Vector3f& query, float max_distance_m,
                     Neighbour* result) const {
    return nearest_impl(cloud, query, max_distance_m, true, result);
  }

  //! The (at most) k nearest points strictly closer than `max_distance_m`, nearest first, in
  //! out[0 .. returned count); 1 <= k <= kMaxNeighbours.
  template <class Cloud>
  std::size_t nearest_k(const Cloud& cloud, const Eigen::Vector3f& query, std::size_t k,
                        float max_distance_m, Neighbour* out) const {
    RN_ASSERT(out != nullptr && k >= 1U && k <= kMaxNeighbours);
    if (!(max_distance_m > 0.0F)) {
      return 0U;
    }
    const float max_m2 = bound_from(max_distance_m);
    if (k == 2U) {  // the matches' query: both candidates in registers
      TwoNearestResult two{max_m2, max_m2, 0U, 0U};
      search(cloud, query, &two);
      return two.copy_to(out, max_m2);
    }
    KNearestResult results{out, k, 0U, max_m2, max_m2};
    search(cloud, query, &results);
    return results.count;
  }

  //! Number of points indexed (0 before a successful build).
  std::size_t size() const { return count_; }

  //! The squared distance of p to `query` exactly as the queries compute it (same rounding).
  static float squared_distance_m2(const Eigen::Vector3f& p, const Eigen::Vector3f& query) {
    const float q[3] = {query.x(), query.y(), query.z()};
    return squared_distance(p, q);
  }
  //! The squared bound below which the queries accept a point `max_distance_m` away.
  static float bound_m2_of(float max_distance_m) { return bound_from(max_distance_m); }

 private:
  struct Range {
    std::uint32_t lo;
    std::uint32_t hi;
  };
  struct Pending {
    std::uint32_t lo;
    std::uint32_t hi;
    float bound_m2;  // lower bound of the squared distance from the query to the range
  };

  template <class Cloud>
  bool nearest_impl(const Cloud& cloud, const Eigen::Vector3f& query, float max_distance_m,
                    bool skip_zero, Neighbour* result) const {
    RN_ASSERT(result != nullptr);
    if (!(max_distance_m > 0.0F)) {
      return false;
    }
    NearestResult best{bound_from(max_distance_m), 0xFFFFFFFFU, skip_zero};
    search(cloud, query, &best);
    if (best.best == 0xFFFFFFFFU) {
      return false;
    }
    *result = Neighbour{best.best, best.best_m2};
    return true;
  }

  template <class Cloud>
  static float coordinate(const Cloud& cloud, Index index, std::uint8_t axis) {
    return cloud.point(index)[axis];
  }

  static float squared_distance(const Eigen::Vector3f& p, const float* q) {
    return squared_distance(p.x(), p.y(), p.z(), q);
  }
  static float squared_distance(float px, float py, float pz, const float* q) {
    const float dx = px - q[0];
    const float dy = py - q[1];
    const float dz = pz - q[2];
    return dx * dx + dy * dy + dz * dz;
  }
  static float bound_from(float max_distance_m) {
    return max_distance_m == std::numeric_limits<float>::infinity()
               ? std::numeric_limits<float>::infinity()
               : max_distance_m * max_distance_m;
  }

  // The single nearest point (optionally not at distance zero) below a bound.
  struct NearestResult {
    float best_m2;
    std::uint32_t best;
    bool skip_zero;
    float bound_m2() const { return best_m2; }
    void offer(std::uint32_t index, float d2) {
      if (d2 < best_m2 && !(skip_zero && d2 == 0.0F)) {
        best_m2 = d2;
        best = index;
      }
    }
  };

  // The k nearest points below a bound, kept sorted by distance in the caller's array.
  struct KNearestResult {
    Neighbour* out;
    std::size_t k;
    std::size_t count;
    float max_m2;
    float bound;  // out[k - 1]'s distance once full, else max_m2
    float bound_m2() const { return bound; }
    void offer(std::uint32_t index, float d2) {
      if (!(d2 < bound)) {
        return;
      }
      std::size_t i = count < k ? count : k - 1U;  // the slot to fill, then bubble down
      while (i > 0U && out[i - 1U].squared_distance_m2 > d2) {
        out[i] = out[i - 1U];
        --i;
      }
      out[i] = Neighbour{index, d2};
      count = count < k ? count + 1U : k;
      if (count == k) {
        bound = out[k - 1U].squared_distance_m2;
      }
    }
  };

  // KNearestResult for k = 2; an empty slot holds the bound, which no accepted point reaches.
  struct TwoNearestResult {
    float first_m2;
    float second_m2;
    std::uint32_t first;
    std::uint32_t second;
    float bound_m2() const { return second_m2; }
    void offer(std::uint32_t index, float d2) {
      if (!(d2 < second_m2)) {
        return;
      }
      if (d2 < first_m2) {  // a tie stays behind the earlier point, as KNearestResult keeps it
        second_m2 = first_m2;
        second = first;
        first_m2 = d2;
        first = index;
      } else {
        second_m2 = d2;
        second = index;
      }
    }
    // Both slots written (an empty one past the count): nothing reads uninitialised entries.
    std::size_t copy_to(Neighbour* out, float max_m2) const {
      out[0] = Neighbour{first, first_m2};
      out[1] = Neighbour{second, second_m2};
      return (first_m2 < max_m2 ? 1U : 0U) + (second_m2 < max_m2 ? 1U : 0U);
    }
  };

  template <class Cloud>
  void select(const Cloud& cloud, std::uint32_t lo, std::uint32_t hi, std::uint32_t k,
              std::uint8_t axis);
  template <class Cloud>
  void heap_sort(const Cloud& cloud, std::uint32_t lo, std::uint32_t hi, std::uint8_t axis);
  template <class Cloud, class Results>
  void search(const Cloud& cloud, const Eigen::Vector3f& query, Results* results) const;

  Index* index_ = nullptr;
  std::uint8_t* split_axis_ = nullptr;
  std::uint32_t count_ = 0;
};

//! A tree with its own static arrays (host tools and tests; make it static, not a local).
template <std::size_t Capacity>
class StaticKdTree final : public KdTree<Capacity> {
 public:
  StaticKdTree() { this->attach(&storage_); }
  StaticKdTree(const StaticKdTree&) = delete;
  StaticKdTree& operator=(const StaticKdTree&) = delete;

 private:
  typename KdTree<Capacity>::Storage storage_;
};

template <std::size_t Capacity>
template <class Cloud>
bool KdTree<Capacity>::build(const Cloud& cloud) {
  RN_ASSERT(attached());
  count_ = 0;
  const std::size_t n = cloud.size();
  if (n == 0U || n > Capacity) {
    return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f p = cloud.point(i);
    if (!p.allFinite()) {
      return false;
    }
    index_[i] = static_cast<Index>(i);
  }
  Range stack[kStackEntries];
  std::size_t top = 0;
  stack[top++] = Range{0U, static_cast<std::uint32_t>(n)};
  // Every node is pushed once and popped once: the loop runs fewer than 2n times.
  for (std::size_t guard = 0; top > 0U && guard < 2U * n + 1U; ++guard) {
    const Range node = stack[--top];
    const std::uint32_t size = node.hi - node.lo;
    if (size <= kLeafPoints) {
      continue;
    }
    Eigen::Vector3f low = cloud.point(index_[node.lo]);
    Eigen::Vector3f high = low;
    for (std::uint32_t i = node.lo + 1U; i < node.hi; ++i) {
      const Eigen::Vector3f p = cloud.point(index_[i]);
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
    const Eigen::Vector3f spread = high - low;
    std::uint8_t axis = 0;
    if (spread.y() > spread[axis]) {
      axis = 1;
    }
    if (spread.z() > spread[axis]) {
      axis = 2;
    }
    const std::uint32_t mid = node.lo + size / 2U;
    select(cloud, node.lo, node.hi, mid, axis);
    split_axis_[mid] = axis;
    RN_ASSERT(top + 2U <= kStackEntries);  // holds by the median split's depth bound
    stack[top++] = Range{mid + 1U, node.hi};
    stack[top++] = Range{node.lo, mid};
  }
  RN_ASSERT(top == 0U);
  count_ = static_cast<std::uint32_t>(n);
  return true;
}

// Introselect: places the k-th smallest coordinate at k with smaller-or-equal ones before it and
// larger-or-equal ones after it. Quickselect (median of three, Hoare partition, which splits runs
// of equal keys evenly) for 2 log2(m) rounds, then heap sort of what is left.
template <std::size_t Capacity>
template <class Cloud>
void KdTree<Capacity>::select(const Cloud& cloud, std::uint32_t lo, std::uint32_t hi,
                              std::uint32_t k, std::uint8_t axis) {
  std::uint32_t left = lo;
  std::uint32_t right = hi - 1U;  // inclusive
  const std::uint32_t rounds = 2U * detail::floor_log2(hi - lo) + 4U;
  for (std::uint32_t round = 0; right > left; ++round) {
    if (round == rounds) {
      heap_sort(cloud, left, right + 1U, axis);
      return;
    }
    const std::uint32_t centre = left + (right - left) / 2U;
    float a = coordinate(cloud, index_[left], axis);
    float b = coordinate(cloud, index_[centre], axis);
    const float c = coordinate(cloud, index_[right], axis);
    if (a > b) {
      const float t = a;
      a = b;
      b = t;
    }
    const float pivot = (c < a) ? a : ((c > b) ? b : c);
    // Hoare partition; the pivot value is in the range, so both scans stop inside it.
    std::uint32_t i = left;
    std::uint32_t j = right;
    while (i <= j) {
      while (i <= right && coordinate(cloud, index_[i], axis) < pivot) {
        ++i;
      }
      while (j > left && coordinate(cloud, index_[j], axis) > pivot) {
        --j;
      }
      if (i <= j) {
        const Index t = index_[i];
        index_[i] = index_[j];
        index_[j] = t;
        ++i;
        if (j == 0U) {
          break;
        }
        --j;
      }
    }
    // Now [left, j] <= pivot, [i, right] >= pivot and everything strictly between equals it.
    if (k <= j && j >= left) {
      right = j;
    } else if (k >= i) {
      left = i;
    } else {
      return;
    }
  }
}

template <std::size_t Capacity>
template <class Cloud>
void KdTree<Capacity>::heap_sort(const Cloud& cloud, std::uint32_t lo, std::uint32_t hi,
                                 std::uint8_t axis) {
  const std::uint32_t n = hi - lo;
  Index* const a = &index_[lo];
  // Sift-down of element `root` in a heap of `size` elements; each step doubles `root`.
  auto sift_down = [&](std::uint32_t root, std::uint32_t size) {
    while (2U * root + 1U < size) {
      std::uint32_t child = 2U * root + 1U;
      if (child + 1U < size &&
          coordinate(cloud, a[child], axis) < coordinate(cloud, a[child + 1U], axis)) {
        ++child;
      }
      if (!(coordinate(cloud, a[root], axis) < coordinate(cloud, a[child], axis))) {
        return;
      }
      const Index t = a[root];
      a[root] = a[child];
      a[child] = t;
      root = child;
    }
  };
  for (std::uint32_t start = n / 2U; start > 0U; --start) {
    sift_down(start - 1U, n);
  }
  for (std::uint32_t end = n; end > 1U; --end) {
    const Index t = a[0];
    a[0] = a[end - 1U];
    a[end - 1U] = t;
    sift_down(0U, end - 1U);
  }
}

template <std::size_t Capacity>
template <class Cloud, class Results>
void KdTree<Capacity>::search(const Cloud& cloud, const Eigen::Vector3f& query,
                              Results* results) const {
  RN_ASSERT(count_ == 0U || cloud.size() == count_);  // the cloud given to build
  if (count_ == 0U) {
    return;
  }
  const float q[3] = {query.x(), query.y(), query.z()};
  const Index* const index = index_;
  const std::uint8_t* const split_axis = split_axis_;
  Results r = *results;  // a local copy, so that the bound stays in registers
  Pending stack[kStackEntries];
  std::size_t top = 0;
  stack[top++] = Pending{0U, count_, 0.0F};
  // Each node is entered at most once: fewer than 2n + 1 visits in all.
  std::uint32_t visits = 0;
  while (top > 0U) {
    Pending node = stack[--top];
    if (!(node.bound_m2 < r.bound_m2())) {
      continue;
    }
    // Descend to the leaf on the query's side, leaving the far sides on the stack.
    while (node.hi - node.lo > kLeafPoints && visits <= 2U * count_) {
      ++visits;
      const std::uint32_t mid = node.lo + (node.hi - node.lo) / 2U;
      const std::uint32_t i = index[mid];
      // The coordinates as values: a Vector3f kept across the offer would be copied to memory.
      const float px = cloud.point(i).x();
      const float py = cloud.point(i).y();
      const float pz = cloud.point(i).z();
      r.offer(i, squared_distance(px, py, pz, q));
      // p - q on the split axis; q[axis] from memory keeps the distance's products unshared, so
      // that the compiler contracts them into the same fused operations as in a leaf.
      const std::uint8_t axis = split_axis[mid];
      const float above = (axis == 0U ? px : (axis == 1U ? py : pz)) - q[axis];
      const float far_m2 = above * above;
      Pending far{};
      if (above > 0.0F) {
        far = Pending{mid + 1U, node.hi, far_m2};
        node.hi = mid;
      } else {
        far = Pending{node.lo, mid, far_m2};
        node.lo = mid + 1U;
      }
      if (far_m2 < r.bound_m2()) {
        RN_ASSERT(top < kStackEntries);  // one pending far side per level
        stack[top++] = far;
      }
    }
    for (std::uint32_t j = node.lo; j < node.hi; ++j) {
      const std::uint32_t i = index[j];
      r.offer(i, squared_distance(cloud.point(i), q));
    }
  }
  *results = r;
}

}  // namespace rovernav::registration
