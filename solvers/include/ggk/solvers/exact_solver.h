#pragma once
/// \file
/// One entry point for the exact solvers, chosen by enum.

#include <string>
#include <string_view>

#include "ggk/core/mdp.h"
#include "ggk/solvers/exact_solution.h"
#include "ggk/solvers/value_iteration.h"

namespace ggk {

/// Exact methods: value iteration (default) or policy iteration.
enum class ExactMethod { kValueIteration, kPolicyIteration };

/// "vi" or "pi".
std::string ToString(ExactMethod method);
/// Parses "vi" / "value-iteration" or "pi" / "policy-iteration".
ExactMethod ExactMethodFromString(std::string_view text);

/// Options for SolveExactly().
struct ExactSolverOptions {
  ExactMethod method = ExactMethod::kValueIteration;
  /// Value iteration stopping tolerance (sup-norm change of a sweep), > 0.
  double tolerance = 1e-12;
  /// Value iteration sweeps or policy iteration improvements, >= 1.
  int max_iterations = 100000;
  /// Value iteration sweep order.
  ValueIterationSweep sweep = ValueIterationSweep::kGaussSeidelRewardOrder;
};

/// Solves `mdp` exactly with the chosen method.
ExactSolution SolveExactly(const Mdp& mdp, const ExactSolverOptions& options,
                           ExactSolverSummary* summary = nullptr);

}  // namespace ggk
