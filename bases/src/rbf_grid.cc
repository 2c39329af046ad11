#include "ggk/bases/rbf_grid.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/bases/gaussian_kernel_basis.h"
#include "ggk/core/error.h"

namespace ggk {

RbfGrid::RbfGrid(std::vector<int> grid, double sigma, bool constant, StateBox box)
    : grid_(std::move(grid)), sigma_(sigma), constant_(constant), box_(std::move(box)) {
  box_.Validate("rbf-grid");
  const int d = box_.dimension();
  if (static_cast<int>(grid_.size()) != d) {
    throw InvalidArgument(
        fmt::format("rbf-grid: {} center counts for dimension {}", grid_.size(), d));
  }
  double count = 1.0;
  for (int g : grid_) {
    kGridRule.Check(g, "rbf-grid: centers per component");
    count *= g;
  }
  CheckKernelWidth(sigma_, "rbf-grid");
  if (count + (constant_ ? 1 : 0) > kMaxFeatures) {
    throw InvalidArgument(fmt::format("rbf-grid: {} centers, more than {}", count, kMaxFeatures));
  }
  centers_.resize(static_cast<Eigen::Index>(count), d);
  std::vector<int> index(static_cast<std::size_t>(d), 0);
  for (Eigen::Index j = 0; j < centers_.rows(); ++j) {
    for (int k = 0; k < d; ++k) {
      const int g = grid_[static_cast<std::size_t>(k)];
      centers_(j, k) =
          g == 1 ? 0.5 : static_cast<double>(index[static_cast<std::size_t>(k)]) / (g - 1);
    }
    // Odometer, last component fastest.
    for (int k = d - 1; k >= 0; --k) {
      if (++index[static_cast<std::size_t>(k)] < grid_[static_cast<std::size_t>(k)]) break;
      index[static_cast<std::size_t>(k)] = 0;
    }
  }
}

Eigen::MatrixXd RbfGrid::Features(const PointMatrix& states, int num_threads) const {
  CheckStates(states, "rbf-grid");
  const PointMatrix x = box_.Scaled(states);
  const int offset = constant_ ? 1 : 0;
  const auto c = static_cast<int>(centers_.rows());
  return EvaluateRows(states.rows(), num_features(), num_threads, [&](Eigen::Index i, auto& f) {
    if (constant_) f[0] = 1.0;
    for (int j = 0; j < c; ++j)
      f[offset + j] = GaussianKernel((x.row(i) - centers_.row(j)).norm(), sigma_);
  });
}

std::string RbfGrid::Describe() const {
  std::string grid;
  for (std::size_t k = 0; k < grid_.size(); ++k)
    grid += fmt::format("{}{}", k > 0 ? "x" : "", grid_[k]);
  return fmt::format("rbf-grid:grid={},sigma={},constant={}", grid, sigma_,
                     constant_ ? "true" : "false");
}

}  // namespace ggk
