#include "ggk/bases/ordinary_gaussian_basis.h"

#include "ggk/bases/kernel_distances.h"

namespace ggk {

OrdinaryGaussianBasis::OrdinaryGaussianBasis(const Domain& domain, std::vector<StateId> centers,
                                             double sigma)
    : GaussianKernelBasis(BasisType::kOrdinaryGaussian, EuclideanDistances(domain, centers),
                          std::vector<double>(centers.size(), sigma), centers) {}

}  // namespace ggk
