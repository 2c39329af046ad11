#include "ggk/core/random_walk_sampler.h"

#include <fmt/format.h>

#include "ggk/core/error.h"

namespace ggk {

void RandomWalkSampler::Options::Validate() const {
  kWalksRule.Check(num_walks, "RandomWalkSampler: num_walks");
  kLengthRule.Check(walk_length, "RandomWalkSampler: walk_length");
}

RandomWalkSampler::RandomWalkSampler(const Options& options) : options_(options) {
  options_.Validate();
}

MemoryEstimate RandomWalkSampler::Memory(int dimension) const {
  GGK_CHECK(dimension >= 0);
  // A continuous sample: s and s_next (2 d doubles), the reward, the action and the terminal flag.
  const double bytes_each =
      dimension == 0 ? sizeof(ggk::Sample)
                     : 16.0 * dimension + sizeof(double) + sizeof(ActionId) + sizeof(std::uint8_t);
  return MemoryEstimate().Add(
      "samples", static_cast<double>(options_.num_walks) * options_.walk_length, bytes_each);
}

namespace {
std::string Protocol(const RandomWalkSampler::Options& options) {
  return fmt::format("{} random-walk series of {} transitions", options.num_walks,
                     options.walk_length);
}
}  // namespace

SampleSet RandomWalkSampler::Sample(const Domain& domain, Rng& rng) const {
  Memory().Check(Protocol(options_));
  const int n = domain.num_states();
  const std::vector<StateId> starts = domain.StartStates();
  std::vector<std::vector<ActionId>> allowed(n);
  for (StateId s = 0; s < n; ++s) allowed[s] = domain.AllowedActions(s);
  if (starts.empty()) {
    throw InvalidArgument(fmt::format(
        "{}: no start state for random walks (every state is a goal or has no allowed action)",
        domain.name()));
  }
  SampleSet samples;
  samples.reserve(static_cast<std::size_t>(options_.num_walks) * options_.walk_length);
  for (int walk = 0; walk < options_.num_walks; ++walk) {
    StateId s = starts[rng.UniformInt(starts.size())];
    for (int step = 0; step < options_.walk_length; ++step) {
      if (allowed[s].empty()) s = starts[rng.UniformInt(starts.size())];
      const ActionId a = allowed[s][rng.UniformInt(allowed[s].size())];
      const Transition t = domain.Step(s, a, rng);
      samples.push_back({s, a, t.reward, t.next, t.absorbing});
      s = t.absorbing ? starts[rng.UniformInt(starts.size())] : t.next;
    }
  }
  return samples;
}

ContinuousSampleSet RandomWalkSampler::Sample(const ContinuousDomain& domain, Rng& rng) const {
  Memory(domain.dimension()).Check(Protocol(options_));
  const int m = domain.num_actions();
  ContinuousSampleSet samples(domain.dimension(), m);
  std::vector<ActionId> allowed;
  for (int walk = 0; walk < options_.num_walks; ++walk) {
    std::unique_ptr<ContinuousEpisode> episode = domain.Reset(rng);
    for (int step = 0; step < options_.walk_length; ++step) {
      const Eigen::VectorXd s = episode->state();
      allowed.clear();
      for (ActionId a = 0; a < m; ++a) {
        if (domain.IsAllowed(s, a)) allowed.push_back(a);
      }
      if (allowed.empty()) {
        throw InvalidArgument(
            fmt::format("{}: a state of series {} allows no action", domain.name(), walk));
      }
      const ActionId a = allowed[rng.UniformInt(allowed.size())];
      const ContinuousTransition t = episode->Step(a, rng);
      samples.Add(s, a, t.reward, t.next, t.terminal);
      if (t.terminal) episode = domain.Reset(rng);
    }
  }
  return samples;
}

}  // namespace ggk
