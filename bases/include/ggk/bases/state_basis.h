#pragma once
/// \file
/// State bases: p functions on the n states of a discrete domain (paper sections 3-4).

#include <Eigen/Core>
#include <array>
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
enum class BasisType {
  kOrdinaryGaussian,
  kGeodesicGaussian,
  kLaplacianEigen,
  kDiffusionWavelet,
  kTabular
};
/// The names of BasisType, in the order the command line and configs list them.
inline constexpr std::array<EnumName<BasisType>, 5> kBasisTypeNames = {{
    {BasisType::kOrdinaryGaussian, "ogk"},
    {BasisType::kGeodesicGaussian, "ggk"},
    {BasisType::kLaplacianEigen, "gle"},
    {BasisType::kDiffusionWavelet, "dw"},
    {BasisType::kTabular, "tabular"},
}};

/// "ogk", "ggk", "gle", "dw", "tabular".
std::string ToString(BasisType type);
BasisType BasisTypeFromString(std::string_view text);

/// A basis evaluated on every state: values()(s, j) = f_j(s), an n x p matrix computed once at
/// construction and never recomputed (LSPI reuses it across iterations). Immutable; safe to share
/// between threads.
class StateBasis {
 public:
  virtual ~StateBasis() = default;
  virtual BasisType type() const = 0;

  int num_states() const { return static_cast<int>(values_.rows()); }
  /// p.
  int num_features() const { return static_cast<int>(values_.cols()); }
  /// n x p values.
  const Eigen::MatrixXd& values() const { return values_; }
  /// Kernel centers (OGK, GGK), in feature order; empty for GLE and DW.
  const std::vector<StateId>& centers() const { return centers_; }

 protected:
  StateBasis() = default;
  Eigen::MatrixXd values_;
  std::vector<StateId> centers_;
};

}  // namespace ggk
