#include "ggk/graph/components.h"

#include <numeric>

namespace ggk {
namespace {

int Find(std::vector<int>& parent, int x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

}  // namespace

std::vector<int> ComponentLabels(const Graph& graph, std::vector<int>* sizes) {
  const auto n = static_cast<int>(graph.num_nodes());
  // Union-find over the arcs: direction does not matter for weak components.
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  for (int v = 0; v < n; ++v) {
    for (NodeId w : graph.Neighbors(static_cast<NodeId>(v))) {
      const int a = Find(parent, v);
      const int b = Find(parent, static_cast<int>(w));
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<int> label(static_cast<std::size_t>(n), -1);
  std::vector<int> root_label(static_cast<std::size_t>(n), -1);
  int next = 0;
  if (sizes != nullptr) sizes->clear();
  for (int v = 0; v < n; ++v) {
    const int r = Find(parent, v);
    if (root_label[r] < 0) {
      root_label[r] = next++;
      if (sizes != nullptr) sizes->push_back(0);
    }
    label[v] = root_label[r];
    if (sizes != nullptr) ++(*sizes)[label[v]];
  }
  return label;
}

}  // namespace ggk
