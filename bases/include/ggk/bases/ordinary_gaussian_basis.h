#pragma once
/// \file
/// Ordinary Gaussian kernels (paper Eq. 12-13).

#include <vector>

#include "ggk/bases/gaussian_kernel_basis.h"
#include "ggk/core/domain.h"

namespace ggk {

/// f_j(s) = exp(-ED(s, c_j)^2 / (2 sigma^2)), ED the Euclidean distance between the states'
/// coordinates (Domain::Coordinates): a GaussianKernelBasis on EuclideanDistances with one width.
/// Complexity O(n p d). With a compact support C < kFullSupport the kernels are 0 beyond C sigma
/// and the basis is sparse (GaussianKernelBasis).
class OrdinaryGaussianBasis final : public GaussianKernelBasis {
 public:
  /// \throws InvalidArgument when sigma is outside [kMinKernelWidth, kMaxKernelWidth], there is
  ///   no center, a center is out of range, or support is not > 0.
  OrdinaryGaussianBasis(const Domain& domain, std::vector<StateId> centers, double sigma,
                        double support = kFullSupport);
  double sigma() const { return sigmas().front(); }
};

}  // namespace ggk
