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

Graph BuildSampleGraph(const SampleSet& samples, StateId num_states, bool directed) {
  if (num_states < 1) {
    throw InvalidArgument(fmt::format("num_states {} must be at least 1", num_states));
  }
  std::vector<Arc> arcs;
  arcs.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& x = samples[i];
    if (x.s < 0 || x.s >= num_states || x.s_next < 0 || x.s_next >= num_states) {
      throw InvalidArgument(fmt::format("sample {}: states {} -> {} are not both in [0, {})", i,
                                        x.s, x.s_next, num_states));
    }
    if (x.s != x.s_next)
      arcs.push_back({static_cast<NodeId>(x.s), static_cast<NodeId>(x.s_next), 1.0});
  }
  const auto n = static_cast<NodeId>(num_states);
  return directed ? Graph::Directed(n, std::move(arcs), "samples")
                  : Graph::Undirected(n, std::move(arcs), "samples");
}

}  // namespace ggk
