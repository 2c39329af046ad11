#include "ggk/bases/gaussian_kernel_basis.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/error.h"

namespace ggk {

GaussianKernelBasis::GaussianKernelBasis(BasisType type, const Eigen::MatrixXd& distances,
                                         const std::vector<double>& sigmas,
                                         std::vector<StateId> centers)
    : type_(type), sigmas_(sigmas) {
  if (static_cast<Eigen::Index>(sigmas.size()) != distances.cols() ||
      centers.size() != sigmas.size()) {
    throw InvalidArgument(
        fmt::format("GaussianKernelBasis: {} distance columns, {} widths and {} centers must agree",
                    distances.cols(), sigmas.size(), centers.size()));
  }
  for (double s : sigmas) {
    if (!(s > 0.0) || !std::isfinite(s))
      throw InvalidArgument(
          fmt::format("GaussianKernelBasis: sigma = {} must be finite and > 0", s));
  }
  centers_ = std::move(centers);
  values_.resize(distances.rows(), distances.cols());
  for (Eigen::Index j = 0; j < distances.cols(); ++j) {
    const double scale = 1.0 / (2.0 * sigmas[j] * sigmas[j]);
    for (Eigen::Index s = 0; s < distances.rows(); ++s)
      values_(s, j) = std::exp(-distances(s, j) * distances(s, j) * scale);
  }
}

}  // namespace ggk
