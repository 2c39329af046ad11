#pragma once
/// \file
/// The part every deterministic domain shares: a successor table, goals and their convention, the
/// true model and the distances to the goals. GridWorld and ArmDomain derive from it.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "ggk/core/domain.h"
#include "ggk/core/memory_estimate.h"

namespace ggk {

/// A domain whose moves are deterministic: action a in state s leads to Successor(s, a), or is
/// disallowed (-1). Entering a goal gives reward 1; under GoalConvention::kAbsorbing that step is
/// absorbing and goals have no allowed actions. Subclasses fill the table once, with Finish().
class DeterministicDomain : public Domain {
 public:
  int num_states() const override { return static_cast<int>(is_goal_.size()); }
  int num_actions() const override { return static_cast<int>(action_names_.size()); }
  std::string ActionName(ActionId a) const override;
  bool IsAllowed(StateId s, ActionId a) const override;
  bool IsGoal(StateId s) const override { return is_goal_[s] != 0; }
  std::span<const StateId> goals() const override { return goals_; }
  GoalConvention goal_convention() const override { return convention_; }
  Transition Step(StateId s, ActionId a, Rng& rng) const override;
  bool CanProduce(StateId s, ActionId a, const Transition& t) const override;
  Mdp TrueMdp(double gamma) const override;
  std::span<const int> DistanceToGoal() const override { return distance_to_goal_; }

  /// The memory of a domain of `num_states` states and `num_actions` actions with its true model
  /// and exact solution: about 40 bytes per state-action pair and 64 per state, from ggk solve's
  /// peak on room mazes (224 MB at 10^6 states, 4 actions). Subclasses check it before they fill
  /// their tables; TrialMemory adds it to a trial's estimate.
  static MemoryEstimate Memory(double num_states, int num_actions);

  /// The state that a reaches from s, or -1 when a is disallowed there by the geometry (ignores
  /// goal absorption).
  StateId Successor(StateId s, ActionId a) const {
    return successor_[static_cast<std::size_t>(s) * action_names_.size() + a];
  }

 protected:
  DeterministicDomain() = default;
  /// Sets the model: one name per action, `successor` with that many entries per state (-1 =
  /// disallowed), `is_goal` one flag per state. Computes the goal list and, by breadth-first search
  /// over the reversed moves, the distances to the nearest goal (a path may end at a goal but never
  /// pass through one under the absorbing convention).
  void Finish(GoalConvention convention, std::vector<std::string> action_names,
              std::vector<StateId> successor, std::vector<std::uint8_t> is_goal);

 private:
  GoalConvention convention_ = GoalConvention::kAbsorbing;
  std::vector<std::string> action_names_;
  std::vector<StateId> successor_;
  std::vector<std::uint8_t> is_goal_;
  std::vector<StateId> goals_;
  std::vector<int> distance_to_goal_;
};

}  // namespace ggk
