#pragma once
/// \file
/// One entry point that builds any basis family from options (used by the CLI and experiments).

#include <memory>

#include "ggk/bases/center_selection.h"
#include "ggk/bases/diffusion_wavelet_basis.h"
#include "ggk/bases/geodesic_gaussian_basis.h"
#include "ggk/bases/laplacian_eigen_basis.h"
#include "ggk/bases/peer_basis_spec.h"
#include "ggk/bases/state_basis.h"
#include "ggk/core/domain.h"
#include "ggk/core/memory_estimate.h"
#include "ggk/core/number_rule.h"
#include "ggk/core/random.h"
#include "ggk/graph/graph.h"

namespace ggk {

struct BasisOptions {
  /// The rule of p as a user sets it (the config's kernels, --kernels); tabular takes p = n.
  static constexpr NumberRule kKernelsRule{1, 100000, false, false, true};

  BasisType type = BasisType::kGeodesicGaussian;
  /// p: kernels (OGK, GGK) or eigenvectors / wavelets (GLE, DW), kKernelsRule (tabular: n).
  int num_features = 10;
  /// Kernel width of OGK and GGK, kKernelWidthRule.
  double sigma = 5.0;
  /// Compact support C of OGK and GGK (> 0): kernels are 0 beyond C sigma and the basis is
  /// sparse. kFullSupport (default): never cut. Other families refuse a finite C.
  double support = kFullSupport;
  /// Kernel centers (OGK, GGK); num_centers is taken from num_features.
  CenterOptions centers;
  /// GGK engine and threads (sigma above wins over ggk.sigma).
  GeodesicGaussianBasis::Options ggk;
  /// GLE options (num_features above wins).
  LaplacianEigenBasis::Options gle;
  /// DW options (num_features above wins).
  DiffusionWaveletBasis::Options dw;
  /// Fourier, tile coding, polynomial and RBF-grid parameters (type above must equal
  /// peer.type); p follows from them, num_features is unused.
  PeerBasisSpec peer;
  /// Throws InvalidArgument naming the field, value and rule.
  void Validate() const;
  /// Whether the basis is stored sparse: tabular, tile coding, or a kernel basis with a compact
  /// support.
  bool sparse() const {
    return type == BasisType::kTabular || type == BasisType::kTileCoding || support != kFullSupport;
  }
  /// p on a domain whose coordinates have `dimension` components: num_features, or the peer
  /// family's count.
  double FunctionCount(int dimension) const;
  /// The memory of the basis on `num_states` states with coordinates of `dimension` components:
  /// n x p doubles when dense; tile coding's T entries per state; for other sparse bases
  /// (tabular, a compact support) one entry per state, a lower bound.
  MemoryEstimate Memory(double num_states, int dimension) const;
};

/// Builds the basis of `options.type` on `graph` (one node per state of `domain`). Random center
/// choices draw from `rng`.
std::unique_ptr<StateBasis> CreateStateBasis(const BasisOptions& options, const Domain& domain,
                                             const Graph& graph, Rng& rng);

}  // namespace ggk
