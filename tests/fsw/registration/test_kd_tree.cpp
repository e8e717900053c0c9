// The k-d tree against brute force: random, duplicated, planar and collinear clouds.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "fsw/config/registration_config.hpp"
#include "fsw/registration/kd_tree.hpp"
#include "fsw/registration/point_cloud.hpp"

// CppUTest last: its leak-detector macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using rovernav::registration::KdTree;
using rovernav::registration::KdTreeStorage;
using rovernav::registration::Neighbour;
using rovernav::registration::PointArrayView;
using rovernav::registration::StaticKdTree;

namespace {

constexpr std::size_t kCapacity = 4096;
StaticKdTree<kCapacity> tree;  // static: the tree's arrays do not belong on a test's stack

// The squared distance computed as the tree does (same float operations, same rounding).
float squared_distance(const Eigen::Vector3f& p, const Eigen::Vector3f& q) {
  const float dx = p.x() - q.x();
  const float dy = p.y() - q.y();
  const float dz = p.z() - q.z();
  return dx * dx + dy * dy + dz * dz;
}

// Brute force: the nearest point strictly closer than max_m (skipping distance 0 if asked).
bool brute_nearest(const std::vector<Eigen::Vector3f>& cloud, const Eigen::Vector3f& q, float max_m,
                   bool skip_zero, float* best_m2) {
  float best = max_m * max_m;
  bool found = false;
  for (const Eigen::Vector3f& p : cloud) {
    const float d2 = squared_distance(p, q);
    if (d2 < best && !(skip_zero && d2 == 0.0F)) {
      best = d2;
      found = true;
    }
  }
  *best_m2 = best;
  return found;
}

// Every query answered as brute force does: same found flag, same distance, and the returned
// index really is at that distance (ties between duplicates may pick either copy).
void check_against_brute_force(const std::vector<Eigen::Vector3f>& points,
                               const std::vector<Eigen::Vector3f>& queries, float max_m) {
  const PointArrayView cloud(points.data(), points.size());
  CHECK_TRUE(tree.build(cloud));
  LONGS_EQUAL(points.size(), tree.size());
  for (const Eigen::Vector3f& q : queries) {
    for (int skip = 0; skip < 2; ++skip) {
      float expected_m2 = 0.0F;
      const bool expected = brute_nearest(points, q, max_m, skip == 1, &expected_m2);
      Neighbour got{};
      const bool found = skip == 1 ? tree.nearest_other(cloud, q, max_m, &got)
                                   : tree.nearest(cloud, q, max_m, &got);
      CHECK_EQUAL(expected, found);
      if (found) {
        CHECK_TRUE(got.index < points.size());
        CHECK_EQUAL(expected_m2, got.squared_distance_m2);
        CHECK_EQUAL(expected_m2, squared_distance(points[got.index], q));
      }
    }
  }
}

std::vector<Eigen::Vector3f> random_points(std::mt19937& rng, std::size_t n, float scale_z) {
  std::uniform_real_distribution<float> u(-1.0F, 1.0F);
  std::vector<Eigen::Vector3f> points;
  for (std::size_t i = 0; i < n; ++i) {
    points.emplace_back(u(rng), u(rng), scale_z * u(rng));
  }
  return points;
}

// The search as first written, on the tree's own arrays: one squared axis offset bounds a far
// side and the k best sit in a sorted array. A faster search must return exactly its neighbours,
// indices and order of ties included (skip_zero: k = 1 ignoring distance zero).
std::size_t reference_search(const KdTreeStorage<kCapacity>& storage,
                             const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& q,
                             std::size_t k, float max_m, bool skip_zero, Neighbour* out) {
  const float max_m2 = max_m == std::numeric_limits<float>::infinity() ? max_m : max_m * max_m;
  std::size_t count = 0;
  const auto bound = [&]() { return count == k ? out[k - 1U].squared_distance_m2 : max_m2; };
  const auto offer = [&](std::uint32_t index, float d2) {
    if (!(d2 < bound()) || (skip_zero && d2 == 0.0F)) {
      return;
    }
    std::size_t i = count < k ? count : k - 1U;
    while (i > 0U && out[i - 1U].squared_distance_m2 > d2) {
      out[i] = out[i - 1U];
      --i;
    }
    out[i] = Neighbour{index, d2};
    count = count < k ? count + 1U : k;
  };
  struct Pending {
    std::uint32_t lo;
    std::uint32_t hi;
    float bound_m2;
  };
  std::vector<Pending> stack{{0U, static_cast<std::uint32_t>(points.size()), 0.0F}};
  while (!stack.empty()) {
    Pending node = stack.back();
    stack.pop_back();
    if (!(node.bound_m2 < bound())) {
      continue;
    }
    while (node.hi - node.lo > KdTree<kCapacity>::kLeafPoints) {
      const std::uint32_t mid = node.lo + (node.hi - node.lo) / 2U;
      const std::uint8_t axis = storage.split_axis[mid];
      const Eigen::Vector3f& p = points[storage.index[mid]];
      offer(storage.index[mid], squared_distance(p, q));
      const float diff = q[axis] - p[axis];
      Pending far{};
      if (diff < 0.0F) {
        far = Pending{mid + 1U, node.hi, diff * diff};
        node.hi = mid;
      } else {
        far = Pending{node.lo, mid, diff * diff};
        node.lo = mid + 1U;
      }
      if (far.bound_m2 < bound()) {
        stack.push_back(far);
      }
    }
    for (std::uint32_t i = node.lo; i < node.hi; ++i) {
      offer(storage.index[i], squared_distance(points[storage.index[i]], q));
    }
  }
  return count;
}

// Points on a coarse grid of exact binary steps, a third of them repeated: exact ties everywhere.
std::vector<Eigen::Vector3f> tied_points(std::mt19937& rng, std::size_t n) {
  std::uniform_int_distribution<int> cell(-6, 6);
  std::vector<Eigen::Vector3f> points;
  for (std::size_t i = 0; i < n; ++i) {
    points.emplace_back(0.125F * static_cast<float>(cell(rng)),
                        0.125F * static_cast<float>(cell(rng)),
                        0.0625F * static_cast<float>(cell(rng)));
  }
  points.insert(points.end(), points.begin(), points.begin() + static_cast<long>(n / 3U));
  return points;
}

}  // namespace

