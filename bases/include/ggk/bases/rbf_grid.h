#pragma once
/// \file
/// Gaussian radial basis functions on a regular grid of centers, the RBF basis of the LSPI paper
/// (Lagoudakis and Parr 2003: a 3 x 3 grid and a constant on the inverted pendulum):
/// f_j(s) = GaussianKernel(||x~ - c_j||, sigma) with x~ = (s - low) / (high - low), the centers
/// c_j at linspace(0, 1, g_k) in component k (0.5 when g_k = 1), and optionally f_0 = 1 first.

#include <string>
#include <vector>

#include "ggk/bases/continuous_basis.h"
#include "ggk/bases/state_box.h"
#include "ggk/core/number_rule.h"

namespace ggk {

class RbfGrid final : public ContinuousBasis {
 public:
  /// Centers per component as a user sets them.
  static constexpr NumberRule kGridRule{1, 1000, false, false, true};
  static constexpr int kMaxFeatures = 1000000;

  /// \param grid centers per component g_k (one number per component of the box).
  /// \param sigma the width in the scaled unit cube (kKernelWidthRule).
  /// \param constant whether a constant function comes first.
  /// \throws InvalidArgument for counts outside kGridRule or of the wrong size, a bad width or
  ///   box, or more than kMaxFeatures functions.
  RbfGrid(std::vector<int> grid, double sigma, bool constant, StateBox box);

  std::string name() const override { return "rbf-grid"; }
  int dimension() const override { return box_.dimension(); }
  int num_features() const override {
    return static_cast<int>(centers_.rows()) + (constant_ ? 1 : 0);
  }
  Eigen::MatrixXd Features(const PointMatrix& states, int num_threads = 1) const override;
  std::string Describe() const override;
  const StateBox* scaling_box() const override { return &box_; }

  const std::vector<int>& grid() const { return grid_; }
  double sigma() const { return sigma_; }
  bool constant() const { return constant_; }
  const StateBox& box() const { return box_; }
  /// The centers in the unit cube, one row each, in itertools.product's order.
  const PointMatrix& centers() const { return centers_; }

 private:
  std::vector<int> grid_;
  double sigma_;
  bool constant_;
  StateBox box_;
  PointMatrix centers_;
};

}  // namespace ggk
