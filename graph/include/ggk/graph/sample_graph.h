#pragma once
/// \file
/// The graph that sampled transitions induce (paper section 3.2).

#include <array>
#include <string>
#include <string_view>

#include "ggk/core/domain.h"
#include "ggk/core/enum_names.h"
#include "ggk/core/sample_set.h"
#include "ggk/graph/graph.h"
#include "ggk/graph/graph_method.h"

namespace ggk {

/// Edge weights of a sample graph: 1 (mazes, robot arm) or the Euclidean distance between the
/// states' coordinates (Khepera).
enum class EdgeWeights { kUnit, kEuclidean };
/// The names of EdgeWeights, in the order the command line and configs list them.
inline constexpr std::array<EnumName<EdgeWeights>, 2> kEdgeWeightsNames = {{
    {EdgeWeights::kUnit, "unit"},
    {EdgeWeights::kEuclidean, "euclidean"},
}};
std::string ToString(EdgeWeights weights);
/// Parses "unit" or "euclidean".
EdgeWeights EdgeWeightsFromString(std::string_view text);

struct SampleGraphOptions {
  EdgeWeights weights = EdgeWeights::kUnit;
  /// The paper's graphs are undirected (an observed s -> s' gives both arcs); true keeps only the
  /// observed direction.
  bool directed = false;
  /// Which observed transitions become edges, and their weights (naive: all, as the paper).
  GraphMethod method;
};

/// One node per domain state (unvisited states are isolated nodes), an edge for every observed
/// transition s -> s' with s != s' that `options.method` keeps (directed: only the observed
/// directions of a kept edge). \throws InvalidArgument when a sample does not fit the domain.
Graph BuildSampleGraph(const SampleSet& samples, const Domain& domain,
                       const SampleGraphOptions& options = SampleGraphOptions());

/// The same graph with unit weights for samples without a domain: `num_states` nodes, an edge
/// for every observed s -> s' with s != s' (both arcs unless `directed`).
/// \throws InvalidArgument naming the sample whose state is outside [0, num_states).
Graph BuildSampleGraph(const SampleSet& samples, StateId num_states, bool directed = false);

}  // namespace ggk
