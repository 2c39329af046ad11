#pragma once
/// \file
/// Gaussian kernels of a given distance table with one width per kernel.

#include <Eigen/Core>
#include <vector>

#include "ggk/bases/state_basis.h"

namespace ggk {

/// f_j(s) = exp(-D(s, j)^2 / (2 sigma_j^2)) for an n x p distance table D (shortest paths for a
/// GGK, Euclidean distances for an OGK; +infinity gives 0). Used where widths differ per kernel,
/// as after per-kernel width tuning.
class GaussianKernelBasis final : public StateBasis {
 public:
  /// \param type kGeodesicGaussian or kOrdinaryGaussian, reported by type().
  /// \throws InvalidArgument when sizes disagree or a sigma is not finite and > 0.
  GaussianKernelBasis(BasisType type, const Eigen::MatrixXd& distances,
                      const std::vector<double>& sigmas, std::vector<StateId> centers);
  BasisType type() const override { return type_; }
  const std::vector<double>& sigmas() const { return sigmas_; }

 private:
  BasisType type_;
  std::vector<double> sigmas_;
};

}  // namespace ggk
