// The kNN graph builder (nanoflann through PointIndex) against the hand-written k-d tree it
// replaced, on the same random points: the issue 12 check that the builder is no slower.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

#include "ggk/core/random.h"
#include "ggk/graph/graph.h"
#include "ggk/graph/knn_graph.h"

namespace {

// The hand-written k-d tree that graph/src/knn_graph.cc used before nanoflann (issue 12), kept
// here only as the peer the nanoflann builder is measured against.

// A k-d tree over point indices: each node splits its range at the median of the widest axis.
class KdTree {
 public:
  KdTree(const std::vector<double>& points, int dimension)
      : points_(points), d_(dimension), index_(points.size() / dimension) {
    std::iota(index_.begin(), index_.end(), 0u);
    Build(0, index_.size(), 0);
  }

  // The k nearest points to point q (q excluded), as (squared distance, index), unordered.
  void Nearest(std::uint32_t q, int k, std::vector<std::pair<double, std::uint32_t>>& best) const {
    best.clear();
    Search(0, index_.size(), q, static_cast<std::size_t>(k), best);
  }

 private:
  double At(std::uint32_t i, int axis) const {
    return points_[static_cast<std::size_t>(i) * d_ + axis];
  }

  void Build(std::size_t lo, std::size_t hi, int depth) {
    if (hi - lo <= kLeaf) return;
    const int axis = depth % d_;
    const std::size_t mid = (lo + hi) / 2;
    std::nth_element(index_.begin() + lo, index_.begin() + mid, index_.begin() + hi,
                     [&](std::uint32_t a, std::uint32_t b) { return At(a, axis) < At(b, axis); });
    Build(lo, mid, depth + 1);
    Build(mid + 1, hi, depth + 1);
  }

  void Consider(std::uint32_t q, std::uint32_t i, std::size_t k,
                std::vector<std::pair<double, std::uint32_t>>& best) const {
    if (i == q) return;
    double dist = 0.0;
    for (int a = 0; a < d_; ++a) {
      const double diff = At(i, a) - At(q, a);
      dist += diff * diff;
    }
    const std::pair<double, std::uint32_t> item{dist, i};
    if (best.size() < k) {
      best.push_back(item);
      std::push_heap(best.begin(), best.end());
    } else if (item < best.front()) {
      std::pop_heap(best.begin(), best.end());
      best.back() = item;
      std::push_heap(best.begin(), best.end());
    }
  }

  void Search(std::size_t lo, std::size_t hi, std::uint32_t q, std::size_t k,
              std::vector<std::pair<double, std::uint32_t>>& best, int depth = 0) const {
    if (hi - lo <= kLeaf) {
      for (std::size_t j = lo; j < hi; ++j) Consider(q, index_[j], k, best);
      return;
    }
    const int axis = depth % d_;
    const std::size_t mid = (lo + hi) / 2;
    const std::uint32_t pivot = index_[mid];
    Consider(q, pivot, k, best);
    const double delta = At(q, axis) - At(pivot, axis);
    const bool left_first = delta < 0.0;
    if (left_first) {
      Search(lo, mid, q, k, best, depth + 1);
    } else {
      Search(mid + 1, hi, q, k, best, depth + 1);
    }
    if (best.size() < k || delta * delta < best.front().first) {
      if (left_first) {
        Search(mid + 1, hi, q, k, best, depth + 1);
      } else {
        Search(lo, mid, q, k, best, depth + 1);
      }
    }
  }

  static constexpr std::size_t kLeaf = 8;
  const std::vector<double>& points_;
  int d_;
  std::vector<std::uint32_t> index_;
};

}  // namespace

ggk::Graph LegacyKnnGraph(const ggk::KnnGraphOptions& options) {
  const std::size_t n = static_cast<std::size_t>(options.num_points);
  ggk::Rng rng = ggk::Rng::ForStream(options.seed, 2, ggk::StreamPurpose::kGeneration);
  std::vector<double> points(n * options.dimension);
  for (double& x : points) x = rng.UniformDouble();
  const KdTree tree(points, options.dimension);
  std::vector<ggk::Arc> edges;
  edges.reserve(n * options.k);
  std::vector<std::pair<double, std::uint32_t>> best;
  for (std::uint32_t q = 0; q < n; ++q) {
    tree.Nearest(q, options.k, best);
    for (const auto& [dist2, i] : best) edges.push_back({q, i, std::sqrt(dist2)});
  }
  return ggk::Graph::Undirected(static_cast<ggk::NodeId>(n), std::move(edges), "knn graph");
}

ggk::KnnGraphOptions Options(const benchmark::State& state) {
  ggk::KnnGraphOptions options;
  options.num_points = static_cast<int>(state.range(0));
  options.dimension = static_cast<int>(state.range(1));
  options.k = 8;
  return options;
}

void BM_KnnGraph_Nanoflann(benchmark::State& state) {
  const ggk::KnnGraphOptions options = Options(state);
  for (auto _ : state) benchmark::DoNotOptimize(ggk::GenerateKnnGraph(options).num_arcs());
}

void BM_KnnGraph_LegacyKdTree(benchmark::State& state) {
  const ggk::KnnGraphOptions options = Options(state);
  for (auto _ : state) benchmark::DoNotOptimize(LegacyKnnGraph(options).num_arcs());
}

// (points, dimension): the shortest-path benchmark's 8-D instance, a 3-D one and a small one.
#define GGK_KNN_ARGS \
  ->Args({2000, 2})->Args({50000, 8})->Args({100000, 3})->Unit(benchmark::kMillisecond)
BENCHMARK(BM_KnnGraph_Nanoflann) GGK_KNN_ARGS;
BENCHMARK(BM_KnnGraph_LegacyKdTree) GGK_KNN_ARGS;

BENCHMARK_MAIN();
