#include "ggk/bases/ordinary_gaussian_basis.h"

#include "ggk/bases/kernel_distances.h"

namespace ggk {

OrdinaryGaussianBasis::OrdinaryGaussianBasis(const Domain& domain, std::vector<StateId> centers,
                                             double sigma, double support)
    : GaussianKernelBasis(
          BasisType::kOrdinaryGaussian,
          support == kFullSupport ? EuclideanDistances(domain, centers) : Eigen::MatrixXd(),
          support == kFullSupport
              ? KernelNeighbourhoods()
              : EuclideanDistancesWithin(domain, centers,
                                         std::vector<double>(centers.size(), support * sigma)),
          std::vector<double>(centers.size(), sigma), centers, support) {}

}  // namespace ggk
