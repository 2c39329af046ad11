#pragma once
/// \file
/// State bases: p functions on the n states of a discrete domain (paper sections 3-4).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/core/enum_names.h"
#include "ggk/core/types.h"

namespace ggk {

/// The four families the paper compares (Figure 2).
/// - kOrdinaryGaussian (OGK, Eq. 12): Gaussians of the Euclidean distance between coordinates.
/// - kGeodesicGaussian (GGK, Eq. 16): Gaussians of the shortest-path distance on the graph.
/// - kLaplacianEigen (GLE): the smoothest eigenvectors of the graph Laplacian.
/// - kDiffusionWavelet (DW): Coifman-Maggioni diffusion wavelets, the most global first.
/// - kTabular: one indicator per state (p = n), the exact-representation baseline.
/// The bases researchers compare with (issue 35, peer_basis_spec.h), functions of a state's
/// coordinates scaled into a box: on continuous states directly, on finite domains at each
/// state's Coordinates (CoordinateBasis).
/// - kFourier: cos(pi c . x~) (Konidaris, Osentoski and Thomas 2011).
/// - kTileCoding: T offset tilings, one binary feature per tile (tiles3), sparse.
/// - kPolynomial: monomials of total degree at most n.
/// - kRbfGrid: Gaussians on a regular grid of centers, with a constant.
enum class BasisType {
  kOrdinaryGaussian,
  kGeodesicGaussian,
  kLaplacianEigen,
  kDiffusionWavelet,
  kTabular,
  kFourier,
  kTileCoding,
  kPolynomial,
  kRbfGrid
};
/// The names of BasisType, in the order the command line and configs list them.
inline constexpr std::array<EnumName<BasisType>, 9> kBasisTypeNames = {{
    {BasisType::kOrdinaryGaussian, "ogk"},
    {BasisType::kGeodesicGaussian, "ggk"},
    {BasisType::kLaplacianEigen, "gle"},
    {BasisType::kDiffusionWavelet, "dw"},
    {BasisType::kTabular, "tabular"},
    {BasisType::kFourier, "fourier"},
    {BasisType::kTileCoding, "tiles"},
    {BasisType::kPolynomial, "poly"},
    {BasisType::kRbfGrid, "rbf-grid"},
}};

/// "ogk", "ggk", "gle", "dw", "tabular", "fourier", "tiles", "poly", "rbf-grid".
std::string ToString(BasisType type);
BasisType BasisTypeFromString(std::string_view text);

/// Row-major sparse values: row s holds the non-zero f_j(s).
using SparseBasisValues = Eigen::SparseMatrix<double, Eigen::RowMajor>;

/// A basis evaluated on every state: f_j(s) for all s and j, an n x p table computed once at
/// construction and never recomputed (LSPI reuses it across iterations). Dense bases (OGK and
/// GGK with full support, GLE, DW) store it as a dense matrix; sparse bases (tabular, OGK and
/// GGK with a compact support) as a row-major sparse matrix, so that memory and every product
/// downstream scale with the non-zeros, not with n p. Immutable; safe to share between threads.
class StateBasis {
 public:
  virtual ~StateBasis() = default;
  virtual BasisType type() const = 0;

  /// n.
  int num_states() const {
    return static_cast<int>(sparse_ ? sparse_values_.rows() : values_.rows());
  }
  /// p.
  int num_features() const {
    return static_cast<int>(sparse_ ? sparse_values_.cols() : values_.cols());
  }
  /// Whether the values are stored sparse (sparse_values()) rather than dense (values()).
  bool is_sparse() const { return sparse_; }
  /// The n x p values of a dense basis.
  /// \pre !is_sparse() (checked): use Row, Value or DenseValues for either layout.
  const Eigen::MatrixXd& values() const;
  /// The n x p values of a sparse basis (row-major, compressed).
  /// \pre is_sparse() (checked).
  const SparseBasisValues& sparse_values() const;
  /// f_j(s), in either layout.
  double Value(StateId s, int j) const;
  /// The p values f_.(s), in either layout.
  Eigen::VectorXd Row(StateId s) const;
  /// A dense n x p copy, in either layout (n p doubles: for small bases, tests and exports).
  Eigen::MatrixXd DenseValues() const;
  /// Stored entries: n p for a dense basis, the non-zeros for a sparse one.
  std::int64_t num_nonzeros() const;
  /// Kernel centers (OGK, GGK), in feature order; empty for GLE and DW.
  const std::vector<StateId>& centers() const { return centers_; }

 protected:
  StateBasis() = default;
  /// Dense bases fill values_; sparse ones call SetSparseValues once in their constructor.
  Eigen::MatrixXd values_;
  void SetSparseValues(SparseBasisValues values);
  std::vector<StateId> centers_;

 private:
  bool sparse_ = false;
  SparseBasisValues sparse_values_;
};

}  // namespace ggk
