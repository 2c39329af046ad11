#include "ggk/bases/kernel_distances.h"

#include <fmt/format.h>

#include <vector>

#include "ggk/core/error.h"

namespace ggk {
namespace {
void CheckCenters(std::span<const StateId> centers, std::int64_t n, const char* what) {
  for (StateId c : centers) {
    if (c < 0 || c >= n)
      throw InvalidArgument(fmt::format("{}: center {} is outside [0, {})", what, c, n));
  }
}
}  // namespace

void GeodesicDistanceOptions::Validate() const {
  if (num_threads < 0) {
    throw InvalidArgument(
        fmt::format("GeodesicGaussianBasis: num_threads = {} must be >= 0", num_threads));
  }
}

ShortestPathAlgorithm GeodesicDistanceOptions::ChooseEngine(const Graph& graph) const {
  if (!automatic_engine) return engine;
  return graph.has_unit_weights() ? ShortestPathAlgorithm::kBfs
                                  : ShortestPathAlgorithm::kBinaryHeap;
}

Eigen::MatrixXd GeodesicDistances(const Graph& graph, std::span<const StateId> centers,
                                  const GeodesicDistanceOptions& options) {
  options.Validate();
  const auto n = static_cast<int>(graph.num_nodes());
  CheckCenters(centers, n, "GeodesicDistances");
  ShortestPathEngine::Options engine_options;
  engine_options.algorithm = options.ChooseEngine(graph);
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
  Eigen::MatrixXd x(n, domain.coordinate_dimension());
  // In move units (Domain::coordinate_unit), so that sigma means the same for OGK and GGK.
  const double unit = domain.coordinate_unit();
  for (StateId s = 0; s < n; ++s) x.row(s) = domain.Coordinates(s).transpose() / unit;
  const auto p = static_cast<Eigen::Index>(centers.size());
  Eigen::MatrixXd distances(n, p);
  for (Eigen::Index j = 0; j < p; ++j) {
    const Eigen::RowVectorXd c = x.row(centers[static_cast<std::size_t>(j)]);
    for (StateId s = 0; s < n; ++s) distances(s, j) = (x.row(s) - c).norm();
  }
  return distances;
}

}  // namespace ggk
