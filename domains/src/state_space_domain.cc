#include "ggk/domains/state_space_domain.h"

#include <fmt/format.h>

#include <cmath>

#include "ggk/core/error.h"

namespace ggk {
namespace {

class StateEpisode : public ContinuousEpisode {
 public:
  StateEpisode(const StateSpaceDomain& domain, Eigen::VectorXd state)
      : domain_(domain), state_(std::move(state)) {}

  const Eigen::VectorXd& state() const override { return state_; }

  ContinuousTransition Step(ActionId a, Rng& rng) override {
    if (ended_) {
      throw InvalidArgument(
          fmt::format("{}: the episode has ended (a terminal step); reset it", domain_.name()));
    }
    ContinuousTransition t = domain_.StepFrom(state_, a, rng);
    state_ = t.next;
    ended_ = t.terminal;
    return t;
  }

 private:
  const StateSpaceDomain& domain_;
  Eigen::VectorXd state_;
  bool ended_ = false;
};

// The radical inverse of `index` in `base` (Halton's sequence).
double RadicalInverse(std::uint64_t index, std::uint64_t base) {
  double result = 0.0;
  double f = 1.0 / static_cast<double>(base);
  while (index > 0) {
    result += f * static_cast<double>(index % base);
    index /= base;
    f /= static_cast<double>(base);
  }
  return result;
}

}  // namespace

std::unique_ptr<ContinuousEpisode> StateSpaceDomain::Reset(Rng& rng) const {
  return std::make_unique<StateEpisode>(*this, SampleStart(rng));
}

std::unique_ptr<ContinuousEpisode> StateSpaceDomain::ResetToTestStart(Rng& rng) const {
  return std::make_unique<StateEpisode>(*this, TestStart(rng));
}

std::unique_ptr<ContinuousEpisode> StateSpaceDomain::EpisodeAt(const Eigen::VectorXd& s) const {
  if (s.size() != dimension()) {
    throw InvalidArgument(
        fmt::format("{}: a state has {} components, not {}", name(), dimension(), s.size()));
  }
  if (IsTerminal(s)) throw InvalidArgument(fmt::format("{}: the state is terminal", name()));
  return std::make_unique<StateEpisode>(*this, s);
}

void StateSpaceDomain::CheckStep(const Eigen::VectorXd& s, ActionId a) const {
  if (a < 0 || a >= num_actions()) {
    throw InvalidArgument(
        fmt::format("{}: action {} is outside [0, {})", name(), a, num_actions()));
  }
  if (s.size() != dimension()) {
    throw InvalidArgument(
        fmt::format("{}: a state has {} components, not {}", name(), dimension(), s.size()));
  }
}

std::vector<Eigen::VectorXd> StateSpaceDomain::EvaluationStates(int count) const {
  static constexpr std::uint64_t kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19};
  const int d = dimension();
  if (d > 8) throw InvalidArgument("EvaluationStates: at most 8 state components");
  if (count < 1) throw InvalidArgument("EvaluationStates: count must be at least 1");
  const Eigen::VectorXd lo = lower();
  const Eigen::VectorXd span = upper() - lo;
  std::vector<Eigen::VectorXd> out;
  out.reserve(static_cast<std::size_t>(count));
  // Terminal states are skipped; a box that is mostly terminal still ends (the index is bounded).
  const std::uint64_t limit = 1000 * static_cast<std::uint64_t>(count);
  for (std::uint64_t index = 1; static_cast<int>(out.size()) < count && index <= limit; ++index) {
    Eigen::VectorXd s(d);
    for (int i = 0; i < d; ++i) s[i] = lo[i] + span[i] * RadicalInverse(index, kPrimes[i]);
    if (!IsTerminal(s)) out.push_back(std::move(s));
  }
  return out;
}

}  // namespace ggk
