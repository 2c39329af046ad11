#pragma once
/// \file
/// Geodesic Gaussian kernels (paper Eq. 16).

#include <vector>

#include "ggk/bases/gaussian_kernel_basis.h"
#include "ggk/bases/kernel_distances.h"
#include "ggk/graph/graph.h"
#include "ggk/graph/shortest_path_engine.h"

namespace ggk {

/// f_j(s) = exp(-SP(s, c_j)^2 / (2 sigma^2)), SP the shortest-path distance from s to c_j on the
/// graph (node = state): a GaussianKernelBasis on GeodesicDistances with one width. Unreachable
/// states give exactly 0. Complexity: p shortest-path queries plus O(n p); with a compact support,
/// p searches within C sigma and O(kept entries).
class GeodesicGaussianBasis final : public GaussianKernelBasis {
 public:
  struct Options {
    /// Kernel width sigma, in [kMinKernelWidth, kMaxKernelWidth].
    double sigma = 5.0;
    /// Compact support C > 0: kernels are 0 beyond C sigma along the graph and each center's
    /// search stops there (GeodesicDistancesWithin), so the basis is sparse and costs only the
    /// centers' neighbourhoods. kFullSupport (default, the paper's kernels): never cut.
    double support = kFullSupport;
    /// Engine of the distance queries. Default: BFS when every weight is 1, else the binary heap.
    bool automatic_engine = true;
    ShortestPathAlgorithm engine = ShortestPathAlgorithm::kBinaryHeap;
    /// Threads of the many-to-all query (0 = all hardware threads); results do not depend on it.
    /// 1 by default: experiments parallelise over trials instead.
    int num_threads = 1;
    void Validate() const;
    GeodesicDistanceOptions distances() const { return {automatic_engine, engine, num_threads}; }
  };

  /// \throws InvalidArgument for invalid options, no center, or a center out of range.
  GeodesicGaussianBasis(const Graph& graph, std::vector<StateId> centers, const Options& options);
  double sigma() const { return sigmas().front(); }
  /// The engine that measured the distances (the automatic choice, or Options::engine).
  ShortestPathAlgorithm engine() const { return engine_; }

 private:
  ShortestPathAlgorithm engine_;
};

}  // namespace ggk
