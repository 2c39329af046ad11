#pragma once
/// \file
/// Gaussian kernels of a distance table: the one kernel formula of ggk (paper Eqs. 12-13 with
/// Euclidean distances, Eq. 16 with shortest paths), with one width per kernel.

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "ggk/bases/state_basis.h"

namespace ggk {

/// Widths a Gaussian kernel accepts. Inside them exp(-D^2 / (2 sigma^2)) is a number for every
/// D >= 0, +infinity included (1 / (2 sigma^2) is finite and > 0, so never 0 * infinity).
inline constexpr double kMinKernelWidth = 1e-100;
inline constexpr double kMaxKernelWidth = 1e100;

/// K(D) = exp(-D^2 / (2 sigma^2)) for a distance D >= 0 (+infinity gives exactly 0) and sigma in
/// [kMinKernelWidth, kMaxKernelWidth]. Every kernel basis and the width tuner evaluate kernels
/// through this function.
inline double GaussianKernel(double distance, double sigma) {
  return std::exp(-(distance * distance) * (1.0 / (2.0 * sigma * sigma)));
}

/// \throws InvalidArgument unless kMinKernelWidth <= sigma <= kMaxKernelWidth, naming `owner`.
void CheckKernelWidth(double sigma, const char* owner);

/// f_j(s) = GaussianKernel(D(s, j), sigma_j) for an n x p distance table D (kernel_distances.h:
/// shortest paths for a GGK, Euclidean distances for an OGK; +infinity gives 0). GGK and OGK are
/// this class with their distances and one width; per-kernel widths (after tuning) use it
/// directly.
class GaussianKernelBasis : public StateBasis {
 public:
  /// \param type kGeodesicGaussian or kOrdinaryGaussian, reported by type().
  /// \throws InvalidArgument when sizes disagree, there is no center, a distance is negative or
  ///   NaN, or a sigma is outside [kMinKernelWidth, kMaxKernelWidth].
  GaussianKernelBasis(BasisType type, Eigen::MatrixXd distances, const std::vector<double>& sigmas,
                      std::vector<StateId> centers);
  BasisType type() const override { return type_; }
  const std::vector<double>& sigmas() const { return sigmas_; }
  /// D: n x p, column j the distances to center j.
  const Eigen::MatrixXd& distances() const { return distances_; }

 private:
  BasisType type_;
  std::vector<double> sigmas_;
  Eigen::MatrixXd distances_;
};

}  // namespace ggk
