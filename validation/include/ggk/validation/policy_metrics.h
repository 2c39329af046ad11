#pragma once
/// \file
/// Scores of an approximate solution against the exact one (docs/experiments.md, "Outputs").

#include <Eigen/Core>
#include <vector>

#include "ggk/core/domain.h"
#include "ggk/solvers/exact_solution.h"

namespace ggk {

/// - mse: mean of (V-hat(s) - V*(s))^2 with V-hat(s) = max over allowed a of Q-hat(s, a), over
///   the non-goal states (absorbing convention) or all states (continuing).
/// - fraction_optimal (the paper's policy score): the share of non-goal states from which the
///   greedy policy, rolled out on the true dynamics for at most d(s) steps, enters a goal in
///   exactly d(s) steps.
/// - fraction_locally_optimal: the share of non-goal states whose action is optimal
///   (Q*(s, pi(s)) within 1e-9 relative of V*(s)).
struct PolicyMetrics {
  double mse = 0.0;
  double fraction_optimal = 0.0;
  double fraction_locally_optimal = 0.0;
  /// Non-goal states scored.
  int num_states = 0;
};

/// V-hat(s) = max over the actions allowed in s of Q-hat(s, a); 0 when none is allowed.
double ValueEstimate(const Domain& domain, const Eigen::MatrixXd& q_hat, StateId s);

/// Whether action a is optimal in s: Q*(s, a) within a relative 1e-9 of V*(s) (kNoAction never).
bool IsActionOptimal(const ExactSolution& exact, StateId s, ActionId a);

/// Scores `q_hat` (n x m, -infinity where disallowed) and its greedy `policy` on `domain`.
/// \throws InvalidArgument when sizes disagree; NumericalError when q_hat has a NaN (naming it).
PolicyMetrics EvaluatePolicy(const Domain& domain, const ExactSolution& exact,
                             const Eigen::MatrixXd& q_hat, const std::vector<ActionId>& policy);

}  // namespace ggk
