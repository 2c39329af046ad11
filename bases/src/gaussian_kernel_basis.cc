#include "ggk/bases/gaussian_kernel_basis.h"

#include <fmt/format.h>

#include "ggk/core/error.h"

namespace ggk {

void CheckKernelWidth(double sigma, const char* owner) {
  if (!kKernelWidthRule.Holds(sigma)) {
    throw InvalidArgument(fmt::format("{}: sigma = {} must be between {} and {}", owner, sigma,
                                      kMinKernelWidth, kMaxKernelWidth));
  }
}

void CheckKernelSupport(double support, const char* owner) {
  if (!(support > 0.0)) {
    throw InvalidArgument(fmt::format(
        "{}: support C = {} must be > 0 (kernels cut beyond C sigma; infinity for none)", owner,
        support));
  }
}

namespace {
const char* Owner(BasisType type) {
  return type == BasisType::kGeodesicGaussian ? "GeodesicGaussianBasis" : "OrdinaryGaussianBasis";
}

void CheckSizes(const char* owner, std::size_t columns, const std::vector<double>& sigmas,
                const std::vector<StateId>& centers) {
  if (centers.empty()) throw InvalidArgument(fmt::format("{}: needs at least one center", owner));
  if (columns != sigmas.size() || centers.size() != sigmas.size()) {
    throw InvalidArgument(
        fmt::format("{}: {} distance columns, {} widths and {} centers must agree", owner, columns,
                    sigmas.size(), centers.size()));
  }
  for (double s : sigmas) CheckKernelWidth(s, owner);
}
}  // namespace

GaussianKernelBasis::GaussianKernelBasis(BasisType type, Eigen::MatrixXd distances,
                                         const std::vector<double>& sigmas,
                                         std::vector<StateId> centers)
    : GaussianKernelBasis(type, std::move(distances), KernelNeighbourhoods(), sigmas,
                          std::move(centers), kFullSupport) {}

GaussianKernelBasis::GaussianKernelBasis(BasisType type, const KernelNeighbourhoods& neighbourhoods,
                                         const std::vector<double>& sigmas,
                                         std::vector<StateId> centers, double support)
    : GaussianKernelBasis(type, Eigen::MatrixXd(), neighbourhoods, sigmas, std::move(centers),
                          support) {}

GaussianKernelBasis::GaussianKernelBasis(BasisType type, Eigen::MatrixXd distances,
                                         const KernelNeighbourhoods& neighbourhoods,
                                         const std::vector<double>& sigmas,
                                         std::vector<StateId> centers, double support)
    : type_(type), sigmas_(sigmas), support_(support), distances_(std::move(distances)) {
  const char* owner = Owner(type);
  CheckKernelSupport(support, owner);
  const bool full = support == kFullSupport;
  CheckSizes(owner,
             full ? static_cast<std::size_t>(distances_.cols()) : neighbourhoods.columns.size(),
             sigmas, centers);
  centers_ = std::move(centers);
  if (full) {
    BuildDense(owner);
  } else {
    BuildSparse(owner, neighbourhoods);
  }
}

void GaussianKernelBasis::BuildSparse(const char* owner,
                                      const KernelNeighbourhoods& neighbourhoods) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(neighbourhoods.size()));
  for (std::size_t j = 0; j < neighbourhoods.columns.size(); ++j) {
    const double sigma = sigmas_[j];
    const double radius = support_ * sigma;
    for (const auto& [node, d] : neighbourhoods.columns[j]) {
      const auto s = static_cast<std::int64_t>(node);
      if (!(d >= 0.0)) {
        throw InvalidArgument(
            fmt::format("{}: distance {} from state {} to center {} is not >= 0", owner, d, s, j));
      }
      if (s >= neighbourhoods.num_states) {
        throw InvalidArgument(fmt::format("{}: state {} of center {} is outside [0, {})", owner, s,
                                          j, neighbourhoods.num_states));
      }
      if (d > radius) continue;
      const double k = GaussianKernel(d, sigma);
      if (k != 0.0) entries.emplace_back(static_cast<int>(s), static_cast<int>(j), k);
    }
  }
  SparseBasisValues values(neighbourhoods.num_states,
                           static_cast<Eigen::Index>(neighbourhoods.columns.size()));
  values.setFromTriplets(entries.begin(), entries.end());
  SetSparseValues(std::move(values));
}

void GaussianKernelBasis::BuildDense(const char* owner) {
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
