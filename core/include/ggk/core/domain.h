#pragma once
/// \file
/// The Domain interface: an environment that can be sampled and that knows its true model.

#include <Eigen/Core>
#include <span>
#include <string>
#include <utility>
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

/// How a domain's policies are tested when it defines a test (the arm does, mazes do not): the
/// greedy policy is followed from each start for at most step_cap moves, and succeeds when it
/// enters a goal. Deterministic domains and policies make one run per start exact.
struct TestProtocol {
  /// The starts, each tested once, in this order.
  std::vector<StateId> starts;
  int step_cap = 0;
  /// How the starts were chosen, for reports: "random-non-goal" (every non-goal state once, the
  /// exact expectation over a uniformly random non-goal start) or "listed".
  std::string kind;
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

  /// Dimension of state coordinates (2 for grid worlds and the arm).
  virtual int coordinate_dimension() const = 0;
  /// Column names of the coordinates in output tables: {"x", "y"} for mazes, {"theta1",
  /// "theta2"} for the arm.
  virtual std::vector<std::string> CoordinateNames() const = 0;
  /// Coordinates of s in the domain's own units (maze cells, arm joint angles in degrees).
  virtual Eigen::VectorXd Coordinates(StateId s) const = 0;
  /// The length of one move in coordinate units (1 for mazes, the step in degrees for the arm).
  /// Ordinary Gaussian kernels and Euclidean edge weights measure Coordinates() / this, so that a
  /// width sigma spans the same number of moves for geodesic and ordinary kernels.
  virtual double coordinate_unit() const { return 1.0; }
  /// Extra per-state quantities for trajectory tables (the arm: elbow and hand positions), empty
  /// by default; Describe(s) returns one value per name.
  virtual std::vector<std::string> DescriptionNames() const { return {}; }
  virtual std::vector<double> Describe(StateId /*s*/) const { return {}; }
  /// The domain's policy test, or nullptr when it defines none.
  virtual const TestProtocol* test_protocol() const { return nullptr; }
  /// Named example states (the arm's A and B), in the order the domain's file gives them; none
  /// by default. `ggk lspi --trajectory-from NAME` starts there.
  virtual std::span<const std::pair<std::string, StateId>> path_examples() const { return {}; }

  virtual bool IsAllowed(StateId s, ActionId a) const = 0;
  virtual bool IsGoal(StateId s) const = 0;
  /// The goal states, ascending.
  virtual std::span<const StateId> goals() const = 0;
  virtual GoalConvention goal_convention() const = 0;

  /// Whether Step ignores its rng (every deterministic domain); false when a move is random (the
  /// chain walk). Metrics that follow one path of the policy (fraction_optimal) are only defined
  /// for deterministic domains.
  virtual bool deterministic() const { return true; }
  /// The deterministic dynamics that metrics following one path of a policy (fraction_optimal)
  /// roll out on: the domain itself when it is deterministic, the noise-free domain under slip or
  /// teleport noise (NoisyDomain), nullptr when there is none (the chain walk).
  virtual const Domain* noise_free() const { return deterministic() ? this : nullptr; }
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
  /// Where episodes start (random walks, Python's reset): every state that is not a goal and has
  /// an allowed action, ascending.
  std::vector<StateId> StartStates() const;
  /// The coordinate columns of output tables: CoordinateNames() joined by commas ("x,y").
  std::string CoordinateHeader() const;
  /// Coordinates(s) as CSV fields, shortest round-trip form ("3,7").
  std::string CoordinateFields(StateId s) const;
};

}  // namespace ggk
