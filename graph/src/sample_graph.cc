#include "ggk/graph/sample_graph.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ggk/core/error.h"
#include "ggk/graph/edge_support.h"

namespace ggk {

std::string ToString(EdgeWeights weights) { return EnumToString(kEdgeWeightsNames, weights); }

EdgeWeights EdgeWeightsFromString(std::string_view text) {
  return EnumFromString(kEdgeWeightsNames, text, "edge weights");
}

Graph BuildSampleGraph(const SampleSet& samples, const Domain& domain,
                       const SampleGraphOptions& options) {
  std::vector<EdgeSupport> edges =
      SampleEdges(samples, domain, options.weights == EdgeWeights::kEuclidean);
  const auto n = static_cast<NodeId>(domain.num_states());
  const GraphMethod& method = options.method;
  if (method.kind == GraphMethod::Kind::kSplit) {
    throw InvalidArgument(
        "graph method split applies to continuous states' unit graphs; a finite domain's sample "
        "graph takes naive, min-count:K, min-share:Q, neg-log-p or prune:R[:K]");
  }
  if (method.kind == GraphMethod::Kind::kPrune) {
    // Distances in the graph of the well-supported edges: rare edges cannot vouch for each other.
    const std::vector<double> scores = ShortcutScores(
        EdgeGraph(n, edges, method.prune_below), edges, method.max_shortcut, method.prune_below);
    for (std::size_t i = 0; i < edges.size(); ++i) edges[i].supported_score = scores[i];
  } else if (method.kind == GraphMethod::Kind::kInverseCount && !edges.empty()) {
    std::vector<int> counts;
    counts.reserve(edges.size());
    for (const EdgeSupport& e : edges) counts.push_back(e.count());
    std::nth_element(counts.begin(), counts.begin() + counts.size() / 2, counts.end());
    const double median = counts[counts.size() / 2];
    for (EdgeSupport& e : edges) e.weight *= median / e.count();
  } else if (method.kind == GraphMethod::Kind::kNegLogP && !edges.empty()) {
    // -log p-hat, normalised by the median edge's so that a typical move keeps its weight.
    std::vector<double> cost;
    cost.reserve(edges.size());
    for (const EdgeSupport& e : edges) cost.push_back(-std::log(e.share));
    std::vector<double> sorted = cost;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (std::size_t i = 0; i < edges.size(); ++i) {
      // A share of 1 (the only move ever taken from a state) costs nothing: keep a floor so
      // that no edge has weight 0, at a hundredth of the median.
      const double scale = median > 0.0 ? std::max(cost[i] / median, 0.01) : 1.0;
      edges[i].weight *= scale;
    }
  }
  std::vector<EdgeSupport> kept;
  kept.reserve(edges.size());
  for (const EdgeSupport& e : edges) {
    bool keep = true;
    switch (method.kind) {
      case GraphMethod::Kind::kNaive:
      case GraphMethod::Kind::kNegLogP:
      case GraphMethod::Kind::kInverseCount:
      case GraphMethod::Kind::kSplit:
        break;
      case GraphMethod::Kind::kMinCount:
        keep = e.count() >= method.min_count;
        break;
      case GraphMethod::Kind::kMinShare:
        keep = e.share >= method.min_share;
        break;
      case GraphMethod::Kind::kPrune:
        keep = e.count() >= method.prune_below || !(e.supported_score > method.max_shortcut);
        break;
    }
    if (keep) kept.push_back(e);
  }
  if (!options.directed) {
    std::vector<Arc> arcs;
    arcs.reserve(kept.size());
    for (const EdgeSupport& e : kept) arcs.push_back({e.u, e.v, e.weight});
    return Graph::Undirected(n, std::move(arcs), domain.name());
  }
  std::vector<Arc> arcs;
  for (const EdgeSupport& e : kept) {
    if (e.count_uv > 0) arcs.push_back({e.u, e.v, e.weight});
    if (e.count_vu > 0) arcs.push_back({e.v, e.u, e.weight});
  }
  return Graph::Directed(n, std::move(arcs), domain.name());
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
