#pragma once
/// \file
/// k-nearest-neighbour graphs of random points, for benchmarks.

#include <cstdint>
#include <vector>

#include "ggk/core/memory_estimate.h"
#include "ggk/graph/graph.h"

namespace ggk {

struct KnnGraphOptions {
  /// Points drawn uniformly in the unit cube, >= 2.
  int num_points = 50000;
  /// Dimension d, in [1, 32].
  int dimension = 8;
  /// Neighbours per point, in [1, num_points - 1].
  int k = 8;
  std::uint64_t seed = 1;
  void Validate() const;
  /// What GenerateKnnGraph allocates: the points and their k-d tree, the n k edges and the
  /// graph's arcs (both ways); checked before the first point is drawn.
  MemoryEstimate Memory() const;
};

/// Connects every point with its k nearest neighbours (Euclidean weights), undirected. A k-d tree
/// (PointIndex, over nanoflann) finds the neighbours, O(n log n) for small d. When `points` is
/// given it receives the n x d coordinates, row-major.
Graph GenerateKnnGraph(const KnnGraphOptions& options, std::vector<double>* points = nullptr);

}  // namespace ggk
