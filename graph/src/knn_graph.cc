#include "ggk/graph/knn_graph.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "ggk/core/error.h"
#include "ggk/core/random.h"
#include "ggk/graph/point_index.h"

namespace ggk {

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

MemoryEstimate KnnGraphOptions::Memory() const {
  const double n = num_points;
  return MemoryEstimate()
      .Add("the points and their k-d tree", n, sizeof(double) * dimension + 16)
      .Add("the edges and the graph's arcs", n * k, 3 * sizeof(Arc));
}

Graph GenerateKnnGraph(const KnnGraphOptions& options, std::vector<double>* points_out) {
  options.Validate();
  options.Memory().Check(
      fmt::format("--knn {} (k = {}, d = {})", options.num_points, options.k, options.dimension));
  const std::size_t n = static_cast<std::size_t>(options.num_points);
  Rng rng = Rng::ForStream(options.seed, 2, StreamPurpose::kGeneration);
  std::vector<double> points(n * options.dimension);
  for (double& x : points) x = rng.UniformDouble();
  const PointIndex index(Eigen::Map<const PointIndex::PointMatrix>(
      points.data(), static_cast<Eigen::Index>(n), options.dimension));
  std::vector<Arc> edges;
  edges.reserve(n * options.k);
  std::vector<std::pair<std::uint32_t, double>> best;
  for (std::uint32_t q = 0; q < n; ++q) {
    // The point itself is its own nearest neighbour (distance 0): ask for one more, skip it.
    index.KNearest(index.points().row(q).data(), options.k + 1, &best);
    int added = 0;
    for (const auto& [i, dist2] : best) {
      if (i == q || added == options.k) continue;
      edges.push_back({q, i, std::sqrt(dist2)});
      ++added;
    }
  }
  if (points_out != nullptr) *points_out = points;
  return Graph::Undirected(static_cast<NodeId>(n), std::move(edges), "knn graph");
}

}  // namespace ggk
