#pragma once
/// \file
/// The inverted pendulum on a cart of the LSPI paper (Lagoudakis and Parr 2003, section 9.1;
/// Wang, Tanaka and Griffin 1996): state (theta, theta_dot), actions -50, 0, +50 N, each with
/// uniform noise in [-10, 10] N, and
///   theta_ddot = (g sin th - alpha m l th_dot^2 sin(2 th) / 2 - alpha cos(th) u)
///                / (4 l / 3 - alpha m l cos^2 th),   alpha = 1 / (m + M),
/// g = 9.8 m/s^2, m = 2 kg (pendulum), M = 8 kg (cart), l = 0.5 m, integrated by explicit Euler
/// steps of 0.1 s. The reward is 0 while |theta| <= pi/2; the step past it costs -1, fails and
/// ends the episode. Training episodes start at theta, theta_dot ~ U(-start_spread, start_spread);
/// the test starts there too, runs at most test_steps (3000 in the paper) and scores the steps
/// balanced, repeated test_repetitions times.

#include <string>
#include <vector>

#include "ggk/domains/domain_parameters.h"
#include "ggk/domains/state_space_domain.h"

namespace ggk {

struct InvertedPendulumOptions {
  double gravity = 9.8;
  double pendulum_mass = 2.0;
  double cart_mass = 8.0;
  double length = 0.5;
  double force = 50.0;
  double force_noise = 10.0;
  double dt = 0.1;
  /// The box of the reference grid's angular velocity, rad/s (a fall happens well inside it).
  double max_rate = 6.0;
  double start_spread = 0.1;
  double test_steps = 3000;
  double test_repetitions = 10;
  /// The fields above by name and rule, for parameter files (ReadDomainOptions) and
  /// settings().
  std::vector<DomainParameter> Parameters();
  /// \throws InvalidArgument for non-physical values.
  void Validate() const;
};

class InvertedPendulum : public StateSpaceDomain {
 public:
  using Options = InvertedPendulumOptions;
  explicit InvertedPendulum(const Options& options = Options());

  std::string settings() const override { return OptionsText(options_); }
  std::string name() const override { return "inverted-pendulum"; }
  int dimension() const override { return 2; }
  int num_actions() const override { return 3; }
  /// "left", "none", "right" (-50, 0, +50 N).
  std::string ActionName(ActionId a) const override;
  std::vector<std::string> StateNames() const override { return {"theta", "theta_dot"}; }
  Eigen::VectorXd lower() const override;
  Eigen::VectorXd upper() const override;
  /// |theta| > pi/2: the pendulum has fallen.
  bool IsTerminal(const Eigen::VectorXd& s) const override;
  Eigen::VectorXd SampleStart(Rng& rng) const override;
  Eigen::VectorXd TestStart(Rng& rng) const override;
  ContinuousTransition StepFrom(const Eigen::VectorXd& s, ActionId a, Rng& rng) const override;
  /// Three-point Gauss-Legendre rule over the force noise.
  std::vector<WeightedTransition> Outcomes(const Eigen::VectorXd& s, ActionId a) const override;
  /// theta_ddot at (theta, theta_dot) under force u (the equation above).
  double Acceleration(double theta, double theta_dot, double u) const;
  const Options& options() const { return options_; }

 private:
  ContinuousTransition Integrate(const Eigen::VectorXd& s, double u) const;
  Options options_;
};

}  // namespace ggk
