#pragma once
/// \file
/// Geodesic Gaussian kernels (paper Eq. 16).

#include <vector>

#include "ggk/bases/state_basis.h"
#include "ggk/graph/distance_table.h"
#include "ggk/graph/graph.h"
#include "ggk/graph/shortest_path_engine.h"

namespace ggk {

/// f_j(s) = exp(-SP(s, c_j)^2 / (2 sigma^2)), SP the shortest-path distance from s to c_j on the
/// graph (node = state). Unreachable states give exactly 0 (exp(-inf)). The distances come from
/// one many-to-all query from the centers (on the reversed graph when the graph is directed, so
/// that SP is measured toward the center). Complexity: p shortest-path queries plus O(n p).
class GeodesicGaussianBasis final : public StateBasis {
 public:
  struct Options {
    /// Kernel width sigma, finite and > 0.
    double sigma = 5.0;
    /// Engine of the distance queries. Default: BFS when every weight is 1, else the binary heap.
    bool automatic_engine = true;
    ShortestPathAlgorithm engine = ShortestPathAlgorithm::kBinaryHeap;
    /// Threads of the many-to-all query (0 = all hardware threads); results do not depend on it.
    /// 1 by default: experiments parallelise over trials instead.
    int num_threads = 1;
    void Validate() const;
  };

  /// \throws InvalidArgument for invalid options, no center, or a center out of range.
  GeodesicGaussianBasis(const Graph& graph, std::vector<StateId> centers, const Options& options);
  BasisType type() const override { return BasisType::kGeodesicGaussian; }
  double sigma() const { return options_.sigma; }
  /// SP(s, c_j) as a p x n table (row j = center j).
  const DistanceTable& distances() const { return distances_; }

 private:
  Options options_;
  DistanceTable distances_;
};

}  // namespace ggk
