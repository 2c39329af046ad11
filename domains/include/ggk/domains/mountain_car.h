#pragma once
/// \file
/// Mountain car (Sutton and Barto 2018, section 10.1; Moore 1990): an under-powered car in a
/// valley must rock back and forth to reach the top of the right hill.
///   v' = clip(v + force a - gravity cos(3 x), -max_speed, max_speed),  a in {-1, 0, +1}
///   x' = clip(x + v', min_position, max_position); v' = 0 when x' = min_position
/// The episode ends when x' >= goal_position; every step costs -1. States (x, v) lie in
/// [-1.2, 0.5] x [-0.07, 0.07]; training episodes start at x ~ U[-0.6, -0.4), v = 0 (or anywhere
/// in the box, start_anywhere = 1), the test at (-0.5, 0) and scores the steps to the goal (the
/// negated reward sum, at most test_steps).

#include <string>
#include <vector>

#include "ggk/domains/domain_parameters.h"
#include "ggk/domains/state_space_domain.h"

namespace ggk {

struct MountainCarOptions {
  double min_position = -1.2;
  double max_position = 0.5;
  double max_speed = 0.07;
  double goal_position = 0.5;
  double force = 0.001;
  double gravity = 0.0025;
  double start_low = -0.6;
  double start_high = -0.4;
  double test_position = -0.5;
  /// 1: training episodes start uniformly in the whole box instead (batch methods such as LSPI
  /// need samples near the goal, which random walks from the valley rarely reach); 0: the
  /// standard start above.
  double start_anywhere = 0;
  /// The test's step cap (one run: the dynamics are deterministic).
  double test_steps = 1000;
  /// The fields above by name and rule, for parameter files (ReadDomainOptions) and
  /// settings().
  std::vector<DomainParameter> Parameters();
  /// \throws InvalidArgument when the ranges are inconsistent (start outside the track, ...).
  void Validate() const;
};

class MountainCar : public StateSpaceDomain {
 public:
  using Options = MountainCarOptions;
  explicit MountainCar(const Options& options = Options());

  std::string settings() const override { return OptionsText(options_); }
  std::string name() const override { return "mountain-car"; }
  int dimension() const override { return 2; }
  int num_actions() const override { return 3; }
  /// "reverse", "coast", "forward" (a = -1, 0, +1).
  std::string ActionName(ActionId a) const override;
  std::vector<std::string> StateNames() const override { return {"position", "velocity"}; }
  Eigen::VectorXd lower() const override;
  Eigen::VectorXd upper() const override;
  bool IsTerminal(const Eigen::VectorXd& s) const override;
  Eigen::VectorXd SampleStart(Rng& rng) const override;
  Eigen::VectorXd TestStart(Rng& rng) const override;
  ContinuousTransition StepFrom(const Eigen::VectorXd& s, ActionId a, Rng& rng) const override;
  std::vector<WeightedTransition> Outcomes(const Eigen::VectorXd& s, ActionId a) const override;
  const Options& options() const { return options_; }

 private:
  ContinuousTransition Deterministic(const Eigen::VectorXd& s, ActionId a) const;
  Options options_;
};

}  // namespace ggk
