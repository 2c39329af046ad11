#include "ggk/bases/geodesic_gaussian_basis.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/error.h"
#include "kernel_checks.h"

namespace ggk {

void GeodesicGaussianBasis::Options::Validate() const {
  if (!(sigma > 0.0) || !std::isfinite(sigma)) {
    throw InvalidArgument(
        fmt::format("GeodesicGaussianBasis: sigma = {} must be finite and > 0", sigma));
  }
  if (num_threads < 0) {
    throw InvalidArgument(
        fmt::format("GeodesicGaussianBasis: num_threads = {} must be >= 0", num_threads));
  }
}

GeodesicGaussianBasis::GeodesicGaussianBasis(const Graph& graph, std::vector<StateId> centers,
                                             const Options& options)
    : options_(options) {
  options_.Validate();
  const auto n = static_cast<int>(graph.num_nodes());
  internal::CheckKernelArguments(centers, n, options_.sigma, "GeodesicGaussianBasis");
  centers_ = std::move(centers);
  ShortestPathEngine::Options engine_options;
  engine_options.algorithm = options_.automatic_engine
                                 ? (graph.has_unit_weights() ? ShortestPathAlgorithm::kBfs
                                                             : ShortestPathAlgorithm::kBinaryHeap)
                                 : options_.engine;
  engine_options.num_threads = options_.num_threads;
  auto engine = ShortestPathEngine::Create(engine_options);
  // SP(s, c) is the distance from s to c: on a directed graph, search from c on the reversed graph.
  const bool symmetric = graph.is_symmetric();
  const Graph reversed = symmetric ? Graph() : graph.Reversed();
  engine->Preprocess(symmetric ? graph : reversed);
  const std::vector<NodeId> sources(centers_.begin(), centers_.end());
  distances_ = engine->ManyToAll(sources);
  const int p = static_cast<int>(centers_.size());
  values_.resize(n, p);
  const double scale = 1.0 / (2.0 * options_.sigma * options_.sigma);
  for (int j = 0; j < p; ++j) {
    const auto row = distances_.Row(j);
    for (int s = 0; s < n; ++s)
      values_(s, j) = std::exp(-(row[s] * row[s]) * scale);  // exp(-inf) = 0
  }
}

}  // namespace ggk
