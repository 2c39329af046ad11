#pragma once
/// \file
/// Distances from every state to each kernel center, in the one layout every Gaussian kernel
/// uses: an n x p matrix, column j the distances to center j, +infinity when unreachable.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "ggk/core/domain.h"
#include "ggk/graph/bounded_search.h"
#include "ggk/graph/graph.h"
#include "ggk/graph/shortest_path_engine.h"

namespace ggk {

/// How GeodesicDistances chooses and runs its shortest-path engine.
struct GeodesicDistanceOptions {
  /// The automatic choice needs at least this many centers for multi-source BFS.
  static constexpr int kMultiBfsMinCenters = 32;
  /// ... and at most this eccentricity of the first center.
  static constexpr int kMultiBfsMaxEccentricity = 24;

  /// Default: on unit weights multi-source BFS where it is faster (ChooseEngine), else BFS; on
  /// other weights the binary heap.
  bool automatic_engine = true;
  ShortestPathAlgorithm engine = ShortestPathAlgorithm::kBinaryHeap;
  /// Threads of the many-to-all query (0 = all hardware threads); results do not depend on it.
  int num_threads = 1;
  /// \throws InvalidArgument when num_threads < 0.
  void Validate() const;
  /// The engine these options run on `graph` for `centers`. Automatic: on a graph whose weights
  /// are all 1, kMultiBfs when the graph is symmetric, there are at least kMultiBfsMinCenters
  /// centers and a search from the first center ends within kMultiBfsMaxEccentricity levels
  /// (the waves of the batch then overlap; measured 1.4-2.8x faster than single searches at 64
  /// centers, and 0.24-0.96x on graphs of larger eccentricity, docs/graph.md), else kBfs; on
  /// other weights kBinaryHeap. The probe search costs at most one BFS.
  ShortestPathAlgorithm ChooseEngine(const Graph& graph, std::span<const StateId> centers) const;
};

/// SP(s, c_j): the shortest-path distance from each node s to each center c_j (paper Eq. 16),
/// from one many-to-all query from the centers, on the reversed graph when the graph is directed
/// (so that SP is measured toward the center). Complexity: p shortest-path queries plus O(n p).
/// \throws InvalidArgument for a center out of range.
Eigen::MatrixXd GeodesicDistances(const Graph& graph, std::span<const StateId> centers,
                                  const GeodesicDistanceOptions& options);

/// ED(s, c_j): the Euclidean distance between the coordinates of each state and each center, in
/// move units (Domain::coordinate_unit),
/// (paper Eqs. 12-13). Complexity O(n p d).
/// \throws InvalidArgument for a center out of range.
Eigen::MatrixXd EuclideanDistances(const Domain& domain, std::span<const StateId> centers);

/// Distances cut at a radius per center, the layout of compact-support kernels: columns[j]
/// lists every state s with D(s, c_j) <= radii[j] and D(s, c_j), in increasing distance for
/// shortest paths and increasing state id for Euclidean distances. Memory and time follow the
/// neighbourhoods, not n p.
struct KernelNeighbourhoods {
  int num_states = 0;
  std::vector<std::vector<BoundedSearch::Reached>> columns;
  /// Entries over all columns.
  std::int64_t size() const;
};

/// GeodesicDistances cut at radii[j] for center j: one BoundedSearch per center (on the reversed
/// graph when the graph is directed), so each center costs only its neighbourhood. The kept
/// distances are bit-identical to GeodesicDistances'. Centers are spread over
/// options.num_threads threads; the result does not depend on it.
/// \throws InvalidArgument for a center out of range, sizes that disagree or a radius < 0.
KernelNeighbourhoods GeodesicDistancesWithin(const Graph& graph, std::span<const StateId> centers,
                                             std::span<const double> radii,
                                             const GeodesicDistanceOptions& options);

/// EuclideanDistances cut at radii[j] for center j (the same arithmetic, so the kept values are
/// bit-identical). Complexity O(n p d) time, O(kept) memory.
/// \throws InvalidArgument for a center out of range, sizes that disagree or a radius < 0.
KernelNeighbourhoods EuclideanDistancesWithin(const Domain& domain,
                                              std::span<const StateId> centers,
                                              std::span<const double> radii);

}  // namespace ggk
