#include "ggk/graph/sample_graph.h"

#include <fmt/format.h>

#include "ggk/core/error.h"

namespace ggk {

std::string ToString(EdgeWeights weights) { return EnumToString(kEdgeWeightsNames, weights); }

EdgeWeights EdgeWeightsFromString(std::string_view text) {
  return EnumFromString(kEdgeWeightsNames, text, "edge weights");
}

Graph BuildSampleGraph(const SampleSet& samples, const Domain& domain,
                       const SampleGraphOptions& options) {
  samples.Validate(domain);
  std::vector<Arc> arcs;
  arcs.reserve(samples.size());
  for (const Sample& x : samples) {
    if (x.s == x.s_next) continue;
    double w = 1.0;
    if (options.weights == EdgeWeights::kEuclidean) {
      w = (domain.Coordinates(x.s) - domain.Coordinates(x.s_next)).norm() /
          domain.coordinate_unit();
    }
    arcs.push_back({static_cast<NodeId>(x.s), static_cast<NodeId>(x.s_next), w});
  }
  const auto n = static_cast<NodeId>(domain.num_states());
  return options.directed ? Graph::Directed(n, std::move(arcs), domain.name())
                          : Graph::Undirected(n, std::move(arcs), domain.name());
}

}  // namespace ggk