TEST_GROUP(KdTree){};

TEST(KdTree, NearestEqualsBruteForceOnRandomClouds) {
  // GIVEN random clouds of several sizes (below, at and above a leaf, up to the capacity)
  std::mt19937 rng(1234);
  for (const std::size_t n : {std::size_t{1}, std::size_t{7}, std::size_t{9}, std::size_t{100},
                              std::size_t{1000}, kCapacity}) {
    const std::vector<Eigen::Vector3f> points = random_points(rng, n, 1.0F);
    // WHEN queried inside and outside the cloud, with no bound and with a tight bound
    const std::vector<Eigen::Vector3f> queries = random_points(rng, 60, 1.5F);
    // THEN the tree answers exactly as brute force
    check_against_brute_force(points, queries, std::numeric_limits<float>::infinity());
    check_against_brute_force(points, queries, 0.05F);
  }
}

TEST(KdTree, HandlesDuplicatePoints) {
  // GIVEN a cloud where every point appears three times, and one of all-equal points
  std::mt19937 rng(99);
  std::vector<Eigen::Vector3f> points = random_points(rng, 500, 1.0F);
  const std::vector<Eigen::Vector3f> copy = points;
  points.insert(points.end(), copy.begin(), copy.end());
  points.insert(points.end(), copy.begin(), copy.end());
  std::vector<Eigen::Vector3f> queries = random_points(rng, 100, 1.0F);
  queries.insert(queries.end(), copy.begin(), copy.begin() + 50);  // queries on the points
  // THEN nearest and nearest_other agree with brute force
  check_against_brute_force(points, queries, std::numeric_limits<float>::infinity());
  const std::vector<Eigen::Vector3f> same(300, Eigen::Vector3f(0.5F, -0.25F, 2.0F));
  check_against_brute_force(same, queries, std::numeric_limits<float>::infinity());
  // AND a cloud of one repeated point has no "other" point
  const PointArrayView cloud(same.data(), same.size());
  CHECK_TRUE(tree.build(cloud));
  Neighbour n{};
  CHECK_FALSE(tree.nearest_other(cloud, same[0], std::numeric_limits<float>::infinity(), &n));
}

