#pragma once
/// \file
/// A finite Markov decision process with per-action sparse transition matrices.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ggk/core/number_rule.h"
#include "ggk/core/types.h"

namespace ggk {

/// The rule of a discount factor: 0 <= gamma < 1 (the Mdp, the config's gamma, --gamma).
inline constexpr NumberRule kDiscountRule{0.0, 1.0, false, true};

/// Finite MDP (S, A, P, R, gamma) with an allowed-action mask.
///
/// - transitions(a) is the n x n row-stochastic matrix P_a with P_a(s, s') = P(s' | s, a), stored
///   compressed row-major with 32-bit indices (12 bytes per non-zero plus 4 bytes per row).
/// - reward(s, a) is the expected immediate reward R(s, a) = sum_s' P(s'|s,a) r(s, a, s').
/// - A state without allowed actions is terminal: its value is 0 by definition.
///
/// Validated once at construction (see the constructor). Immutable afterwards; safe to share
/// between threads.
class Mdp {
 public:
  using TransitionMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, std::int32_t>;

  /// Builds and validates the MDP.
  /// \param transitions one n x n matrix per action (m = transitions.size() >= 1).
  /// \param reward n x m expected rewards; entries of disallowed pairs are ignored but must be
  /// finite. \param allowed n * m flags, index s * m + a; non-zero = allowed. \param gamma discount
  /// factor in [0, 1). \throws InvalidArgument naming the state, action and value when: sizes
  /// disagree; a probability
  ///   is outside [0, 1] or not finite; an allowed row does not sum to 1 within 1e-12; a disallowed
  ///   row has transitions; a reward is not finite; gamma is outside [0, 1).
  Mdp(std::vector<TransitionMatrix> transitions, Eigen::MatrixXd reward,
      std::vector<std::uint8_t> allowed, double gamma);

  int num_states() const { return num_states_; }
  int num_actions() const { return num_actions_; }
  double gamma() const { return gamma_; }

  /// P_a, n x n, compressed row-major.
  const TransitionMatrix& transitions(ActionId a) const { return transitions_[a]; }
  /// R(s, a).
  double reward(StateId s, ActionId a) const { return reward_(s, a); }
  /// The n x m reward matrix.
  const Eigen::MatrixXd& rewards() const { return reward_; }
  bool is_allowed(StateId s, ActionId a) const {
    return allowed_[static_cast<std::size_t>(s) * num_actions_ + a] != 0;
  }
  /// True when s has no allowed action.
  bool is_terminal(StateId s) const { return num_allowed_[s] == 0; }
  /// Number of allowed actions of s.
  int num_allowed(StateId s) const { return num_allowed_[s]; }
  /// Total number of non-zero transition probabilities over all actions.
  std::size_t num_transitions() const;
  /// Bytes used by the transition matrices (values, indices and row pointers).
  std::size_t transition_memory_bytes() const;

 private:
  int num_states_;
  int num_actions_;
  double gamma_;
  std::vector<TransitionMatrix> transitions_;
  Eigen::MatrixXd reward_;
  std::vector<std::uint8_t> allowed_;
  std::vector<std::int32_t> num_allowed_;
};

}  // namespace ggk
