#pragma once
/// \file
/// Gaussian kernels of a distance table: the one kernel formula of ggk (paper Eqs. 12-13 with
/// Euclidean distances, Eq. 16 with shortest paths), with one width per kernel.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "ggk/bases/kernel_distances.h"
#include "ggk/bases/state_basis.h"
#include "ggk/core/number_rule.h"

namespace ggk {

/// Widths a Gaussian kernel accepts. Inside them exp(-D^2 / (2 sigma^2)) is a number for every
/// D >= 0, +infinity included (1 / (2 sigma^2) is finite and > 0, so never 0 * infinity).
inline constexpr double kMinKernelWidth = 1e-100;
inline constexpr double kMaxKernelWidth = 1e100;
/// The one rule of every kernel width: CheckKernelWidth, the config's sigma and tune bounds, and
/// the flags --sigma, --min-sigma and --max-sigma.
inline constexpr NumberRule kKernelWidthRule{kMinKernelWidth, kMaxKernelWidth};
/// Compact support C as a user sets it (the config's support, --support); "full" (kFullSupport)
/// is the other choice.
inline constexpr NumberRule kKernelSupportRule{0.0, 1e6, true};

/// K(D) = exp(-D^2 / (2 sigma^2)) for a distance D >= 0 (+infinity gives exactly 0) and sigma in
/// [kMinKernelWidth, kMaxKernelWidth]. Every kernel basis and the width tuner evaluate kernels
/// through this function.
inline double GaussianKernel(double distance, double sigma) {
  return std::exp(-(distance * distance) * (1.0 / (2.0 * sigma * sigma)));
}

/// \throws InvalidArgument unless kMinKernelWidth <= sigma <= kMaxKernelWidth, naming `owner`.
void CheckKernelWidth(double sigma, const char* owner);

/// The support of full Gaussian kernels: never cut.
inline constexpr double kFullSupport = std::numeric_limits<double>::infinity();

/// \throws InvalidArgument unless support C > 0 (kFullSupport included), naming `owner`.
void CheckKernelSupport(double support, const char* owner);

/// f_j(s) = GaussianKernel(D(s, j), sigma_j) for an n x p distance table D (kernel_distances.h:
/// shortest paths for a GGK, Euclidean distances for an OGK; +infinity gives 0). GGK and OGK are
/// this class with their distances and one width; per-kernel widths (after tuning) use it
/// directly.
///
/// Compact support: with a support C < infinity the kernel is cut to exactly 0 where
/// D(s, j) > C sigma_j, and the values are stored sparse (StateBasis::is_sparse()); inside the
/// cut they equal the full kernel's bit for bit. The cut drops at most exp(-C^2 / 2) of a
/// kernel's peak (0.011 at C = 3, 3.4e-4 at C = 4).
class GaussianKernelBasis : public StateBasis {
 public:
  /// \param type kGeodesicGaussian or kOrdinaryGaussian, reported by type().
  /// \throws InvalidArgument when sizes disagree, there is no center, a distance is negative or
  ///   NaN, or a sigma is outside [kMinKernelWidth, kMaxKernelWidth].
  GaussianKernelBasis(BasisType type, Eigen::MatrixXd distances, const std::vector<double>& sigmas,
                      std::vector<StateId> centers);
  /// Compact support C: `neighbourhoods` must hold, for each center j, every state within
  /// C sigma_j (GeodesicDistancesWithin or EuclideanDistancesWithin at those radii); entries
  /// beyond are ignored.
  /// \throws InvalidArgument as above, or for a support that is not > 0.
  GaussianKernelBasis(BasisType type, const KernelNeighbourhoods& neighbourhoods,
                      const std::vector<double>& sigmas, std::vector<StateId> centers,
                      double support);
  BasisType type() const override { return type_; }
  const std::vector<double>& sigmas() const { return sigmas_; }
  /// D: n x p, column j the distances to center j; empty with a compact support (the
  /// neighbourhoods are not kept).
  const Eigen::MatrixXd& distances() const { return distances_; }
  /// C: kernels are 0 beyond C sigma; kFullSupport when never cut.
  double support() const { return support_; }

 protected:
  /// The two constructors above in one: `distances` with kFullSupport, `neighbourhoods`
  /// otherwise (the other argument is ignored and may be empty), so that a derived basis picks
  /// its layout from its options.
  GaussianKernelBasis(BasisType type, Eigen::MatrixXd distances,
                      const KernelNeighbourhoods& neighbourhoods, const std::vector<double>& sigmas,
                      std::vector<StateId> centers, double support);

 private:
  void BuildDense(const char* owner);
  void BuildSparse(const char* owner, const KernelNeighbourhoods& neighbourhoods);

  BasisType type_;
  std::vector<double> sigmas_;
  double support_ = kFullSupport;
  Eigen::MatrixXd distances_;
};

}  // namespace ggk
