#include "ggk/bases/ordinary_gaussian_basis.h"

#include <fmt/format.h>

#include <cmath>

#include "kernel_checks.h"

namespace ggk {

OrdinaryGaussianBasis::OrdinaryGaussianBasis(const Domain& domain, std::vector<StateId> centers,
                                             double sigma)
    : sigma_(sigma) {
  const int n = domain.num_states();
  internal::CheckKernelArguments(centers, n, sigma, "OrdinaryGaussianBasis");
  centers_ = std::move(centers);
  const int p = static_cast<int>(centers_.size());
  Eigen::MatrixXd x(n, domain.coordinate_dimension());
  for (StateId s = 0; s < n; ++s) x.row(s) = domain.Coordinates(s).transpose();
  values_.resize(n, p);
  const double scale = 1.0 / (2.0 * sigma * sigma);
  for (int j = 0; j < p; ++j) {
    const Eigen::RowVectorXd c = x.row(centers_[j]);
    for (StateId s = 0; s < n; ++s) values_(s, j) = std::exp(-(x.row(s) - c).squaredNorm() * scale);
  }
}

}  // namespace ggk
