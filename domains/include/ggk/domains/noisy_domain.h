#pragma once
/// \file
/// Slip and teleport noise on a deterministic finite domain (issue 34; the paper's section 7):
/// the noise that puts short-cuts across walls into sample graphs, with an exact true model so
/// that V*, fraction_optimal and fraction_locally_optimal stay exact.

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ggk/core/domain.h"
#include "ggk/core/memory_estimate.h"

namespace ggk {

/// The two kinds of transition noise, as a domain spec's suffix names them
/// (`maze:PATH@slip=0.1,teleport=0.01`).
struct TransitionNoise {
  /// With this probability the chosen move is replaced by one of the state's other allowed
  /// actions, uniformly (a state with one allowed action keeps it). In [0, 1).
  double slip = 0.0;
  /// With this probability, before any slip, the transition lands on a uniformly random state of
  /// the domain (goals included; entering one is rewarded and, under the absorbing convention,
  /// ends the episode): the short-cut the paper's section 7 worries about. In [0, 1).
  double teleport = 0.0;

  bool any() const { return slip > 0.0 || teleport > 0.0; }
  /// Parses "slip=E,teleport=T" (each key optional, at most once, in any order); `spec` names
  /// the whole domain spec in messages.
  /// \throws InvalidArgument naming the key or value and the rule it broke.
  static TransitionNoise Parse(std::string_view text, std::string_view spec);
  /// "slip=0.1,teleport=0.01", shortest round-trip numbers, keys that are zero left out.
  std::string ToString() const;
};

/// A deterministic finite domain with TransitionNoise. From state s under allowed action a, with
/// k allowed actions in s and n states:
///
///   P(s' | s, a) = (1 - tau) [(1 - e) [s' = f(s, a)] + e / (k - 1) sum_{b != a} [s' = f(s, b)]]
///                  + tau / n,
///
/// where f is the noise-free successor, tau the teleport and e the slip probability (e = 0 when
/// k = 1). The reward is 1 on entering a goal, as in the noise-free domain. Everything else
/// (states, actions, coordinates, the test protocol, distances) is the noise-free domain's; the
/// policy metrics that follow one path (fraction_optimal) roll out on the noise-free moves
/// (noise_free()), so they say whether the learned policy is the shortest-path policy of the maze.
///
/// Slip is uniform over the other actions of the same state, so it lowers every move's value by
/// the same amount and leaves the greedy order intact while e < (k - 1) / k; teleport does not
/// depend on the action at all. The exact model has n entries per row when tau > 0
/// (Memory() accounts for them).
class NoisyDomain : public Domain {
 public:
  /// \throws InvalidArgument when `base` is not deterministic (the chain walk has its own noise)
  ///   or a probability is outside [0, 1); ResourceExhausted when the dense teleport rows do not
  ///   fit the memory budget.
  NoisyDomain(std::unique_ptr<Domain> base, TransitionNoise noise);

  /// The memory of the exact model of a domain of `num_states` states and `num_actions` actions
  /// under `noise`: the noise-free model's, plus n entries per allowed pair with teleport or one
  /// per other action with slip (12 bytes each).
  static MemoryEstimate Memory(double num_states, int num_actions, const TransitionNoise& noise);

  const Domain& base() const { return *base_; }
  const TransitionNoise& noise() const { return noise_; }

  /// The base's name with the noise suffix ("maze.txt@slip=0.1").
  std::string name() const override;
  int num_states() const override { return base_->num_states(); }
  int num_actions() const override { return base_->num_actions(); }
  std::string ActionName(ActionId a) const override { return base_->ActionName(a); }
  int coordinate_dimension() const override { return base_->coordinate_dimension(); }
  std::vector<std::string> CoordinateNames() const override { return base_->CoordinateNames(); }
  Eigen::VectorXd Coordinates(StateId s) const override { return base_->Coordinates(s); }
  double coordinate_unit() const override { return base_->coordinate_unit(); }
  std::vector<std::string> DescriptionNames() const override { return base_->DescriptionNames(); }
  std::vector<double> Describe(StateId s) const override { return base_->Describe(s); }
  const TestProtocol* test_protocol() const override { return base_->test_protocol(); }
  std::span<const std::pair<std::string, StateId>> path_examples() const override {
    return base_->path_examples();
  }
  bool IsAllowed(StateId s, ActionId a) const override { return base_->IsAllowed(s, a); }
  bool IsGoal(StateId s) const override { return base_->IsGoal(s); }
  std::span<const StateId> goals() const override { return base_->goals(); }
  GoalConvention goal_convention() const override { return base_->goal_convention(); }
  /// False unless both probabilities are 0.
  bool deterministic() const override { return !noise_.any(); }
  const Domain* noise_free() const override { return base_.get(); }
  Transition Step(StateId s, ActionId a, Rng& rng) const override;
  bool CanProduce(StateId s, ActionId a, const Transition& t) const override;
  Mdp TrueMdp(double gamma) const override;
  /// The noise-free domain's fewest moves to a goal (what fraction_optimal scores against).
  std::span<const int> DistanceToGoal() const override { return base_->DistanceToGoal(); }

 private:
  /// The transition into `next` (reward 1 on a goal, absorbing under that convention).
  Transition Into(StateId next) const;

  std::unique_ptr<Domain> base_;
  TransitionNoise noise_;
};

}  // namespace ggk
