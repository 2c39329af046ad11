#pragma once
/// \file
/// Shortest paths within a radius: the neighbourhood search behind compact-support kernels.

#include <span>
#include <vector>

#include "ggk/graph/binary_heap.h"
#include "ggk/graph/graph.h"
#include "ggk/graph/query_stats.h"

namespace ggk {

/// Dijkstra from one source that stops once the smallest tentative distance exceeds a radius,
/// so a query costs only the neighbourhood it reaches, not the graph. The distances of the nodes
/// it returns are bit-identical to a full one-to-all query's (a node is returned once it is
/// settled, and Dijkstra's settled labels do not depend on where the search stops). A per-thread
/// object: owns its workspace (labels, heap) sized once for the graph and resets only the nodes a
/// query touched. Not thread-safe: one per thread.
class BoundedSearch {
 public:
  /// A node within the radius and its distance from the source.
  struct Reached {
    NodeId node;
    double distance;
  };

  /// `graph` must outlive the search; its weights must be >= 0 (Graph's invariant).
  explicit BoundedSearch(const Graph& graph);

  /// Every node v with SP(source, v) <= radius (source included), in the order Dijkstra settles
  /// them (non-decreasing distance). The span is valid until the next Run.
  /// \throws InvalidArgument when source is out of range or radius is negative or NaN.
  std::span<const Reached> Run(NodeId source, double radius);

  /// Nodes settled and arcs relaxed since construction (the work of every Run).
  const QueryStats& stats() const { return stats_; }

 private:
  const Graph& graph_;
  std::vector<double> dist_;
  std::vector<NodeId> touched_;
  BinaryHeap heap_;
  std::vector<Reached> reached_;
  QueryStats stats_;
};

}  // namespace ggk
