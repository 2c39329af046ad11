#pragma once
/// \file
/// Ordinary Gaussian kernels (paper Eq. 12-13).

#include <vector>

#include "ggk/bases/state_basis.h"
#include "ggk/core/domain.h"

namespace ggk {

/// f_j(s) = exp(-ED(s, c_j)^2 / (2 sigma^2)), ED the Euclidean distance between the states'
/// coordinates (Domain::Coordinates). Complexity O(n p d).
class OrdinaryGaussianBasis final : public StateBasis {
 public:
  /// \throws InvalidArgument when sigma is not finite and > 0, there is no center, or a center is
  ///   out of range.
  OrdinaryGaussianBasis(const Domain& domain, std::vector<StateId> centers, double sigma);
  BasisType type() const override { return BasisType::kOrdinaryGaussian; }
  double sigma() const { return sigma_; }

 private:
  double sigma_;
};

}  // namespace ggk
