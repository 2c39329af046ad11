#pragma once
/// \file
/// The value of a policy on the model its samples estimate: the policy-aware score of width
/// selection (docs/tuning.md), computed from samples alone.

#include <Eigen/Core>
#include <span>

#include "ggk/core/merged_transitions.h"
#include "ggk/core/types.h"

namespace ggk {

/// V-hat^pi on the empirical MDP of the samples: V(s) = (1 / n(s, a)) sum over the samples of
/// (s, a = pi(s)) of [r + gamma V(s') (0 after an absorbing sample)], and V(s) = 0 where (s, pi(s))
/// was never sampled (no evidence of value). Solved by Gauss-Seidel sweeps until no value moves
/// by more than `tolerance` (at most `max_sweeps`), so the values are within about
/// tolerance * gamma / (1 - gamma) of the fixed point.
struct EstimatedPolicyValue {
  /// V-hat^pi for every state.
  Eigen::VectorXd values;
  /// The score: the mean of V-hat^pi over the distinct states the samples start from.
  double mean = 0.0;
  /// States whose (s, pi(s)) was never sampled, among the sampled states: where the policy
  /// leaves the data.
  int unsampled_choices = 0;
  int sweeps = 0;

  /// \param merged MergedTransitions::Of(samples) (no groups).
  /// \param policy one action per state (num_states of them).
  /// \throws InvalidArgument when gamma is outside [0, 1), the policy's size differs from
  ///   num_states, or a transition's state is out of range.
  static EstimatedPolicyValue Of(const MergedTransitions& merged, int num_states,
                                 std::span<const ActionId> policy, double gamma,
                                 double tolerance = 1e-10, int max_sweeps = 100000);
};

}  // namespace ggk
