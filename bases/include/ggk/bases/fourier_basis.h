#pragma once
/// \file
/// The Fourier basis (Konidaris, Osentoski and Thomas 2011): f_c(s) = cos(pi c . x~) with
/// x~ = (s - low) / (high - low), over integer vectors c.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "ggk/bases/continuous_basis.h"
#include "ggk/bases/state_box.h"
#include "ggk/core/enum_names.h"
#include "ggk/core/number_rule.h"

namespace ggk {

/// kFull: every c in {0..n}^d, (n + 1)^d functions, in the order of Python's
/// itertools.product(range(n + 1), repeat=d) (the first component slowest).
/// kIndependent: c = 0, then c = j e_k for each component k and j = 1..n, 1 + d n functions
/// (no interaction between components).
enum class FourierCoupling { kFull, kIndependent };
inline constexpr std::array<EnumName<FourierCoupling>, 2> kFourierCouplingNames = {{
    {FourierCoupling::kFull, "full"},
    {FourierCoupling::kIndependent, "independent"},
}};

class FourierBasis final : public ContinuousBasis {
 public:
  /// The order n as a user sets it.
  static constexpr NumberRule kOrderRule{0, 64, false, false, true};
  /// Largest number of functions (the full coupling grows as (n + 1)^d).
  static constexpr int kMaxFeatures = 1000000;

  /// \throws InvalidArgument for an order outside kOrderRule, a bad box (StateBox::Validate) or
  ///   more than kMaxFeatures functions.
  FourierBasis(int order, FourierCoupling coupling, StateBox box);

  std::string name() const override { return "fourier"; }
  int dimension() const override { return box_.dimension(); }
  int num_features() const override { return static_cast<int>(frequencies_.size()); }
  Eigen::MatrixXd Features(const PointMatrix& states, int num_threads = 1) const override;
  std::string Describe() const override;
  const StateBox* scaling_box() const override { return &box_; }

  int order() const { return order_; }
  FourierCoupling coupling() const { return coupling_; }
  const StateBox& box() const { return box_; }
  /// The integer vectors c, one per function, in feature order.
  const std::vector<std::vector<int>>& frequencies() const { return frequencies_; }

  /// How many functions order n and coupling give in dimension d (a double: it may be huge).
  static double Count(int order, FourierCoupling coupling, int d);

 private:
  int order_;
  FourierCoupling coupling_;
  StateBox box_;
  std::vector<std::vector<int>> frequencies_;
};

}  // namespace ggk
