#pragma once
/// \file
/// Acrobot (Sutton 1996; Sutton and Barto 2018, section 10.1's companion; the dynamics of
/// Gymnasium's Acrobot-v1, "nips" form): two links hanging from a pivot, torque only at the elbow.
/// State (theta1, theta2, theta1_dot, theta2_dot): theta1 from straight down, theta2 relative to
/// link 1, both wrapped to [-pi, pi); theta1_dot clipped to [-4 pi, 4 pi], theta2_dot to
/// [-9 pi, 9 pi]. Actions: torque -1, 0, +1. With m1 = m2 = 1, l1 = 1, lc1 = lc2 = 0.5,
/// I1 = I2 = 1, g = 9.8:
///   d1 = m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 cos th2) + I1 + I2
///   d2 = m2 (lc2^2 + l1 lc2 cos th2) + I2
///   phi2 = m2 lc2 g cos(th1 + th2 - pi/2)
///   phi1 = -m2 l1 lc2 th2_dot^2 sin th2 - 2 m2 l1 lc2 th2_dot th1_dot sin th2
///          + (m1 lc1 + m2 l1) g cos(th1 - pi/2) + phi2
///   th2_ddot = (tau + d2 / d1 phi1 - phi2) / (m2 lc2^2 + I2 - d2^2 / d1)
///   th1_ddot = -(d2 th2_ddot + phi1) / d1
/// one fourth-order Runge-Kutta step of dt = 0.2 s per action. Every step costs -1; the episode
/// ends when the tip is a link's length above the pivot, -cos th1 - cos(th1 + th2) > 1. Training
/// episodes start with all four components ~ U(-0.1, 0.1); the test starts hanging still at 0.

#include <string>
#include <vector>

#include "ggk/domains/domain_parameters.h"
#include "ggk/domains/state_space_domain.h"

namespace ggk {

struct AcrobotOptions {
  double dt = 0.2;
  double test_steps = 1000;
  /// The fields above by name and rule, for parameter files (ReadDomainOptions) and
  /// settings().
  std::vector<DomainParameter> Parameters();
  void Validate() const;
};

class Acrobot : public StateSpaceDomain {
 public:
  using Options = AcrobotOptions;
  static constexpr double kLink1 = 1.0, kLink2 = 1.0, kMass1 = 1.0, kMass2 = 1.0;
  static constexpr double kCenter1 = 0.5, kCenter2 = 0.5, kInertia = 1.0, kGravity = 9.8;
  explicit Acrobot(const Options& options = Options());

  std::string settings() const override { return OptionsText(options_); }
  std::string name() const override { return "acrobot"; }
  int dimension() const override { return 4; }
  int num_actions() const override { return 3; }
  /// "negative", "none", "positive" (torque -1, 0, +1).
  std::string ActionName(ActionId a) const override;
  std::vector<std::string> StateNames() const override {
    return {"theta1", "theta2", "theta1_dot", "theta2_dot"};
  }
  Eigen::VectorXd lower() const override;
  Eigen::VectorXd upper() const override;
  bool periodic(int i) const override { return i < 2; }
  bool IsTerminal(const Eigen::VectorXd& s) const override;
  Eigen::VectorXd SampleStart(Rng& rng) const override;
  Eigen::VectorXd TestStart(Rng& rng) const override;
  ContinuousTransition StepFrom(const Eigen::VectorXd& s, ActionId a, Rng& rng) const override;
  std::vector<WeightedTransition> Outcomes(const Eigen::VectorXd& s, ActionId a) const override;
  /// The time derivative of (th1, th2, th1_dot, th2_dot) under torque tau (the equations above).
  static Eigen::Vector4d Derivative(const Eigen::Vector4d& s, double tau);

 private:
  ContinuousTransition Deterministic(const Eigen::VectorXd& s, ActionId a) const;
  Options options_;
};

}  // namespace ggk