TEST(KdTree, HandlesPlanarAndCollinearClouds) {
  // GIVEN a flat ground patch (z = 0 exactly) on a regular grid, with ties everywhere
  std::vector<Eigen::Vector3f> grid;
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 60; ++j) {
      grid.emplace_back(0.05F * static_cast<float>(i), 0.05F * static_cast<float>(j), 0.0F);
    }
  }
  std::mt19937 rng(7);
  std::vector<Eigen::Vector3f> queries = random_points(rng, 60, 0.2F);
  for (Eigen::Vector3f& q : queries) {
    q = q * 1.6F + Eigen::Vector3f(1.5F, 1.5F, 0.0F);
  }
  // THEN the tree answers as brute force, bounded or not
  check_against_brute_force(grid, queries, std::numeric_limits<float>::infinity());
  check_against_brute_force(grid, queries, 0.03F);
  // GIVEN points on a line, and random points on a tilted plane
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i < 700; ++i) {
    line.emplace_back(0.01F * static_cast<float>(i % 350), 0.0F, 0.0F);
  }
  check_against_brute_force(line, queries, std::numeric_limits<float>::infinity());
  std::vector<Eigen::Vector3f> plane = random_points(rng, 2000, 0.0F);
  for (Eigen::Vector3f& p : plane) {
    p.z() = 0.3F * p.x() - 0.2F * p.y();
  }
  check_against_brute_force(plane, queries, std::numeric_limits<float>::infinity());
}

TEST(KdTree, AMatchHoldsWhileTheQueryMovesLessThanHalfTheGap) {
  // GIVEN a random cloud and a regular grid, and queries whose two nearest points are known
  // (ICP keeps a match without a search on this property: icp.hpp, KEPT MATCHES)
  std::mt19937 rng(777);
  std::vector<Eigen::Vector3f> grid;
  for (int i = 0; i < 30; ++i) {
    for (int j = 0; j < 30; ++j) {
      grid.emplace_back(0.05F * static_cast<float>(i), 0.05F * static_cast<float>(j), 0.0F);
    }
  }
  std::vector<Eigen::Vector3f> random = random_points(rng, 2000, 1.0F);
  std::uniform_real_distribution<float> unit(-1.0F, 1.0F);
  std::uint32_t moved_far = 0;
  for (const std::vector<Eigen::Vector3f>* points : {&random, &grid}) {
    const PointArrayView cloud(points->data(), points->size());
    CHECK_TRUE(tree.build(cloud));
    for (const Eigen::Vector3f& q : random_points(rng, 200, 1.0F)) {
      Neighbour two[2];
      LONGS_EQUAL(2, tree.nearest_k(cloud, q, 2, std::numeric_limits<float>::infinity(), two));
      const double gap_m = std::sqrt(static_cast<double>(two[1].squared_distance_m2)) -
                           std::sqrt(static_cast<double>(two[0].squared_distance_m2));
      const double slack_m = 0.5 * gap_m - rovernav::config::kIcpKeptMatchMarginM;
      if (!(slack_m > 0.0)) {
        continue;
      }
      for (int k = 0; k < 10; ++k) {
        // WHEN the query moves by just under the slack, in a random direction
        const Eigen::Vector3f direction =
            Eigen::Vector3f(unit(rng), unit(rng), unit(rng)).normalized();
        const Eigen::Vector3f moved = q + static_cast<float>(0.999 * slack_m) * direction;
        // THEN its nearest point is the same one
        Neighbour got{};
        CHECK_TRUE(tree.nearest(cloud, moved, std::numeric_limits<float>::infinity(), &got));
        LONGS_EQUAL(two[0].index, got.index);
        // AND moving by the whole gap towards the second point can change it (the bound is tight)
        const Eigen::Vector3f towards = (*points)[two[1].index] - q;
        const Eigen::Vector3f beyond = q + static_cast<float>(gap_m) * towards.normalized();
        Neighbour far{};
        CHECK_TRUE(tree.nearest(cloud, beyond, std::numeric_limits<float>::infinity(), &far));
        moved_far += far.index != two[0].index ? 1U : 0U;
      }
    }
  }
  CHECK_TRUE(moved_far > 0U);
}

