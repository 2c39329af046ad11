#pragma once
/// \file
/// Polynomial features of total degree at most n: f_alpha(s) = prod_k x~_k^alpha_k with
/// x~ = (s - low) / (high - low) and sum_k alpha_k <= n. On the chain walk (d = 1, states
/// scaled to [0, 1]) degree 4 gives 1, x, x^2, x^3, x^4: the LSPI paper's basis for each action.

#include <string>
#include <vector>

#include "ggk/bases/continuous_basis.h"
#include "ggk/bases/state_box.h"
#include "ggk/core/number_rule.h"

namespace ggk {

class PolynomialBasis final : public ContinuousBasis {
 public:
  static constexpr NumberRule kDegreeRule{0, 32, false, false, true};
  static constexpr int kMaxFeatures = 1000000;

  /// \throws InvalidArgument for a degree outside kDegreeRule, a bad box or more than
  ///   kMaxFeatures monomials.
  PolynomialBasis(int degree, StateBox box);

  std::string name() const override { return "poly"; }
  int dimension() const override { return box_.dimension(); }
  int num_features() const override { return static_cast<int>(exponents_.size()); }
  Eigen::MatrixXd Features(const PointMatrix& states, int num_threads = 1) const override;
  std::string Describe() const override;
  const StateBox* scaling_box() const override { return &box_; }

  int degree() const { return degree_; }
  const StateBox& box() const { return box_; }
  /// The exponent vectors alpha, in feature order: those of {0..n}^d (itertools.product's order,
  /// the first component slowest) whose sum is at most n.
  const std::vector<std::vector<int>>& exponents() const { return exponents_; }

  /// The number of monomials, C(n + d, d).
  static double Count(int degree, int d);

 private:
  int degree_;
  StateBox box_;
  std::vector<std::vector<int>> exponents_;
};

}  // namespace ggk
