#pragma once
// Graph test helpers: seeded random graphs and the Floyd-Warshall oracle.

#include <limits>
#include <vector>

#include "ggk/core/random.h"
#include "ggk/graph/graph.h"

namespace ggk::testing {

struct RandomGraphSpec {
  NodeId num_nodes = 10;
  std::size_t num_arcs = 20;
  bool directed = true;
  /// Integer weights in [0, max_weight]; 0 gives zero-weight arcs. Ignored when unit.
  int max_weight = 20;
  bool unit = false;
};

/// Arcs with random ends (self-loops and duplicates included on purpose) and integer weights, so
/// that every sum is exact in double precision.
inline std::vector<Arc> RandomArcs(const RandomGraphSpec& spec, Rng& rng) {
  std::vector<Arc> arcs;
  for (std::size_t i = 0; i < spec.num_arcs && spec.num_nodes > 0; ++i) {
    const auto u = static_cast<NodeId>(rng.UniformInt(spec.num_nodes));
    const auto v = static_cast<NodeId>(rng.UniformInt(spec.num_nodes));
    const double w = spec.unit ? 1.0 : static_cast<double>(rng.UniformInt(spec.max_weight + 1));
    arcs.push_back({u, v, w});
  }
  return arcs;
}

inline Graph RandomGraph(const RandomGraphSpec& spec, Rng& rng) {
  std::vector<Arc> arcs = RandomArcs(spec, rng);
  return spec.directed ? Graph::Directed(spec.num_nodes, std::move(arcs))
                       : Graph::Undirected(spec.num_nodes, std::move(arcs));
}

/// All-pairs distances by Floyd-Warshall on the raw arc list (self-loops and duplicates included,
/// so the oracle does not share Graph's merging). Row-major n x n, +infinity when unreachable.
inline std::vector<double> FloydWarshall(NodeId n, const std::vector<Arc>& arcs, bool directed) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(static_cast<std::size_t>(n) * n, inf);
  for (NodeId v = 0; v < n; ++v) d[static_cast<std::size_t>(v) * n + v] = 0.0;
  for (const Arc& a : arcs) {
    double& x = d[static_cast<std::size_t>(a.tail) * n + a.head];
    x = std::min(x, a.weight);
    if (!directed) {
      double& y = d[static_cast<std::size_t>(a.head) * n + a.tail];
      y = std::min(y, a.weight);
    }
  }
  for (NodeId k = 0; k < n; ++k) {
    for (NodeId i = 0; i < n; ++i) {
      const double dik = d[static_cast<std::size_t>(i) * n + k];
      if (dik == inf) continue;
      for (NodeId j = 0; j < n; ++j) {
        const double via = dik + d[static_cast<std::size_t>(k) * n + j];
        double& dij = d[static_cast<std::size_t>(i) * n + j];
        if (via < dij) dij = via;
      }
    }
  }
  return d;
}

}  // namespace ggk::testing
