#pragma once
/// \file
/// A continuous room split by a thin wall (issue 34, the paper's section 7): the case where a
/// discretisation's units straddle the wall and the unit graph gets short-cuts across it. A point
/// in the box [0, size]^2 moves `step` up, down, left or right per step, with Gaussian noise of
/// standard deviation `noise` added to each coordinate, and is clipped to the box. The wall is
/// the segment x = wall_x, 0 <= y < wall_top, of no thickness (wall_top 0: an open room): a move
/// whose path from s to the landing point crosses it is blocked (the point stays at s). Above
/// wall_top the two halves meet (the door). Entering the goal disc (centre goal_x, goal_y, radius
/// goal_radius) ends the episode with reward 1; every other step gives 0. Training episodes start
/// uniformly among non-terminal states, and so does every repetition of the test (test_repetitions
/// of at most test_steps steps): the test score is the share of random starts from which the greedy
/// policy reaches the goal. ggk's own construction (new), with the default goal below the wall's
/// far side, so that from the bottom left the way is up through the door.

#include <string>
#include <vector>

#include "ggk/domains/domain_parameters.h"
#include "ggk/domains/state_space_domain.h"

namespace ggk {

struct WallRoomOptions {
  double size = 10.0;
  double wall_x = 5.0;
  double wall_top = 7.0;
  double step = 0.5;
  double noise = 0.1;
  double goal_x = 9.0;
  double goal_y = 1.0;
  double goal_radius = 1.0;
  double test_steps = 200;
  double test_repetitions = 100;
  /// The fields above by name and rule, for parameter files (ReadDomainOptions) and settings().
  std::vector<DomainParameter> Parameters();
  /// \throws InvalidArgument for a wall outside the box, a goal disc that leaves no free state,
  ///   or a step that is not positive.
  void Validate() const;
};

class WallRoom : public StateSpaceDomain {
 public:
  using Options = WallRoomOptions;
  explicit WallRoom(const Options& options = Options());

  std::string settings() const override { return OptionsText(options_); }
  std::string name() const override { return "wall-room"; }
  int dimension() const override { return 2; }
  int num_actions() const override { return 4; }
  /// "up", "down", "left", "right".
  std::string ActionName(ActionId a) const override;
  std::vector<std::string> StateNames() const override { return {"x", "y"}; }
  Eigen::VectorXd lower() const override { return Eigen::Vector2d(0.0, 0.0); }
  Eigen::VectorXd upper() const override { return Eigen::Vector2d(options_.size, options_.size); }
  bool IsTerminal(const Eigen::VectorXd& s) const override;
  Eigen::VectorXd SampleStart(Rng& rng) const override;
  /// A uniformly random non-terminal state (every repetition its own).
  Eigen::VectorXd TestStart(Rng& rng) const override;
  ContinuousTransition StepFrom(const Eigen::VectorXd& s, ActionId a, Rng& rng) const override;
  /// Three-point Gauss-Hermite rule per coordinate (nine outcomes).
  std::vector<WeightedTransition> Outcomes(const Eigen::VectorXd& s, ActionId a) const override;
  /// Whether the straight way from a to b crosses the wall.
  bool Crosses(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  const Options& options() const { return options_; }

 private:
  ContinuousTransition Move(const Eigen::VectorXd& s, ActionId a, double nx, double ny) const;
  Options options_;
};

}  // namespace ggk
