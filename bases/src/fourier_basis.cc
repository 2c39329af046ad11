#include "ggk/bases/fourier_basis.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "ggk/core/error.h"

namespace ggk {

double FourierBasis::Count(int order, FourierCoupling coupling, int d) {
  return coupling == FourierCoupling::kFull ? std::pow(order + 1.0, d) : 1.0 + double(d) * order;
}

FourierBasis::FourierBasis(int order, FourierCoupling coupling, StateBox box)
    : order_(order), coupling_(coupling), box_(std::move(box)) {
  kOrderRule.Check(order, "fourier: order");
  box_.Validate("fourier");
  const int d = box_.dimension();
  if (Count(order, coupling, d) > kMaxFeatures) {
    throw InvalidArgument(fmt::format(
        "fourier: order {} with {} coupling in dimension {} gives {} functions, more than {}",
        order, EnumToString(kFourierCouplingNames, coupling), d, Count(order, coupling, d),
        kMaxFeatures));
  }
  if (coupling == FourierCoupling::kFull) {
    std::vector<int> c(static_cast<std::size_t>(d), 0);
    while (true) {
      frequencies_.push_back(c);
      // Odometer with the last component fastest: itertools.product's order.
      int k = d - 1;
      while (k >= 0 && c[static_cast<std::size_t>(k)] == order)
        c[static_cast<std::size_t>(k--)] = 0;
      if (k < 0) break;
      ++c[static_cast<std::size_t>(k)];
    }
  } else {
    frequencies_.emplace_back(static_cast<std::size_t>(d), 0);
    for (int k = 0; k < d; ++k) {
      for (int j = 1; j <= order; ++j) {
        std::vector<int> c(static_cast<std::size_t>(d), 0);
        c[static_cast<std::size_t>(k)] = j;
        frequencies_.push_back(std::move(c));
      }
    }
  }
}

Eigen::MatrixXd FourierBasis::Features(const PointMatrix& states, int num_threads) const {
  CheckStates(states, "fourier");
  const PointMatrix x = box_.Scaled(states);
  const int d = dimension();
  return EvaluateRows(states.rows(), num_features(), num_threads, [&](Eigen::Index i, auto& f) {
    for (Eigen::Index j = 0; j < f.size(); ++j) {
      const std::vector<int>& c = frequencies_[static_cast<std::size_t>(j)];
      double dot = 0.0;
      for (int k = 0; k < d; ++k) dot += c[static_cast<std::size_t>(k)] * x(i, k);
      f[j] = std::cos(std::numbers::pi * dot);
    }
  });
}

std::string FourierBasis::Describe() const {
  return fmt::format("fourier:order={},coupling={}", order_,
                     EnumToString(kFourierCouplingNames, coupling_));
}

}  // namespace ggk
