#pragma once
/// \file
/// Puddle world (Boyan and Moore 1995; Sutton 1996): a point in the unit square moves 0.05 up,
/// down, left or right per step, with Gaussian noise of standard deviation 0.01 added to each
/// coordinate, and is clipped to the square. Every step costs -1, and -400 times the depth into
/// each puddle, depth = 0.1 - (distance to the puddle's segment) where positive. The puddles are
/// capsules of radius 0.1 around the segments (0.1, 0.75)-(0.45, 0.75) and (0.45, 0.4)-(0.45, 0.8).
/// The episode ends when x + y >= 1.9 (the top-right corner). Training episodes start uniformly
/// among non-terminal states; the test starts at (0.25, 0.6) (ggk's choice; the sources test
/// from random starts), is repeated test_repetitions times and scores the reward sum.

#include <string>
#include <vector>

#include "ggk/domains/domain_parameters.h"
#include "ggk/domains/state_space_domain.h"

namespace ggk {

struct PuddleWorldOptions {
  double step = 0.05;
  double noise = 0.01;
  double puddle_radius = 0.1;
  double puddle_penalty = 400.0;
  double goal_sum = 1.9;
  double test_x = 0.25;
  double test_y = 0.6;
  double test_steps = 1000;
  double test_repetitions = 10;
  /// The fields above by name and rule, for parameter files (ReadDomainOptions) and
  /// settings().
  std::vector<DomainParameter> Parameters();
  /// \throws InvalidArgument for a test start outside the square or in the goal.
  void Validate() const;
};

class PuddleWorld : public StateSpaceDomain {
 public:
  using Options = PuddleWorldOptions;
  explicit PuddleWorld(const Options& options = Options());

  std::string settings() const override { return OptionsText(options_); }
  std::string name() const override { return "puddle-world"; }
  int dimension() const override { return 2; }
  int num_actions() const override { return 4; }
  /// "up", "down", "left", "right".
  std::string ActionName(ActionId a) const override;
  std::vector<std::string> StateNames() const override { return {"x", "y"}; }
  Eigen::VectorXd lower() const override { return Eigen::Vector2d(0.0, 0.0); }
  Eigen::VectorXd upper() const override { return Eigen::Vector2d(1.0, 1.0); }
  bool IsTerminal(const Eigen::VectorXd& s) const override;
  Eigen::VectorXd SampleStart(Rng& rng) const override;
  Eigen::VectorXd TestStart(Rng& rng) const override;
  ContinuousTransition StepFrom(const Eigen::VectorXd& s, ActionId a, Rng& rng) const override;
  /// Three-point Gauss-Hermite rule per coordinate (nine outcomes).
  std::vector<WeightedTransition> Outcomes(const Eigen::VectorXd& s, ActionId a) const override;
  /// The reward of a step that lands at p: -1 - penalty x the summed depths into the puddles.
  double Reward(const Eigen::Vector2d& p) const;
  const Options& options() const { return options_; }

 private:
  ContinuousTransition Move(const Eigen::VectorXd& s, ActionId a, double nx, double ny) const;
  Options options_;
};

}  // namespace ggk
