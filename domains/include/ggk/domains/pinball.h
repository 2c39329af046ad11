#pragma once
/// \file
/// Pinball (Konidaris and Barto 2009; the model of rlpy's PinballModel): a ball of radius r in the
/// unit square among polygon obstacles must reach a target disc. State (x, y, xdot, ydot), the
/// velocities in [-1, 1]; actions: increase xdot, decrease ydot, decrease xdot, increase ydot (by
/// 0.2 each, clipped to [-1, 1]) or nothing. One action is 20 sub-steps of x += xdot r / 20,
/// y += ydot r / 20; after each sub-step a ball touching one obstacle edge has its velocity
/// reflected about the edge (v <- v - 2 (v . n) n, moving away), touching several edges at once
/// (a corner) reverses it; the velocity then decays by the drag 0.995. Reward: -1 for nothing,
/// -5 for a thrust, +10000 on reaching the target (the episode ends). The obstacles make the value
/// function discontinuous: the case geodesic kernels are for.
///
/// The configuration is rlpy's text format, one item per line:
///   ball RADIUS
///   target X Y RADIUS
///   start X Y [X Y ...]          training and test starts (the first is the test's)
///   polygon X1 Y1 X2 Y2 ...      an obstacle, at least three corners in order
/// data/classic/pinball-simple.cfg is rlpy's "simple single" layout.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "ggk/domains/state_space_domain.h"

namespace ggk {

class Pinball : public StateSpaceDomain {
 public:
  static constexpr int kSubsteps = 20;
  static constexpr double kDrag = 0.995;
  static constexpr double kImpulse = 0.2;
  static constexpr double kStepReward = -1.0;
  static constexpr double kThrustReward = -5.0;
  static constexpr double kGoalReward = 10000.0;
  static constexpr int kTestSteps = 1000;

  struct Layout {
    double ball_radius = 0.02;
    Eigen::Vector2d target = Eigen::Vector2d(0.9, 0.2);
    double target_radius = 0.04;
    std::vector<Eigen::Vector2d> starts;
    std::vector<std::vector<Eigen::Vector2d>> obstacles;
  };

  /// Reads a configuration. \throws ParseError with file:line:column for an unknown item, a
  /// number that is not finite or out of the unit square, a polygon of fewer than three corners,
  /// no start, or a start where the ball touches an obstacle.
  static Pinball FromFile(const std::string& path);
  Pinball(Layout layout, std::string name);

  std::string name() const override { return "pinball:" + name_; }
  std::string settings() const override;
  int dimension() const override { return 4; }
  int num_actions() const override { return 5; }
  /// "xdot+", "ydot-", "xdot-", "ydot+", "none" (rlpy's order).
  std::string ActionName(ActionId a) const override;
  std::vector<std::string> StateNames() const override { return {"x", "y", "xdot", "ydot"}; }
  Eigen::VectorXd lower() const override { return Eigen::Vector4d(0.0, 0.0, -1.0, -1.0); }
  Eigen::VectorXd upper() const override { return Eigen::Vector4d(1.0, 1.0, 1.0, 1.0); }
  /// The ball's centre within the target disc.
  bool IsTerminal(const Eigen::VectorXd& s) const override;
  /// A start of the layout (uniformly among them) at rest.
  Eigen::VectorXd SampleStart(Rng& rng) const override;
  /// The first start, at rest.
  Eigen::VectorXd TestStart(Rng& rng) const override;
  ContinuousTransition StepFrom(const Eigen::VectorXd& s, ActionId a, Rng& rng) const override;
  std::vector<WeightedTransition> Outcomes(const Eigen::VectorXd& s, ActionId a) const override;
  const Layout& layout() const { return layout_; }

 private:
  ContinuousTransition Deterministic(const Eigen::VectorXd& s, ActionId a) const;
  Layout layout_;
  std::string name_;
  /// Each obstacle's bounding box (min x, min y, max x, max y): most edges are skipped by it.
  std::vector<std::array<double, 4>> boxes_;
};

}  // namespace ggk
