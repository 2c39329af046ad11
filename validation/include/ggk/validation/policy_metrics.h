#pragma once
/// \file
/// Scores of an approximate solution against the exact one (docs/experiments.md, "Outputs").

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "ggk/core/domain.h"
#include "ggk/solvers/exact_solution.h"

namespace ggk {

/// - mse: mean of (V-hat(s) - V*(s))^2 with V-hat(s) = max over allowed a of Q-hat(s, a), over
///   the non-goal states (absorbing convention) or all states (continuing).
/// - fraction_optimal (the paper's policy score): the share of non-goal states from which the
///   greedy policy, rolled out on the true dynamics for at most d(s) steps, enters a goal in
///   exactly d(s) steps. On a noisy domain (NoisyDomain) the roll-out follows the noise-free
///   moves (Domain::noise_free) and d(s) is the noise-free distance: the share of states where
///   the learned policy is the maze's shortest-path policy. NaN on a domain without noise-free
///   moves (the chain walk).
/// - fraction_locally_optimal: the share of non-goal states whose action is optimal
///   (Q*(s, pi(s)) within 1e-9 relative of V*(s)).
struct PolicyMetrics {
  double mse = 0.0;
  double fraction_optimal = 0.0;
  double fraction_locally_optimal = 0.0;
  /// Non-goal states scored.
  int num_states = 0;
  /// The largest fraction_optimal any policy can score: the share of the scored states from
  /// which a goal can be reached at all (1 on the paper's mazes; below 1 when walls cut states
  /// off).
  double fraction_optimal_ceiling = 1.0;
  /// The scored states whose greedy policy is not optimal (the fraction_optimal criterion) and
  /// whose action is not optimal (fraction_locally_optimal), ascending: the per-state maps behind
  /// the two fractions (the runner's policy_errors.csv counts them over trials).
  std::vector<StateId> not_optimal;
  std::vector<StateId> not_locally_optimal;
  /// The domain's policy test (Domain::test_protocol): the share of its starts from which the
  /// greedy policy enters a goal within the step cap, on the noise-free moves as
  /// fraction_optimal. NaN when the domain defines no test.
  double success_rate = std::numeric_limits<double>::quiet_NaN();
  /// Starts of that test (0 without one).
  int test_starts = 0;
};

/// The states visited by following `policy` from `start` on the true dynamics: start first, then
/// one state per move, stopping after entering a goal, at a state without a policy action, or
/// after `max_steps` moves. \throws InvalidArgument for a start out of range.
std::vector<StateId> FollowPolicy(const Domain& domain, const std::vector<ActionId>& policy,
                                  StateId start, int max_steps);

/// The share of `protocol`'s starts from which `policy` enters a goal within its step cap (a
/// start that is itself a goal counts as a success).
double SuccessRate(const Domain& domain, const std::vector<ActionId>& policy,
                   const TestProtocol& protocol);

/// V-hat(s) = max over the actions allowed in s of Q-hat(s, a); 0 when none is allowed.
double ValueEstimate(const Domain& domain, const Eigen::MatrixXd& q_hat, StateId s);

/// Whether action a is optimal in s: Q*(s, a) within a relative 1e-9 of V*(s) (kNoAction never).
bool IsActionOptimal(const ExactSolution& exact, StateId s, ActionId a);

/// Scores `q_hat` (n x m, -infinity where disallowed) and its greedy `policy` on `domain`.
/// \throws InvalidArgument when sizes disagree; NumericalError when q_hat has a NaN (naming it).
PolicyMetrics EvaluatePolicy(const Domain& domain, const ExactSolution& exact,
                             const Eigen::MatrixXd& q_hat, const std::vector<ActionId>& policy);

}  // namespace ggk