TEST(KdTree, KNearestEqualsBruteForce) {
  // GIVEN a random cloud with duplicates and a flat grid
  std::mt19937 rng(5);
  std::vector<Eigen::Vector3f> points = random_points(rng, 1500, 1.0F);
  points.insert(points.end(), points.begin(), points.begin() + 300);
  for (int i = 0; i < 900; ++i) {
    points.emplace_back(0.04F * static_cast<float>(i % 30), 0.04F * static_cast<float>(i / 30),
                        0.0F);
  }
  const PointArrayView cloud(points.data(), points.size());
  CHECK_TRUE(tree.build(cloud));
  const std::vector<Eigen::Vector3f> queries = random_points(rng, 40, 1.2F);
  for (const Eigen::Vector3f& q : queries) {
    for (const std::size_t k :
         {std::size_t{1}, std::size_t{8}, KdTree<kCapacity>::kMaxNeighbours}) {
      for (const float max_m : {std::numeric_limits<float>::infinity(), 0.15F}) {
        // WHEN the k nearest are asked for
        Neighbour got[KdTree<kCapacity>::kMaxNeighbours];
        const std::size_t found = tree.nearest_k(cloud, q, k, max_m, got);
        // THEN they are brute force's k smallest distances below the bound, in order
        std::vector<float> all;
        for (const Eigen::Vector3f& p : points) {
          const float d2 = squared_distance(p, q);
          if (d2 < max_m * max_m) {
            all.push_back(d2);
          }
        }
        std::sort(all.begin(), all.end());
        LONGS_EQUAL(std::min(k, all.size()), found);
        for (std::size_t i = 0; i < found; ++i) {
          CHECK_EQUAL(all[i], got[i].squared_distance_m2);
          CHECK_EQUAL(all[i], squared_distance(points[got[i].index], q));
        }
      }
    }
  }
}

TEST(KdTree, SearchReturnsTheFirstWrittenSearchsNeighboursAndTieOrder) {
  static KdTreeStorage<kCapacity> storage;  // static: too large for a test's stack
  static KdTree<kCapacity> own;
  own.attach(&storage);
  std::mt19937 rng(29);
  for (int cloud_kind = 0; cloud_kind < 3; ++cloud_kind) {
    // GIVEN a tied grid cloud with duplicates, a random cloud, or random points plus the grid
    std::vector<Eigen::Vector3f> points =
        cloud_kind == 0 ? tied_points(rng, 1200) : random_points(rng, 1500, 0.5F);
    if (cloud_kind == 2) {
      const std::vector<Eigen::Vector3f> grid = tied_points(rng, 600);
      points.insert(points.end(), grid.begin(), grid.end());
    }
    const PointArrayView cloud(points.data(), points.size());
    CHECK_TRUE(own.build(cloud));
    // AND queries on the grid, between grid points, on cloud points and at random
    std::vector<Eigen::Vector3f> queries = tied_points(rng, 60);
    for (Eigen::Vector3f& q : queries) {
      if (q.x() > 0.0F) {
        q += Eigen::Vector3f(0.0625F, 0.0625F, 0.03125F);  // equidistant from grid neighbours
      }
    }
    queries.insert(queries.end(), points.begin(), points.begin() + 40);
    const std::vector<Eigen::Vector3f> random_queries = random_points(rng, 40, 1.2F);
    queries.insert(queries.end(), random_queries.begin(), random_queries.end());
    for (const Eigen::Vector3f& q : queries) {
      // Bounds: none, one that grid distances reach exactly (strictly closer only), a loose one.
      for (const float max_m : {std::numeric_limits<float>::infinity(), 0.125F, 0.3F}) {
        for (const std::size_t k : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{12},
                                    KdTree<kCapacity>::kMaxNeighbours}) {
          // WHEN the k nearest are asked for
          Neighbour got[KdTree<kCapacity>::kMaxNeighbours];
          Neighbour want[KdTree<kCapacity>::kMaxNeighbours];
          const std::size_t found = own.nearest_k(cloud, q, k, max_m, got);
          // THEN the same neighbours as the first search, in the same order, to the bit
          LONGS_EQUAL(reference_search(storage, points, q, k, max_m, false, want), found);
          for (std::size_t i = 0; i < found; ++i) {
            LONGS_EQUAL(want[i].index, got[i].index);
            CHECK_EQUAL(want[i].squared_distance_m2, got[i].squared_distance_m2);
          }
          // AND brute force's k smallest distances below the bound
          std::vector<float> all;
          for (const Eigen::Vector3f& p : points) {
            const float d2 = squared_distance(p, q);
            if (d2 < KdTree<kCapacity>::bound_m2_of(max_m)) {
              all.push_back(d2);
            }
          }
          std::sort(all.begin(), all.end());
          LONGS_EQUAL(std::min(k, all.size()), found);
          for (std::size_t i = 0; i < found; ++i) {
            CHECK_EQUAL(all[i], got[i].squared_distance_m2);
          }
        }
        // AND nearest and nearest_other return the first search's point
        for (int skip = 0; skip < 2; ++skip) {
          Neighbour got{};
          Neighbour want{};
          const bool found = skip == 1 ? own.nearest_other(cloud, q, max_m, &got)
                                       : own.nearest(cloud, q, max_m, &got);
          CHECK_EQUAL(reference_search(storage, points, q, 1U, max_m, skip == 1, &want) == 1U,
                      found);
          if (found) {
            LONGS_EQUAL(want.index, got.index);
            CHECK_EQUAL(want.squared_distance_m2, got.squared_distance_m2);
          }
        }
      }
    }
  }
}

