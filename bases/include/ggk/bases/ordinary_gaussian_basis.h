#pragma once
/// \file
/// Ordinary Gaussian kernels (paper Eq. 12-13).

#include <vector>

#include "ggk/bases/gaussian_kernel_basis.h"
#include "ggk/core/domain.h"

namespace ggk {

/// f_j(s) = exp(-ED(s, c_j)^2 / (2 sigma^2)), ED the Euclidean distance between the states'
/// coordinates (Domain::Coordinates): a GaussianKernelBasis on EuclideanDistances with one width.
/// Complexity O(n p d).
class OrdinaryGaussianBasis final : public GaussianKernelBasis {
 public:
  /// \throws InvalidArgument when sigma is outside [kMinKernelWidth, kMaxKernelWidth], there is
  ///   no center, or a center is out of range.
  OrdinaryGaussianBasis(const Domain& domain, std::vector<StateId> centers, double sigma);
  double sigma() const { return sigmas().front(); }
};

}  // namespace ggk
