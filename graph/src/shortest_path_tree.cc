#include "ggk/graph/shortest_path_tree.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/error.h"

namespace ggk {

std::vector<NodeId> TreeFromDistances(const Graph& graph, std::span<const double> distances,
                                      NodeId source) {
  const NodeId n = graph.num_nodes();
  if (distances.size() != n) {
    throw InvalidArgument(fmt::format("TreeFromDistances: {} distances for a graph of {} nodes",
                                      distances.size(), n));
  }
  if (source >= n || distances[source] != 0.0) {
    throw InvalidArgument(
        fmt::format("TreeFromDistances: source {} must be a node with distance 0", source));
  }
  std::vector<NodeId> predecessor(n, kNoNode);
  std::vector<char> reached(n, 0);
  std::vector<NodeId> queue = {source};
  reached[source] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const NodeId u = queue[head];
    const auto heads = graph.Neighbors(u);
    const auto weights = graph.Weights(u);
    for (std::size_t k = 0; k < heads.size(); ++k) {
      const NodeId v = heads[k];
      if (reached[v] || distances[u] + weights[k] != distances[v]) continue;
      reached[v] = 1;
      predecessor[v] = u;
      queue.push_back(v);
    }
  }
  for (NodeId v = 0; v < n; ++v) {
    if (!reached[v] && std::isfinite(distances[v])) {
      throw InvalidArgument(fmt::format(
          "TreeFromDistances: node {} has distance {} but no tight path from source {}: the "
          "distances are not this graph's",
          v, distances[v], source));
    }
  }
  return predecessor;
}

std::vector<NodeId> PathTo(std::span<const NodeId> predecessors, NodeId source, NodeId target) {
  const std::size_t n = predecessors.size();
  if (source >= n || target >= n) {
    throw InvalidArgument(
        fmt::format("PathTo: source {} or target {} is outside [0, {})", source, target, n));
  }
  std::vector<NodeId> path = {target};
  for (NodeId v = target; v != source; v = predecessors[v]) {
    if (predecessors[v] == kNoNode) {
      if (v == target) return {};  // not reached
      throw InvalidArgument(fmt::format("PathTo: the chain from {} stops at {}", target, v));
    }
    if (path.size() > n) {
      throw InvalidArgument(fmt::format("PathTo: the chain from {} has a cycle", target));
    }
    path.push_back(predecessors[v]);
  }
  return {path.rbegin(), path.rend()};
}

}  // namespace ggk
