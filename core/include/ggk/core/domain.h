#pragma once
/// \file
/// The Domain interface: an environment that can be sampled and that knows its true model.

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "ggk/core/goal_convention.h"
#include "ggk/core/mdp.h"
#include "ggk/core/random.h"
#include "ggk/core/types.h"

namespace ggk {

/// One step of a domain: the next state, the reward received, and whether the episode ended.
struct Transition {
  StateId next = 0;
  double reward = 0.0;
  /// True when the step entered an absorbing goal: LSTD-Q then uses zero next-state features.
  bool absorbing = false;
};

/// A discrete environment. Learning code only calls Step() (through samplers); the true model
/// (TrueMdp, DistanceToGoal) is reserved for exact solvers and validation metrics.
/// Implementations are immutable after construction and safe to share between threads.
class Domain {
 public:
  virtual ~Domain() = default;

  /// Human-readable name, for example the maze file it was read from.
  virtual std::string name() const = 0;
  virtual int num_states() const = 0;
  virtual int num_actions() const = 0;
  /// Lower-case action name used in files and on the command line, for example "up".
  virtual std::string ActionName(ActionId a) const = 0;

  /// Dimension of state coordinates (2 for grid worlds).
  virtual int coordinate_dimension() const = 0;
  /// Coordinates of s, used by ordinary Gaussian kernels and Euclidean edge weights.
  virtual Eigen::VectorXd Coordinates(StateId s) const = 0;

  virtual bool IsAllowed(StateId s, ActionId a) const = 0;
  virtual bool IsGoal(StateId s) const = 0;
  /// The goal states, ascending.
  virtual std::span<const StateId> goals() const = 0;
  virtual GoalConvention goal_convention() const = 0;

  /// Takes allowed action a in s. Deterministic domains ignore rng.
  /// \throws InvalidArgument when s is out of range or a is not allowed in s.
  virtual Transition Step(StateId s, ActionId a, Rng& rng) const = 0;
  /// Whether Step(s, a, ...) can return `t` (next state, reward and absorbing flag, exactly):
  /// how samples read from a file are checked against the domain. s and a must be in range and
  /// a allowed in s.
  virtual bool CanProduce(StateId s, ActionId a, const Transition& t) const = 0;

  /// The true MDP with discount gamma, for exact solvers and metrics only.
  virtual Mdp TrueMdp(double gamma) const = 0;

  /// Fewest steps from each state to the nearest goal (0 on goals, -1 when no goal is reachable).
  virtual std::span<const int> DistanceToGoal() const = 0;

  /// Allowed actions of s, ascending.
  std::vector<ActionId> AllowedActions(StateId s) const;
};

}  // namespace ggk
