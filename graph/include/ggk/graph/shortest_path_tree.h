#pragma once
/// \file
/// Shortest-path trees and routes recovered from one-to-all distances, for every engine alike
/// (`ggk sp --paths`): no engine has to record predecessors while it searches.

#include <span>
#include <vector>

#include "ggk/graph/graph.h"

namespace ggk {

/// The predecessor of every node reached from `source` in a shortest-path tree: a search from
/// the source along tight arcs u -> v (distances[u] + w(u, v) == distances[v], exactly as every
/// engine computes d(v)), first-in first-out and in CSR order, gives each node the first tight
/// arc that reaches it. kNoNode for the source and for unreachable nodes (distance +infinity).
/// Zero-weight cycles cannot make the tree cyclic.
/// \throws InvalidArgument when distances has the wrong size, the source's distance is not 0, or
///   a reached node has no tight path from the source (the distances are not this graph's).
/// Complexity O(n + m).
std::vector<NodeId> TreeFromDistances(const Graph& graph, std::span<const double> distances,
                                      NodeId source);

/// The nodes source, ..., target along `predecessors` (TreeFromDistances's), or an empty vector
/// when the target was not reached. \throws InvalidArgument for ids out of range or a
/// predecessor chain that does not end at the source.
std::vector<NodeId> PathTo(std::span<const NodeId> predecessors, NodeId source, NodeId target);

}  // namespace ggk
