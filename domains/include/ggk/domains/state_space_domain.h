#pragma once
/// \file
/// StateSpaceDomain: a continuous domain whose observation is its whole state and whose dynamics
/// can be stepped from any state, the form of the classic control testbeds (mountain car, puddle
/// world, the inverted pendulum, acrobot). Stepping from any state is what a near-exact reference
/// needs (GridReference: value iteration on a fine grid); the noise is given twice, as draws for
/// simulation (StepFrom) and as a quadrature for the reference (Outcomes).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "ggk/core/continuous_domain.h"
#include "ggk/core/random.h"

namespace ggk {

/// One outcome of a step with its probability weight (Outcomes: the weights sum to 1).
struct WeightedTransition {
  double weight = 1.0;
  ContinuousTransition transition;
};

/// A fully observed continuous-state domain with a box of states. Implementations are immutable
/// and thread-safe; episodes (Reset) hold the current state.
class StateSpaceDomain : public ContinuousDomain {
 public:
  /// The domain's parameters as "key=value key=value ..." (OptionsText): with name(), what a
  /// reference file records to be matched against the domain it is loaded for.
  virtual std::string settings() const = 0;
  /// The box every reachable state lies in, component by component (the reference grid's extent,
  /// and Python's observation bounds).
  virtual Eigen::VectorXd lower() const = 0;
  virtual Eigen::VectorXd upper() const = 0;
  /// Whether component i is an angle that wraps from upper(i) to lower(i) (acrobot's joints).
  virtual bool periodic(int /*i*/) const { return false; }
  /// Whether s lies in the terminal region (a goal, a fall): no step starts there and V = 0.
  virtual bool IsTerminal(const Eigen::VectorXd& s) const = 0;
  /// A start state of a training episode, drawn with rng.
  virtual Eigen::VectorXd SampleStart(Rng& rng) const = 0;
  /// The start state of the policy test.
  virtual Eigen::VectorXd TestStart(Rng& rng) const = 0;
  /// One step of action a from s (not terminal), with noise drawn from rng.
  /// \throws InvalidArgument when a is out of range or s has the wrong size.
  virtual ContinuousTransition StepFrom(const Eigen::VectorXd& s, ActionId a, Rng& rng) const = 0;
  /// The outcomes of action a from s under a quadrature of the noise (one outcome when the
  /// dynamics are deterministic); their expectation approximates StepFrom's.
  virtual std::vector<WeightedTransition> Outcomes(const Eigen::VectorXd& s, ActionId a) const = 0;

  /// An episode at SampleStart(rng) whose Step calls StepFrom; stepping after a terminal step
  /// throws InvalidArgument.
  std::unique_ptr<ContinuousEpisode> Reset(Rng& rng) const override;
  /// An episode at TestStart(rng).
  std::unique_ptr<ContinuousEpisode> ResetToTestStart(Rng& rng) const override;
  /// An episode at s. \throws InvalidArgument when s has the wrong size or is terminal.
  std::unique_ptr<ContinuousEpisode> EpisodeAt(const Eigen::VectorXd& s) const;
  const ContinuousTestProtocol* test_protocol() const override { return &test_; }

  /// `count` evaluation states: a deterministic low-discrepancy (Halton) sequence over the box,
  /// skipping terminal states. The same for every run, so MSEs against a reference compare.
  std::vector<Eigen::VectorXd> EvaluationStates(int count) const;

 protected:
  explicit StateSpaceDomain(ContinuousTestProtocol test) : test_(test) {}
  /// Checks a and the size of s for StepFrom and Outcomes. \throws InvalidArgument.
  void CheckStep(const Eigen::VectorXd& s, ActionId a) const;

 private:
  ContinuousTestProtocol test_;
};

/// The test protocol of a domain whose options have `test_steps` and `Validate()`: the options
/// are validated first (the constructors of the testbeds pass it to StateSpaceDomain).
template <typename Options>
ContinuousTestProtocol ValidatedTest(const Options& options, double repetitions,
                                     ContinuousTestScore score) {
  options.Validate();
  return {static_cast<int>(options.test_steps), static_cast<int>(repetitions), score};
}

/// The three-point Gauss quadrature rules the domains' Outcomes use: standard normal noise
/// (Gauss-Hermite: 0 with weight 2/3, +-sqrt(3) with 1/6 each, exact to the fifth moment) and
/// uniform noise on [-1, 1] (Gauss-Legendre: 0 with 8/18, +-sqrt(3/5) with 5/18 each).
struct NoiseQuadrature {
  double node;
  double weight;
};
inline constexpr NoiseQuadrature kStandardNormal3[3] = {
    {-1.7320508075688772, 1.0 / 6.0}, {0.0, 2.0 / 3.0}, {1.7320508075688772, 1.0 / 6.0}};
inline constexpr NoiseQuadrature kUniform3[3] = {
    {-0.7745966692414834, 5.0 / 18.0}, {0.0, 8.0 / 18.0}, {0.7745966692414834, 5.0 / 18.0}};

/// The nine outcomes of a move with independent N(0, sd^2) noise on two components: the
/// three-point Gauss-Hermite rule per component; `move(nx, ny)` is the transition of one noise
/// draw (puddle world, the wall room).
template <typename Move>
std::vector<WeightedTransition> GaussianOutcomes2(double sd, const Move& move) {
  std::vector<WeightedTransition> out;
  out.reserve(9);
  for (const NoiseQuadrature& qx : kStandardNormal3) {
    for (const NoiseQuadrature& qy : kStandardNormal3)
      out.push_back({qx.weight * qy.weight, move(sd * qx.node, sd * qy.node)});
  }
  return out;
}

}  // namespace ggk
