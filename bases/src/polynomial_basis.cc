#include "ggk/bases/polynomial_basis.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/error.h"

namespace ggk {

double PolynomialBasis::Count(int degree, int d) {
  double count = 1.0;  // C(n + d, d), exactly as a product of ratios for small n and d.
  for (int k = 1; k <= d; ++k) count = count * (degree + k) / k;
  return std::round(count);
}

PolynomialBasis::PolynomialBasis(int degree, StateBox box) : degree_(degree), box_(std::move(box)) {
  kDegreeRule.Check(degree, "poly: degree");
  box_.Validate("poly");
  const int d = box_.dimension();
  if (Count(degree, d) > kMaxFeatures) {
    throw InvalidArgument(
        fmt::format("poly: degree {} in dimension {} gives {} monomials, more "
                    "than {}",
                    degree, d, Count(degree, d), kMaxFeatures));
  }
  // Depth first with component k taking 0..remaining: itertools.product's order, filtered.
  std::vector<int> alpha(static_cast<std::size_t>(d), 0);
  const auto visit = [&](const auto& self, int k, int remaining) -> void {
    if (k == d) {
      exponents_.push_back(alpha);
      return;
    }
    for (int e = 0; e <= remaining; ++e) {
      alpha[static_cast<std::size_t>(k)] = e;
      self(self, k + 1, remaining - e);
    }
    alpha[static_cast<std::size_t>(k)] = 0;
  };
  visit(visit, 0, degree);
}

Eigen::MatrixXd PolynomialBasis::Features(const PointMatrix& states, int num_threads) const {
  CheckStates(states, "poly");
  const PointMatrix x = box_.Scaled(states);
  const int d = dimension();
  return EvaluateRows(states.rows(), num_features(), num_threads, [&](Eigen::Index i, auto& f) {
    // powers(k, e) = x~_k^e, by repeated products (exact for e <= 1).
    Eigen::MatrixXd powers(d, degree_ + 1);
    for (int k = 0; k < d; ++k) {
      powers(k, 0) = 1.0;
      for (int e = 1; e <= degree_; ++e) powers(k, e) = powers(k, e - 1) * x(i, k);
    }
    for (Eigen::Index j = 0; j < f.size(); ++j) {
      const std::vector<int>& alpha = exponents_[static_cast<std::size_t>(j)];
      double v = 1.0;
      for (int k = 0; k < d; ++k) v *= powers(k, alpha[static_cast<std::size_t>(k)]);
      f[j] = v;
    }
  });
}

std::string PolynomialBasis::Describe() const { return fmt::format("poly:degree={}", degree_); }

}  // namespace ggk
