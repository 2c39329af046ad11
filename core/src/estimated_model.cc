#include "ggk/core/estimated_model.h"

#include <fmt/format.h>

#include <algorithm>

#include "ggk/core/error.h"

namespace ggk {

EstimatedModel::EstimatedModel(const SampleSet& samples, int num_states, int num_actions)
    : num_states_(num_states), num_actions_(num_actions) {
  const std::size_t pairs = static_cast<std::size_t>(num_states) * num_actions;
  count_.assign(pairs, 0);
  reward_.assign(pairs, 0.0);
  std::vector<std::pair<std::size_t, StateId>> transitions;
  transitions.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Sample& x = samples[i];
    if (x.s < 0 || x.s >= num_states || x.s_next < 0 || x.s_next >= num_states || x.a < 0 ||
        x.a >= num_actions) {
      throw InvalidArgument(
          fmt::format("EstimatedModel: sample {} (s = {}, a = {}, s_next = {}) is outside {} "
                      "states x {} actions",
                      i, x.s, x.a, x.s_next, num_states, num_actions));
    }
    const std::size_t p = Pair(x.s, x.a);
    ++count_[p];
    reward_[p] += x.r;
    transitions.emplace_back(p, x.s_next);
  }
  for (std::size_t p = 0; p < pairs; ++p) {
    if (count_[p] > 0) reward_[p] /= count_[p];
  }
  std::sort(transitions.begin(), transitions.end());
  offsets_.assign(pairs + 1, 0);
  for (std::size_t k = 0; k < transitions.size();) {
    std::size_t end = k;
    while (end < transitions.size() && transitions[end] == transitions[k]) ++end;
    const std::size_t p = transitions[k].first;
    successors_.push_back({transitions[k].second, static_cast<double>(end - k) / count_[p]});
    ++offsets_[p + 1];
    k = end;
  }
  for (std::size_t p = 0; p < pairs; ++p) offsets_[p + 1] += offsets_[p];
}

std::size_t EstimatedModel::num_sampled_pairs() const {
  return static_cast<std::size_t>(
      std::count_if(count_.begin(), count_.end(), [](auto c) { return c > 0; }));
}

}  // namespace ggk
