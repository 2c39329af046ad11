#include "ggk/domains/noisy_observations.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ggk/core/error.h"

namespace ggk {
namespace {

// The true state and what the learner sees of it.
class ObservedEpisode : public ContinuousEpisode {
 public:
  ObservedEpisode(const NoisyObservations& domain, Eigen::VectorXd state, Rng& rng)
      : domain_(domain), state_(std::move(state)), observed_(domain.Observe(state_, rng)) {}

  const Eigen::VectorXd& state() const override { return observed_; }

  ContinuousTransition Step(ActionId a, Rng& rng) override {
    if (ended_) {
      throw InvalidArgument(
          fmt::format("{}: the episode has ended (a terminal step); reset it", domain_.name()));
    }
    ContinuousTransition t = domain_.StepFrom(state_, a, rng);
    state_ = t.next;
    ended_ = t.terminal;
    observed_ = domain_.Observe(state_, rng);
    t.next = observed_;
    return t;
  }

 private:
  const NoisyObservations& domain_;
  Eigen::VectorXd state_;
  Eigen::VectorXd observed_;
  bool ended_ = false;
};

}  // namespace

NoisyObservations::NoisyObservations(std::unique_ptr<StateSpaceDomain> base, double noise)
    : StateSpaceDomain(*base->test_protocol()), base_(std::move(base)), noise_(noise) {
  if (!(noise_ >= 0.0 && noise_ <= 1.0)) {
    throw InvalidArgument(fmt::format(
        "{}: observation = {} must be from 0 to 1 (a fraction of each component's range)",
        base_->name(), noise_));
  }
}

std::string NoisyObservations::settings() const {
  return fmt::format("{} observation={}", base_->settings(), noise_);
}

std::string NoisyObservations::name() const {
  return fmt::format("{}@observation={}", base_->name(), noise_);
}

Eigen::VectorXd NoisyObservations::Observe(const Eigen::VectorXd& s, Rng& rng) const {
  const Eigen::VectorXd low = lower();
  const Eigen::VectorXd high = upper();
  Eigen::VectorXd o = s;
  for (Eigen::Index i = 0; i < o.size(); ++i) {
    const double extent = high[i] - low[i];
    o[i] += noise_ * extent * rng.Normal();
    if (periodic(static_cast<int>(i))) {
      o[i] = low[i] + std::fmod(std::fmod(o[i] - low[i], extent) + extent, extent);
    } else {
      o[i] = std::clamp(o[i], low[i], high[i]);
    }
  }
  return o;
}

std::unique_ptr<ContinuousEpisode> NoisyObservations::Reset(Rng& rng) const {
  Eigen::VectorXd s = SampleStart(rng);
  return std::make_unique<ObservedEpisode>(*this, std::move(s), rng);
}

std::unique_ptr<ContinuousEpisode> NoisyObservations::ResetToTestStart(Rng& rng) const {
  Eigen::VectorXd s = TestStart(rng);
  return std::make_unique<ObservedEpisode>(*this, std::move(s), rng);
}

}  // namespace ggk
