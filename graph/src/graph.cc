#include "ggk/graph/graph.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ggk/core/error.h"

namespace ggk {

Graph Graph::Directed(NodeId num_nodes, std::vector<Arc> arcs, const std::string& source) {
  if (num_nodes == kNoNode) {
    throw InvalidArgument(
        fmt::format("{}: {} nodes exceed the 32-bit id range", source, num_nodes));
  }
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    const Arc& arc = arcs[i];
    if (arc.tail >= num_nodes || arc.head >= num_nodes) {
      throw InvalidArgument(fmt::format("{}: arc {} ({} -> {}) has a node id outside [0, {})",
                                        source, i, arc.tail, arc.head, num_nodes));
    }
    if (!std::isfinite(arc.weight) || arc.weight < 0.0) {
      throw InvalidArgument(
          fmt::format("{}: arc {} ({} -> {}) has weight {}; weights must be finite and >= 0",
                      source, i, arc.tail, arc.head, arc.weight));
    }
  }
  std::erase_if(arcs, [](const Arc& a) { return a.tail == a.head; });
  // A shortest path has at most n - 1 arcs, so no path length overflows when the largest weight
  // times n - 1 is finite (issue 31: a sum of two weights of 1e308 read as "unreachable").
  double largest = 0.0;
  for (const Arc& arc : arcs) largest = std::max(largest, arc.weight);
  const double hops = num_nodes > 1 ? static_cast<double>(num_nodes - 1) : 1.0;
  if (largest > std::numeric_limits<double>::max() / hops) {
    throw InvalidArgument(fmt::format(
        "{}: weights up to {:g} over {} nodes could overflow a path length (the largest weight "
        "x (nodes - 1) must stay within {:g}); scale the weights down",
        source, largest, num_nodes, std::numeric_limits<double>::max()));
  }
  std::sort(arcs.begin(), arcs.end(), [](const Arc& a, const Arc& b) {
    if (a.tail != b.tail) return a.tail < b.tail;
    if (a.head != b.head) return a.head < b.head;
    return a.weight < b.weight;
  });
  // After sorting, the first of each run of parallel arcs has the smallest weight.
  arcs.erase(
      std::unique(arcs.begin(), arcs.end(),
                  [](const Arc& a, const Arc& b) { return a.tail == b.tail && a.head == b.head; }),
      arcs.end());
  if (arcs.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw InvalidArgument(
        fmt::format("{}: {} arcs exceed the 32-bit arc index range", source, arcs.size()));
  }
  Graph g;
  g.offsets_.assign(static_cast<std::size_t>(num_nodes) + 1, 0);
  g.heads_.resize(arcs.size());
  g.weights_.resize(arcs.size());
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    ++g.offsets_[arcs[i].tail + 1];
    g.heads_[i] = arcs[i].head;
    g.weights_[i] = arcs[i].weight;
    g.unit_weights_ = g.unit_weights_ && arcs[i].weight == 1.0;
  }
  for (std::size_t u = 0; u < num_nodes; ++u) g.offsets_[u + 1] += g.offsets_[u];
  return g;
}

Graph Graph::Undirected(NodeId num_nodes, std::vector<Arc> edges, const std::string& source) {
  const std::size_t m = edges.size();
  edges.reserve(2 * m);
  for (std::size_t i = 0; i < m; ++i)
    edges.push_back({edges[i].head, edges[i].tail, edges[i].weight});
  return Directed(num_nodes, std::move(edges), source);
}

bool Graph::is_symmetric() const { return Reversed() == *this; }

Graph Graph::Reversed() const {
  Graph r;
  const NodeId n = num_nodes();
  r.offsets_.assign(static_cast<std::size_t>(n) + 1, 0);
  r.heads_.resize(heads_.size());
  r.weights_.resize(weights_.size());
  r.unit_weights_ = unit_weights_;
  for (NodeId v : heads_) ++r.offsets_[v + 1];
  for (std::size_t u = 0; u < n; ++u) r.offsets_[u + 1] += r.offsets_[u];
  std::vector<std::uint32_t> fill(r.offsets_.begin(), r.offsets_.end() - 1);
  // Tails are visited in ascending order, so each reversed row comes out sorted by head.
  for (NodeId u = 0; u < n; ++u) {
    for (std::uint32_t k = offsets_[u]; k < offsets_[u + 1]; ++k) {
      const std::uint32_t slot = fill[heads_[k]]++;
      r.heads_[slot] = u;
      r.weights_[slot] = weights_[k];
    }
  }
  return r;
}

std::vector<Arc> Graph::arcs() const {
  std::vector<Arc> result;
  result.reserve(heads_.size());
  for (NodeId u = 0; u < num_nodes(); ++u) {
    for (std::uint32_t k = offsets_[u]; k < offsets_[u + 1]; ++k)
      result.push_back({u, heads_[k], weights_[k]});
  }
  return result;
}

std::size_t Graph::memory_bytes() const {
  return offsets_.size() * sizeof(std::uint32_t) + heads_.size() * sizeof(NodeId) +
         weights_.size() * sizeof(double);
}

}  // namespace ggk
