#pragma once
/// \file
/// The chain walk of the LSPI paper (Lagoudakis and Parr 2003, section 9.1; Koller and Parr
/// 2000): states 1..n in a line (n = 50), actions left and right. An action moves one state in
/// its direction with probability `success` (0.9) and one state the other way otherwise; a move
/// off either end stays put. The reward is +1 on entering one of the reward states (10 and 41 of
/// 50), 0 otherwise; the task is continuing (no state ends it). State ids are 0-based (state k of
/// the paper is id k - 1); coordinates give the paper's 1-based number.

#include <string>
#include <vector>

#include "ggk/core/domain.h"
#include "ggk/core/memory_estimate.h"

namespace ggk {

struct ChainWalkOptions {
  int length = 50;
  double success = 0.9;
  /// 1-based, ascending, distinct, in [1, length].
  std::vector<int> reward_states = {10, 41};
  /// Reads a parameter file: {"length": 50, "success": 0.9, "reward_states": [10, 41]}, each key
  /// optional. \throws ParseError naming the file, line, column and rule.
  static ChainWalkOptions FromFile(const std::string& path);
  /// \throws InvalidArgument for a length outside [2, 10^7], success outside [0, 1] or a reward
  /// state outside the chain.
  void Validate() const;
};

class ChainWalk : public Domain {
 public:
  using Options = ChainWalkOptions;
  static constexpr ActionId kLeft = 0;
  static constexpr ActionId kRight = 1;
  explicit ChainWalk(const Options& options = Options());

  std::string name() const override { return "chain"; }
  int num_states() const override { return options_.length; }
  int num_actions() const override { return 2; }
  /// "left", "right".
  std::string ActionName(ActionId a) const override;
  int coordinate_dimension() const override { return 1; }
  std::vector<std::string> CoordinateNames() const override { return {"position"}; }
  /// The paper's 1-based state number (column "position": "state" is the 0-based id).
  Eigen::VectorXd Coordinates(StateId s) const override;
  bool IsAllowed(StateId s, ActionId a) const override;
  /// The reward states (they end nothing: the convention is always continuing).
  bool IsGoal(StateId s) const override;
  std::span<const StateId> goals() const override { return goals_; }
  GoalConvention goal_convention() const override { return GoalConvention::kContinuing; }
  /// False unless success is 0 or 1.
  bool deterministic() const override { return options_.success == 0.0 || options_.success == 1.0; }
  Transition Step(StateId s, ActionId a, Rng& rng) const override;
  bool CanProduce(StateId s, ActionId a, const Transition& t) const override;
  Mdp TrueMdp(double gamma) const override;
  std::span<const int> DistanceToGoal() const override { return distance_; }
  /// The memory of the chain's true model and exact solution (DeterministicDomain::Memory's rule
  /// plus the second outcome of every pair). The constructor checks it.
  static MemoryEstimate Memory(double length);
  const Options& options() const { return options_; }

 private:
  StateId Neighbour(StateId s, ActionId direction) const;
  Options options_;
  std::vector<StateId> goals_;
  std::vector<int> distance_;
};

}  // namespace ggk
