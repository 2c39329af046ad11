#pragma once
/// \file
/// Weakly connected components of a graph (arcs taken in both directions).

#include <vector>

#include "ggk/graph/graph.h"

namespace ggk {

/// The component of every node (0, 1, ... in order of each component's lowest node) and, in
/// `sizes` when given, the number of nodes of each. O(n + m).
std::vector<int> ComponentLabels(const Graph& graph, std::vector<int>* sizes = nullptr);

}  // namespace ggk
