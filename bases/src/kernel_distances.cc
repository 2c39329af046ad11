#include "ggk/bases/kernel_distances.h"

#include <fmt/format.h>

#include <vector>

#include "ggk/core/error.h"
#include "ggk/core/parallel_for.h"

namespace ggk {
namespace {
void CheckCenters(std::span<const StateId> centers, std::int64_t n, const char* what) {
  for (StateId c : centers) {
    if (c < 0 || c >= n)
      throw InvalidArgument(fmt::format("{}: center {} is outside [0, {})", what, c, n));
  }
}

void CheckRadii(std::span<const StateId> centers, std::span<const double> radii, const char* what) {
  if (radii.size() != centers.size()) {
    throw InvalidArgument(
        fmt::format("{}: {} radii for {} centers", what, radii.size(), centers.size()));
  }
  for (double r : radii) {
    if (!(r >= 0.0)) throw InvalidArgument(fmt::format("{}: radius {} must be >= 0", what, r));
  }
}

// The coordinates in move units (Domain::coordinate_unit), so that sigma means the same for OGK
// and GGK.
Eigen::MatrixXd ScaledCoordinates(const Domain& domain) {
  Eigen::MatrixXd x(domain.num_states(), domain.coordinate_dimension());
  const double unit = domain.coordinate_unit();
  for (StateId s = 0; s < domain.num_states(); ++s)
    x.row(s) = domain.Coordinates(s).transpose() / unit;
  return x;
}
}  // namespace

void GeodesicDistanceOptions::Validate() const {
  if (num_threads < 0) {
    throw InvalidArgument(
        fmt::format("GeodesicGaussianBasis: num_threads = {} must be >= 0", num_threads));
  }
}

ShortestPathAlgorithm GeodesicDistanceOptions::ChooseEngine(
    const Graph& graph, std::span<const StateId> centers) const {
  if (!automatic_engine) return engine;
  if (!graph.has_unit_weights()) return ShortestPathAlgorithm::kBinaryHeap;
  if (std::ssize(centers) < kMultiBfsMinCenters || !graph.is_symmetric())
    return ShortestPathAlgorithm::kBfs;
  CheckCenters(centers, graph.num_nodes(), "GeodesicDistances");
  // On unit weights a node beyond the eccentricity bound exists iff one lies at exactly the
  // bound + 1.
  BoundedSearch probe(graph);
  const double beyond = kMultiBfsMaxEccentricity + 1.0;
  for (const BoundedSearch::Reached& r : probe.Run(static_cast<NodeId>(centers[0]), beyond)) {
    if (r.distance == beyond) return ShortestPathAlgorithm::kBfs;
  }
  return ShortestPathAlgorithm::kMultiBfs;
}

Eigen::MatrixXd GeodesicDistances(const Graph& graph, std::span<const StateId> centers,
                                  const GeodesicDistanceOptions& options) {
  options.Validate();
  const auto n = static_cast<int>(graph.num_nodes());
  CheckCenters(centers, n, "GeodesicDistances");
  ShortestPathEngine::Options engine_options;
  engine_options.algorithm = options.ChooseEngine(graph, centers);
  engine_options.num_threads = options.num_threads;
  const bool symmetric = graph.is_symmetric();
  const Graph reversed = symmetric ? Graph() : graph.Reversed();
  auto engine = ShortestPathEngine::Create(symmetric ? graph : reversed, engine_options);
  const std::vector<NodeId> sources(centers.begin(), centers.end());
  const DistanceTable table = engine->ManyToAll(sources);
  const auto p = static_cast<Eigen::Index>(centers.size());
  Eigen::MatrixXd distances(n, p);
  for (Eigen::Index j = 0; j < p; ++j) {
    const auto row = table.Row(static_cast<std::size_t>(j));
    for (int s = 0; s < n; ++s) distances(s, j) = row[s];
  }
  return distances;
}

Eigen::MatrixXd EuclideanDistances(const Domain& domain, std::span<const StateId> centers) {
  const int n = domain.num_states();
  CheckCenters(centers, n, "EuclideanDistances");
  const Eigen::MatrixXd x = ScaledCoordinates(domain);
  const auto p = static_cast<Eigen::Index>(centers.size());
  Eigen::MatrixXd distances(n, p);
  for (Eigen::Index j = 0; j < p; ++j) {
    const Eigen::RowVectorXd c = x.row(centers[static_cast<std::size_t>(j)]);
    for (StateId s = 0; s < n; ++s) distances(s, j) = (x.row(s) - c).norm();
  }
  return distances;
}

std::int64_t KernelNeighbourhoods::size() const {
  std::int64_t total = 0;
  for (const auto& column : columns) total += static_cast<std::int64_t>(column.size());
  return total;
}

KernelNeighbourhoods GeodesicDistancesWithin(const Graph& graph, std::span<const StateId> centers,
                                             std::span<const double> radii,
                                             const GeodesicDistanceOptions& options) {
  options.Validate();
  const auto n = static_cast<int>(graph.num_nodes());
  CheckCenters(centers, n, "GeodesicDistancesWithin");
  CheckRadii(centers, radii, "GeodesicDistancesWithin");
  const bool symmetric = graph.is_symmetric();
  const Graph reversed = symmetric ? Graph() : graph.Reversed();
  const Graph& searched = symmetric ? graph : reversed;
  KernelNeighbourhoods out;
  out.num_states = n;
  out.columns.resize(centers.size());
  ParallelFor(
      centers.size(), options.num_threads,
      [&](std::size_t begin, std::size_t end) {
        BoundedSearch search(searched);
        for (std::size_t j = begin; j < end; ++j) {
          const auto reached = search.Run(centers[j], radii[j]);
          out.columns[j].assign(reached.begin(), reached.end());
        }
      },
      1);
  return out;
}

KernelNeighbourhoods EuclideanDistancesWithin(const Domain& domain,
                                              std::span<const StateId> centers,
                                              std::span<const double> radii) {
  const int n = domain.num_states();
  CheckCenters(centers, n, "EuclideanDistancesWithin");
  CheckRadii(centers, radii, "EuclideanDistancesWithin");
  const Eigen::MatrixXd x = ScaledCoordinates(domain);
  KernelNeighbourhoods out;
  out.num_states = n;
  out.columns.resize(centers.size());
  for (std::size_t j = 0; j < centers.size(); ++j) {
    const Eigen::RowVectorXd c = x.row(centers[j]);
    for (StateId s = 0; s < n; ++s) {
      const double d = (x.row(s) - c).norm();
      if (d <= radii[j]) out.columns[j].push_back({static_cast<NodeId>(s), d});
    }
  }
  return out;
}

}  // namespace ggk
