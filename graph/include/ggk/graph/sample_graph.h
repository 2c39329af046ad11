#pragma once
/// \file
/// The graph that sampled transitions induce (paper section 3.2).

#include <string>
#include <string_view>

#include "ggk/core/domain.h"
#include "ggk/core/sample_set.h"
#include "ggk/graph/graph.h"

namespace ggk {

/// Edge weights of a sample graph: 1 (mazes, robot arm) or the Euclidean distance between the
/// states' coordinates (Khepera).
enum class EdgeWeights { kUnit, kEuclidean };
std::string ToString(EdgeWeights weights);
/// Parses "unit" or "euclidean".
EdgeWeights EdgeWeightsFromString(std::string_view text);

struct SampleGraphOptions {
  EdgeWeights weights = EdgeWeights::kUnit;
  /// The paper's graphs are undirected (an observed s -> s' gives both arcs); true keeps only the
  /// observed direction.
  bool directed = false;
};

/// One node per domain state (unvisited states are isolated nodes), an edge for every observed
/// transition s -> s' with s != s'. \throws InvalidArgument when a sample does not fit the domain.
Graph BuildSampleGraph(const SampleSet& samples, const Domain& domain,
                       const SampleGraphOptions& options = SampleGraphOptions());

}  // namespace ggk
