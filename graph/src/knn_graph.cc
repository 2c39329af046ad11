#include "ggk/graph/knn_graph.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>

#include "ggk/core/error.h"
#include "ggk/core/random.h"

namespace ggk {
namespace {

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

void KnnGraphOptions::Validate() const {
  if (num_points < 2)
    throw InvalidArgument(fmt::format("KnnGraphOptions: num_points = {} must be >= 2", num_points));
  if (dimension < 1 || dimension > 32) {
    throw InvalidArgument(
        fmt::format("KnnGraphOptions: dimension = {} must be in [1, 32]", dimension));
  }
  if (k < 1 || k >= num_points) {
    throw InvalidArgument(fmt::format("KnnGraphOptions: k = {} must be in [1, num_points - 1 = {}]",
                                      k, num_points - 1));
  }
}

Graph GenerateKnnGraph(const KnnGraphOptions& options, std::vector<double>* points_out) {
  options.Validate();
  const std::size_t n = static_cast<std::size_t>(options.num_points);
  Rng rng = Rng::ForStream(options.seed, 2, StreamPurpose::kGeneration);
  std::vector<double> points(n * options.dimension);
  for (double& x : points) x = rng.UniformDouble();
  const KdTree tree(points, options.dimension);
  std::vector<Arc> edges;
  edges.reserve(n * options.k);
  std::vector<std::pair<double, std::uint32_t>> best;
  for (std::uint32_t q = 0; q < n; ++q) {
    tree.Nearest(q, options.k, best);
    for (const auto& [dist2, i] : best) edges.push_back({q, i, std::sqrt(dist2)});
  }
  if (points_out != nullptr) *points_out = points;
  return Graph::Undirected(static_cast<NodeId>(n), std::move(edges), "knn graph");
}

}  // namespace ggk
