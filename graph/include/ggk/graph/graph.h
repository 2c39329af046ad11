#pragma once
/// \file
/// Compressed sparse row graph with 32-bit node ids and double weights.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace ggk {

/// Node id of a Graph, 0-based.
using NodeId = std::uint32_t;
/// "No node", for example as a missing target.
inline constexpr NodeId kNoNode = std::numeric_limits<NodeId>::max();

/// One weighted arc tail -> head.
struct Arc {
  NodeId tail = 0;
  NodeId head = 0;
  double weight = 1.0;
};

/// Directed graph in CSR form: the arcs leaving u are heads()[offsets()[u] .. offsets()[u + 1]),
/// sorted by head, with weights() alongside. An undirected graph stores both arcs of every edge.
///
/// Validated once at construction: ids in range, weights finite and >= 0 (zero allowed), at most
/// 2^32 - 1 arcs. Self-loops are dropped and parallel arcs merged into one with the smallest
/// weight. Immutable afterwards and safe to share between threads.
class Graph {
 public:
  /// An empty graph without nodes.
  Graph() : offsets_(1, 0) {}

  /// Builds a directed graph with arcs exactly as given (after merging and dropping self-loops).
  /// \param source names the input in error messages (for example a file name).
  /// \throws InvalidArgument naming the arc index, tail, head and weight when an id is out of
  ///   range or a weight is negative or not finite, and naming the largest weight when it times
  ///   (nodes - 1) exceeds the double range (a path length could overflow).
  /// Complexity O(n + m log m).
  static Graph Directed(NodeId num_nodes, std::vector<Arc> arcs,
                        const std::string& source = "graph");
  /// Builds an undirected graph: every arc is stored in both directions.
  static Graph Undirected(NodeId num_nodes, std::vector<Arc> edges,
                          const std::string& source = "graph");

  NodeId num_nodes() const { return static_cast<NodeId>(offsets_.size() - 1); }
  std::size_t num_arcs() const { return heads_.size(); }

  /// Heads of the arcs leaving u, ascending.
  std::span<const NodeId> Neighbors(NodeId u) const {
    return {heads_.data() + offsets_[u], heads_.data() + offsets_[u + 1]};
  }
  /// Weights of the arcs leaving u, aligned with Neighbors(u).
  std::span<const double> Weights(NodeId u) const {
    return {weights_.data() + offsets_[u], weights_.data() + offsets_[u + 1]};
  }
  std::size_t degree(NodeId u) const { return offsets_[u + 1] - offsets_[u]; }

  const std::vector<std::uint32_t>& offsets() const { return offsets_; }
  const std::vector<NodeId>& heads() const { return heads_; }
  const std::vector<double>& weights() const { return weights_; }

  /// True when every arc has weight exactly 1 (BFS applies).
  bool has_unit_weights() const { return unit_weights_; }
  /// True when every arc u -> v has the arc v -> u with the same weight.
  bool is_symmetric() const;
  /// The graph with every arc reversed.
  Graph Reversed() const;
  /// All arcs in CSR order.
  std::vector<Arc> arcs() const;
  /// Bytes held by the CSR arrays.
  std::size_t memory_bytes() const;

  friend bool operator==(const Graph& a, const Graph& b) {
    return a.offsets_ == b.offsets_ && a.heads_ == b.heads_ && a.weights_ == b.weights_;
  }

 private:
  std::vector<std::uint32_t> offsets_;
  std::vector<NodeId> heads_;
  std::vector<double> weights_;
  bool unit_weights_ = true;
};

}  // namespace ggk
