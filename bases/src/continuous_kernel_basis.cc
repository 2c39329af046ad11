#include "ggk/bases/continuous_kernel_basis.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ggk/bases/gaussian_kernel_basis.h"
#include "ggk/core/continuous_sample_set.h"
#include "ggk/core/error.h"
#include "ggk/core/parallel_for.h"

namespace ggk {

ContinuousKernelBasis::ContinuousKernelBasis(BasisType type, PointMatrix units,
                                             std::vector<int> centers,
                                             Eigen::MatrixXd center_distances, double sigma)
    : type_(type),
      index_(std::make_shared<const PointIndex>(std::move(units))),
      centers_(std::move(centers)),
      center_distances_(std::move(center_distances)),
      sigma_(sigma) {
  if (type != BasisType::kGeodesicGaussian && type != BasisType::kOrdinaryGaussian) {
    throw InvalidArgument(fmt::format("continuous kernels are ggk or ogk, not {}", ToString(type)));
  }
  CheckKernelWidth(sigma, "ContinuousKernelBasis");
  const int k = index_->size();
  if (centers_.empty()) throw InvalidArgument("ContinuousKernelBasis: no center");
  for (int c : centers_) {
    if (c < 0 || c >= k)
      throw InvalidArgument(
          fmt::format("ContinuousKernelBasis: center {} is outside [0, {})", c, k));
  }
  if (type == BasisType::kGeodesicGaussian) {
    if (center_distances_.rows() != k ||
        center_distances_.cols() != static_cast<Eigen::Index>(centers_.size())) {
      throw InvalidArgument(fmt::format(
          "ContinuousKernelBasis: the distances are {} x {}, expected units x centers = {} x {}",
          center_distances_.rows(), center_distances_.cols(), k, centers_.size()));
    }
    for (Eigen::Index i = 0; i < center_distances_.size(); ++i) {
      const double v = center_distances_.data()[i];
      if (!(v >= 0.0))
        throw InvalidArgument(fmt::format("ContinuousKernelBasis: distance {} is not >= 0", v));
    }
  } else {
    center_distances_.resize(0, 0);
  }
}

ContinuousKernelBasis ContinuousKernelBasis::Geodesic(const Graph& graph, PointMatrix units,
                                                      std::vector<int> centers, double sigma,
                                                      const GeodesicDistanceOptions& options) {
  if (static_cast<Eigen::Index>(graph.num_nodes()) != units.rows()) {
    throw InvalidArgument(fmt::format("ContinuousKernelBasis: the graph has {} nodes, {} units",
                                      graph.num_nodes(), units.rows()));
  }
  std::vector<StateId> nodes(centers.begin(), centers.end());
  Eigen::MatrixXd distances = GeodesicDistances(graph, nodes, options);
  return {BasisType::kGeodesicGaussian, std::move(units), std::move(centers), std::move(distances),
          sigma};
}

ContinuousKernelBasis ContinuousKernelBasis::Ordinary(PointMatrix units, std::vector<int> centers,
                                                      double sigma) {
  return {BasisType::kOrdinaryGaussian, std::move(units), std::move(centers), Eigen::MatrixXd(),
          sigma};
}

void ContinuousKernelBasis::DistancesOf(const double* s, double* out) const {
  const int p = num_features();
  const int d = dimension();
  const PointMatrix& u = units();
  if (type_ == BasisType::kGeodesicGaussian) {
    // Eq. 21: the Euclidean step to the nearest unit, then the graph.
    const auto [nearest, ed] = index_->Nearest(s);
    for (int j = 0; j < p; ++j) out[j] = ed + center_distances_(nearest, j);
  } else {
    for (int j = 0; j < p; ++j) {
      double sum = 0.0;
      for (int k = 0; k < d; ++k) {
        const double diff = s[k] - u(centers_[static_cast<std::size_t>(j)], k);
        sum += diff * diff;
      }
      out[j] = std::sqrt(sum);
    }
  }
}

Eigen::MatrixXd ContinuousKernelBasis::Distances(const PointMatrix& states, int num_threads) const {
  // Beyond the coordinate bound, squared distances overflow and the nearest unit is not defined
  // (NaN fails the comparison too).
  CheckStates(states, "ContinuousKernelBasis");
  const auto t = static_cast<std::size_t>(states.rows());
  const int p = num_features();
  // Row-major, so each state's p distances are contiguous; returned column-major.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(states.rows(), p);
  const auto run = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      DistancesOf(states.row(static_cast<Eigen::Index>(i)).data(),
                  out.row(static_cast<Eigen::Index>(i)).data());
    }
  };
  ParallelFor(t, num_threads, run);
  return out;
}

std::string ContinuousKernelBasis::Describe() const {
  return fmt::format("{}:sigma={},kernels={}", name(), sigma_, num_features());
}

Eigen::MatrixXd ContinuousKernelBasis::Features(const PointMatrix& states, int num_threads) const {
  Eigen::MatrixXd f = Distances(states, num_threads);
  for (Eigen::Index i = 0; i < f.size(); ++i) f.data()[i] = GaussianKernel(f.data()[i], sigma_);
  return f;
}

}  // namespace ggk
