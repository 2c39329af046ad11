#include "ggk/bases/gaussian_kernel_basis.h"

#include <fmt/format.h>

#include "ggk/core/error.h"

namespace ggk {

void CheckKernelWidth(double sigma, const char* owner) {
  if (!(sigma >= kMinKernelWidth && sigma <= kMaxKernelWidth)) {
    throw InvalidArgument(fmt::format("{}: sigma = {} must be between {} and {}", owner, sigma,
                                      kMinKernelWidth, kMaxKernelWidth));
  }
}

GaussianKernelBasis::GaussianKernelBasis(BasisType type, Eigen::MatrixXd distances,
                                         const std::vector<double>& sigmas,
                                         std::vector<StateId> centers)
    : type_(type), sigmas_(sigmas), distances_(std::move(distances)) {
  const char* owner =
      type == BasisType::kGeodesicGaussian ? "GeodesicGaussianBasis" : "OrdinaryGaussianBasis";
  if (centers.empty()) throw InvalidArgument(fmt::format("{}: needs at least one center", owner));
  if (static_cast<Eigen::Index>(sigmas.size()) != distances_.cols() ||
      centers.size() != sigmas.size()) {
    throw InvalidArgument(
        fmt::format("{}: {} distance columns, {} widths and {} centers must agree", owner,
                    distances_.cols(), sigmas.size(), centers.size()));
  }
  for (double s : sigmas) CheckKernelWidth(s, owner);
  centers_ = std::move(centers);
  values_.resize(distances_.rows(), distances_.cols());
  for (Eigen::Index j = 0; j < distances_.cols(); ++j) {
    const double sigma = sigmas_[static_cast<std::size_t>(j)];
    for (Eigen::Index s = 0; s < distances_.rows(); ++s) {
      const double d = distances_(s, j);
      if (!(d >= 0.0)) {
        throw InvalidArgument(
            fmt::format("{}: distance {} from state {} to center {} is not >= 0", owner, d, s, j));
      }
      values_(s, j) = GaussianKernel(d, sigma);
    }
  }
}

}  // namespace ggk