TEST(KdTree, RejectsEmptyOversizedAndNonFiniteClouds) {
  std::vector<Eigen::Vector3f> points(kCapacity + 1U, Eigen::Vector3f::Zero());
  // GIVEN no points  THEN build fails and queries find nothing
  CHECK_FALSE(tree.build(PointArrayView(points.data(), 0)));
  LONGS_EQUAL(0, tree.size());
  Neighbour n{};
  CHECK_FALSE(tree.nearest(PointArrayView(points.data(), 0), Eigen::Vector3f::Zero(), 1.0F, &n));
  // GIVEN more points than the capacity  THEN build fails
  CHECK_FALSE(tree.build(PointArrayView(points.data(), points.size())));
  // GIVEN a NaN coordinate  THEN build fails
  points.resize(10);
  points[3].y() = std::numeric_limits<float>::quiet_NaN();
  CHECK_FALSE(tree.build(PointArrayView(points.data(), points.size())));
  points[3].y() = std::numeric_limits<float>::infinity();
  CHECK_FALSE(tree.build(PointArrayView(points.data(), points.size())));
  // AND a non-positive bound finds nothing even on a good cloud
  points[3].y() = 0.0F;
  const PointArrayView cloud(points.data(), points.size());
  CHECK_TRUE(tree.build(cloud));
  CHECK_FALSE(tree.nearest(cloud, Eigen::Vector3f::Zero(), 0.0F, &n));
}

TEST(KdTree, DepthBoundCoversTheRangeMapCapacity) {
  // The explicit stacks are sized from this bound; a median split halves every node.
  using FlightTree = KdTree<rovernav::config::kRangeMapCapacityPoints>;
  LONGS_EQUAL(11, FlightTree::kMaxDepth);  // 16384 / 2^11 = 8 points per leaf
  CHECK_TRUE(sizeof(FlightTree::Index) == 2U);
}

TEST(KdTree, AMissHoldsWhileTheQueryMovesLessThanTheBoundItMissedBy) {
  // GIVEN a sparse random cloud and queries with no point within a bound
  // (ICP skips the search of a point without a match on this property: icp.hpp, KEPT MISSES)
  std::mt19937 rng(778);
  std::vector<Eigen::Vector3f> points = random_points(rng, 300, 1.0F);
  const PointArrayView cloud(points.data(), points.size());
  CHECK_TRUE(tree.build(cloud));
  std::uniform_real_distribution<float> unit(-1.0F, 1.0F);
  std::uint32_t misses = 0;
  std::uint32_t found_beyond = 0;
  for (const Eigen::Vector3f& q : random_points(rng, 400, 1.2F)) {
    const float bound_m = 0.12F;
    Neighbour got{};
    if (tree.nearest(cloud, q, bound_m, &got)) {
      continue;
    }
    ++misses;
    // WHEN the query moves by just under the bound less a smaller next bound and the margin
    const double next_m = 0.08;
    const double room_m = bound_m - rovernav::config::kIcpKeptMatchMarginM - next_m;
    for (int k = 0; k < 10; ++k) {
      const Eigen::Vector3f direction =
          Eigen::Vector3f(unit(rng), unit(rng), unit(rng)).normalized();
      const Eigen::Vector3f moved = q + static_cast<float>(0.999 * room_m) * direction;
      // THEN the smaller bound still finds nothing
      CHECK_FALSE(tree.nearest(cloud, moved, static_cast<float>(next_m), &got));
    }
    // AND moving toward the nearest point by the bound finds it (the bound is tight)
    Neighbour nearest{};
    CHECK_TRUE(tree.nearest(cloud, q, std::numeric_limits<float>::infinity(), &nearest));
    const Eigen::Vector3f towards = (points[nearest.index] - q).normalized();
    const float d = std::sqrt(nearest.squared_distance_m2);
    found_beyond += tree.nearest(cloud, q + (d - 0.5F * static_cast<float>(next_m)) * towards,
                                 static_cast<float>(next_m), &got)
                        ? 1U
                        : 0U;
  }
  CHECK_TRUE(misses > 50U);
  LONGS_EQUAL(misses, found_beyond);
}
