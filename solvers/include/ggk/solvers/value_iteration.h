#pragma once
/// \file
/// Value iteration with a choice of sweep order.

#include <array>
#include <string>
#include <string_view>

#include "ggk/core/enum_names.h"
#include "ggk/core/mdp.h"
#include "ggk/solvers/exact_solution.h"

namespace ggk {

/// Sweep order of ValueIteration.
///
/// - kJacobi: V_{k+1} = T V_k, all states from the previous sweep's values (textbook form).
/// - kGaussSeidel: in-place updates in natural state order.
/// - kGaussSeidelRewardOrder (default): in-place updates in breadth-first order of the reversed
///   transition graph, starting from the states whose actions carry reward and from terminal
///   states. Values then flow from their sources in one sweep on deterministic shortest-path
///   problems such as the mazes, so the sweep count drops from about log(tol)/log(gamma) to a few.
enum class ValueIterationSweep { kJacobi, kGaussSeidel, kGaussSeidelRewardOrder };
/// The names of ValueIterationSweep, in the order the command line and configs list them.
inline constexpr std::array<EnumName<ValueIterationSweep>, 3> kValueIterationSweepNames = {{
    {ValueIterationSweep::kJacobi, "jacobi"},
    {ValueIterationSweep::kGaussSeidel, "gauss-seidel"},
    {ValueIterationSweep::kGaussSeidelRewardOrder, "gauss-seidel-reward-order"},
}};

std::string ToString(ValueIterationSweep sweep);
/// Parses "jacobi", "gauss-seidel" or "gauss-seidel-reward-order".
ValueIterationSweep ValueIterationSweepFromString(std::string_view text);

/// The largest error bound tolerance * gamma / (1 - gamma) value iteration accepts, as a share of
/// the values' scale max|r| / (1 - gamma): a coarser tolerance is refused, not met in one sweep.
inline constexpr double kMaxValueError = 0.01;

/// Value iteration: repeat Bellman optimality sweeps until the sup-norm change of a sweep falls
/// below `tolerance` (then ||V - V*||_inf <= tolerance * gamma / (1 - gamma)).
class ValueIteration {
 public:
  struct Options {
    /// Stop when a sweep changes no value by more than this (absolute), > 0.
    double tolerance = 1e-12;
    /// Cap on sweeps, >= 1; hitting it leaves summary.converged false.
    int max_iterations = 100000;
    /// Order of the updates; see ValueIterationSweep.
    ValueIterationSweep sweep = ValueIterationSweep::kGaussSeidelRewardOrder;
    /// Throws InvalidArgument naming the field, value and rule.
    void Validate() const;
  };

  explicit ValueIteration(const Options& options);

  /// Solves `mdp`. Complexity O(iterations * nnz(P)). Thread-safe (no shared mutable state).
  /// \throws NumericalError if a value becomes non-finite, naming the first bad state;
  /// InvalidArgument when tolerance * gamma is above kMaxValueError * max|r| (see above).
  ExactSolution Solve(const Mdp& mdp, ExactSolverSummary* summary = nullptr) const;

 private:
  Options options_;
};

}  // namespace ggk
