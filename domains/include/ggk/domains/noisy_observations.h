#pragma once
/// \file
/// Observation noise on a continuous testbed (issue 34, item 1): the learner sees each state with
/// Gaussian noise added, while the dynamics run on the true state. Named by a spec suffix,
/// `mountain-car@observation=0.01`.

#include <memory>
#include <string>
#include <vector>

#include "ggk/domains/state_space_domain.h"

namespace ggk {

/// A StateSpaceDomain whose episodes report s + e, e ~ N(0, diag((noise x (upper - lower))^2)):
/// every component's noise is `noise` times that component's box extent, drawn afresh at every
/// reset and step from the episode's rng. The dynamics, the terminal region, the box and the
/// quadrature (StepFrom, Outcomes) are the base's, on true states, so a GridReference of this
/// domain is V* of the true state and the MSE against it measures how well V-hat of an observed
/// state matches the value of the true one. An observation is clipped to the box (periodic
/// components wrap). Samples are consistent: a step's next state is the observation the next
/// step starts from.
class NoisyObservations : public StateSpaceDomain {
 public:
  /// \throws InvalidArgument for a noise outside [0, 1].
  NoisyObservations(std::unique_ptr<StateSpaceDomain> base, double noise);

  const StateSpaceDomain& base() const { return *base_; }
  double noise() const { return noise_; }
  /// The observation of the true state s, with noise drawn from rng.
  Eigen::VectorXd Observe(const Eigen::VectorXd& s, Rng& rng) const;

  /// The base's settings and " observation=NOISE".
  std::string settings() const override;
  /// The base's name and "@observation=NOISE".
  std::string name() const override;
  int dimension() const override { return base_->dimension(); }
  int num_actions() const override { return base_->num_actions(); }
  std::string ActionName(ActionId a) const override { return base_->ActionName(a); }
  std::vector<std::string> StateNames() const override { return base_->StateNames(); }
  Eigen::VectorXd lower() const override { return base_->lower(); }
  Eigen::VectorXd upper() const override { return base_->upper(); }
  bool periodic(int i) const override { return base_->periodic(i); }
  bool IsTerminal(const Eigen::VectorXd& s) const override { return base_->IsTerminal(s); }
  Eigen::VectorXd SampleStart(Rng& rng) const override { return base_->SampleStart(rng); }
  Eigen::VectorXd TestStart(Rng& rng) const override { return base_->TestStart(rng); }
  ContinuousTransition StepFrom(const Eigen::VectorXd& s, ActionId a, Rng& rng) const override {
    return base_->StepFrom(s, a, rng);
  }
  std::vector<WeightedTransition> Outcomes(const Eigen::VectorXd& s, ActionId a) const override {
    return base_->Outcomes(s, a);
  }
  /// Episodes that hold the true state and report observations.
  std::unique_ptr<ContinuousEpisode> Reset(Rng& rng) const override;
  std::unique_ptr<ContinuousEpisode> ResetToTestStart(Rng& rng) const override;

 private:
  std::unique_ptr<StateSpaceDomain> base_;
  double noise_;
};

}  // namespace ggk
